#!/usr/bin/env bash
# The real-window test: under Xvfb, dfview opens its window, plays the demo and holds a frame;
# a screenshot of the window taken from the X server must equal the headless render of that
# frame. Skipped (exit 77) only when xvfb-run is missing.
#   xvfb_window_test.sh DFVIEW X11_WINDOW_SHOT WORK_DIR
set -euo pipefail
dfview=$1
shot=$2
work=$3

if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "SKIPPED: xvfb-run is not installed (Debian package xvfb, which ./dev test installs)"
  exit 77
fi

rm -rf "$work"
mkdir -p "$work"
export dfview shot work
# 24-bit screen: xvfb-run's default is 8-bit, which would quantise the colours.
xvfb-run -a -s "-screen 0 1024x768x24" bash -c '
  set -euo pipefail
  "$dfview" --frames 12 --hold >"$work/dfview.out" 2>"$work/dfview.err" &
  pid=$!
  for _ in $(seq 600); do
    grep -q "holding frame" "$work/dfview.out" 2>/dev/null && break
    kill -0 $pid 2>/dev/null || break
    sleep 0.1
  done
  if ! grep -q "holding frame" "$work/dfview.out"; then
    echo "dfview did not reach the held frame:"; cat "$work/dfview.out" "$work/dfview.err"
    kill $pid 2>/dev/null || true
    exit 1
  fi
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
