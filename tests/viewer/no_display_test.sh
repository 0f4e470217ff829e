#!/usr/bin/env bash
# Without a display dfview prints one line naming the headless command and exits non-zero.
#   no_display_test.sh DFVIEW
set -uo pipefail
# No display server named, no driver asked for: what a CI runner or an ssh session has.
output=$(env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER "$1" 2>&1)
status=$?
echo "exit status $status: $output"
[ "$status" -ne 0 ] || { echo "FAIL: dfview exited 0 without a display"; exit 1; }
[ "$(printf '%s\n' "$output" | wc -l)" -eq 1 ] || { echo "FAIL: more than one line"; exit 1; }
case "$output" in
  *"--headless --frames"*"-o "*) echo "ok" ;;
  *) echo "FAIL: the message does not name the headless command"; exit 1 ;;
esac
