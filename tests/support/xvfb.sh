# Shell functions for the tests that open a real window under Xvfb (tests/viewer and
# tests/bgi): source this file, then call them.

# Exits 77 (ctest's SKIP_RETURN_CODE) when xvfb-run is missing.
require_xvfb_run() {
  if ! command -v xvfb-run >/dev/null 2>&1; then
    echo "SKIPPED: xvfb-run is not installed (Debian package xvfb, which ./dev test installs)"
    exit 77
  fi
}

# Runs a bash script (one string) under a fresh X server with a 24-bit screen (xvfb-run's
# default is 8-bit, which would quantise the colours). The script can call the functions of
# this file: XVFB_SUPPORT names it there.
run_under_xvfb() {
  XVFB_SUPPORT=${BASH_SOURCE[0]} xvfb-run -a -s "-screen 0 1024x768x24" \
    bash -c 'set -euo pipefail; source "$XVFB_SUPPORT"; '"$1"
}

# Waits up to 60 s for a line matching PATTERN (grep) in FILE while process PID lives; fails,
# showing the files named after PID, when it does not come (and stops the process).
wait_for_line() {
  local file=$1 pattern=$2 pid=$3
  shift 3
  for _ in $(seq 600); do
    grep -q "$pattern" "$file" 2>/dev/null && return 0
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  grep -q "$pattern" "$file" 2>/dev/null && return 0
  echo "no line matching '$pattern' in $file:"
  cat "$file" "$@" 2>/dev/null || true
  kill "$pid" 2>/dev/null || true
  return 1
}
