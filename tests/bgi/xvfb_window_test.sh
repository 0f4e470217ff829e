#!/usr/bin/env bash
# The BGI window under Xvfb: a program draws its picture in a real SDL window and waits for a
# key that never comes; the time cap (DFBGI_MAX_MS, honoured in a window too) ends it with its
# frame written (DFBGI_OUTPUT). That frame, and a screenshot of the window taken from the X
# server while the program waits, must equal the headless frame of the same program.
# Skipped (exit 77) only when xvfb-run is missing.
#   xvfb_window_test.sh PROGRAM X11_WINDOW_SHOT WORK_DIR
set -euo pipefail
source "$(dirname "$0")/../support/xvfb.sh"
program=$1
shot=$2
work=$3

require_xvfb_run
rm -rf "$work"
mkdir -p "$work"
export program shot work
run_under_xvfb '
  # No leak check for the windowed run under ASan: SDL 2.26 leaves the allocations of libdbus
  # (the D-Bus connection of its text input) at exit, and they are not ours to free. The
  # headless run below, and every other BGI test, keep the leak check.
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
  env -u DFBGI_HEADLESS -u DFBGI_KEYS DFBGI_MAX_MS=4000 DFBGI_OUTPUT="$work/window_output.png" \
    "$program" >"$work/window.out" 2>"$work/window.err" &
  pid=$!
  wait_for_line "$work/window.out" "^drawn" $pid "$work/window.err"
  sleep 0.5 # the program has presented before it printed; a margin for the X server
  "$shot" --pid $pid "$work/window_shot.png"
  status=0
  wait $pid || status=$?
  if [ $status -ne 0 ]; then
    echo "the windowed run exited with status $status:"; cat "$work/window.err"
    exit 1
  fi
  grep -q "time cap is reached" "$work/window.err" || {
    echo "the windowed run did not end at the time cap:"; cat "$work/window.err"; exit 1; }
'
env -u DISPLAY -u DFBGI_KEYS DFBGI_HEADLESS=1 DFBGI_OUTPUT="$work/headless.png" "$program" \
  >/dev/null 2>"$work/headless.err"
test -s "$work/headless.png"
echo "the frame the windowed run wrote at the time cap:"
"$shot" --compare "$work/window_output.png" "$work/headless.png"
echo "the window on the X server:"
"$shot" --compare "$work/window_shot.png" "$work/headless.png"
