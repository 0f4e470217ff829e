#!/usr/bin/env bash
# The real-window test: under Xvfb, dfview opens its window, plays the demo and holds a frame;
# a screenshot of the window taken from the X server must equal the headless render of that
# frame. Skipped (exit 77) only when xvfb-run is missing.
#   xvfb_window_test.sh DFVIEW X11_WINDOW_SHOT WORK_DIR
set -euo pipefail
source "$(dirname "$0")/../support/xvfb.sh"
dfview=$1
shot=$2
work=$3

require_xvfb_run
rm -rf "$work"
mkdir -p "$work"
export dfview shot work
run_under_xvfb '
  "$dfview" --frames 12 --hold >"$work/dfview.out" 2>"$work/dfview.err" &
  pid=$!
  wait_for_line "$work/dfview.out" "holding frame" $pid "$work/dfview.err"
  sleep 0.5 # the X server has the last picture well before this; a margin for slow machines
  status=0
  "$shot" --pid $pid "$work/window.png" || status=$?
  kill $pid 2>/dev/null || true
  wait $pid 2>/dev/null || true
  exit $status
'
frame=$(sed -n 's/.*holding frame \([0-9][0-9]*\).*/\1/p' "$work/dfview.out")
echo "the window held frame $frame"
"$dfview" --headless --frames $((frame + 1)) -o "$work/headless" >/dev/null
expected=$(printf "%s/headless/frame_%04d.png" "$work" "$frame")
"$shot" --compare "$work/window.png" "$expected"
