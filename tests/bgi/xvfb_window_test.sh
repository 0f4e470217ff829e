#!/usr/bin/env bash
# The BGI window under Xvfb: a program draws its picture in a real SDL window and waits for a
# key that never comes; the time cap (DFBGI_MAX_MS, honoured in a window too) ends it with its
# frame written (DFBGI_OUTPUT). That frame, and a screenshot of the window taken from the X
# server while the program waits, must equal the headless frame of the same program.
# Skipped (exit 77) only when xvfb-run is missing.
#   xvfb_window_test.sh PROGRAM X11_WINDOW_SHOT WORK_DIR
set -euo pipefail
program=$1
shot=$2
work=$3

if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "SKIPPED: xvfb-run is not installed (Debian package xvfb, which ./dev test installs)"
  exit 77
fi

rm -rf "$work"
mkdir -p "$work"
export program shot work
# 24-bit screen: xvfb-run's default is 8-bit, which would quantise the colours.
xvfb-run -a -s "-screen 0 1024x768x24" bash -c '
  set -euo pipefail
  # No leak check for the windowed run under ASan: SDL 2.26 leaves the allocations of libdbus
  # (the D-Bus connection of its text input) at exit, and they are not ours to free. The
  # headless run below, and every other BGI test, keep the leak check.
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
  env -u DFBGI_HEADLESS -u DFBGI_KEYS DFBGI_MAX_MS=4000 DFBGI_OUTPUT="$work/window_output.png" \
    "$program" >"$work/window.out" 2>"$work/window.err" &
  pid=$!
  for _ in $(seq 600); do
    grep -q "^drawn" "$work/window.out" 2>/dev/null && break
    kill -0 $pid 2>/dev/null || break
    sleep 0.1
  done
  if ! grep -q "^drawn" "$work/window.out"; then
    echo "the program did not finish its picture in the window:"
    cat "$work/window.out" "$work/window.err"
    kill $pid 2>/dev/null || true
    exit 1
  fi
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
