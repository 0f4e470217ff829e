#!/usr/bin/env bash
# Builds (if needed) and runs the libFuzzer targets of fuzz/targets/ with their corpora.
#
#   fuzz/run.sh TARGET SECONDS   run one target (png, render, script) for SECONDS
#   fuzz/run.sh all SECONDS      run every target for SECONDS each, one after the other
#   fuzz/run.sh merge TARGET     minimise the working corpus into fuzz/corpus/TARGET (to commit)
#   fuzz/run.sh list             the targets
#
# The committed corpus fuzz/corpus/TARGET is only read; new inputs go to the working corpus
# build/fuzz/corpus/TARGET, crashes to build/fuzz/artifacts/TARGET/, the log of each run to
# build/fuzz/logs/. Exits non-zero if a target crashes, leaks, runs out of memory or times out.
# Runs at nice 19: the machines this runs on are shared.
set -euo pipefail
cd "$(dirname "$0")/.."

build=build/fuzz
timeout_seconds=${DF_FUZZ_TIMEOUT:-60}  # one input taking longer than this is a hang (wall
                                        # time, at nice 19 on a shared machine)
rss_limit_mb=${DF_FUZZ_RSS_MB:-2048}   # more memory than this in all is a failure,
malloc_limit_mb=${DF_FUZZ_MALLOC_MB:-512} # and so is one allocation of more than this

targets() {
  for f in fuzz/targets/fuzz_*.cpp; do
    f=${f##*/fuzz_}
    echo "${f%.cpp}"
  done
}

usage() {
  echo "usage: fuzz/run.sh TARGET|all SECONDS | fuzz/run.sh merge TARGET | fuzz/run.sh list" >&2
  echo "targets: $(targets | tr '\n' ' ')" >&2
  exit 2
}

check_target() {
  targets | grep -qx "$1" || { echo "fuzz/run.sh: no target '$1'" >&2; usage; }
}

build_target() {
  if [ ! -f "$build/build.ninja" ]; then
    cmake --preset fuzz >/dev/null
  fi
  nice -n 19 cmake --build --preset fuzz --target "fuzz_$1" -j2
}

# Seeds that are not committed under fuzz/corpus but taken from the repository each time.
extra_seeds() {
  local target=$1 dir=$build/seeds/$1
  rm -rf "$dir"
  mkdir -p "$dir"
  case "$target" in
    png) find tests/golden -name '*.png' -exec cp {} "$dir"/ \; ;;
    script) [ -d examples/scenes ] && find examples/scenes -name '*.dfs' -exec cp {} "$dir"/ \; ;;
  esac
  echo "$dir"
}

options() {
  local target=$1
  echo "-timeout=$timeout_seconds -rss_limit_mb=$rss_limit_mb -malloc_limit_mb=$malloc_limit_mb"
  echo "-print_final_stats=1"
  [ -f "fuzz/dict/$target.dict" ] && echo "-dict=fuzz/dict/$target.dict"
  return 0
}

run_target() {
  local target=$1 seconds=$2
  check_target "$target"
  build_target "$target"
  local work=$build/corpus/$target artifacts=$build/artifacts/$target/ logs=$build/logs
  mkdir -p "$work" "$artifacts" "$logs" "fuzz/corpus/$target"
  local seeds log
  seeds=$(extra_seeds "$target")
  log=$logs/$target-$(date +%Y%m%d-%H%M%S).log
  echo "fuzz/run.sh: $target for ${seconds}s (log $log)"
  local status=0
  # shellcheck disable=SC2046
  nice -n 19 "$build/fuzz/fuzz_$target" $(options "$target") -max_total_time="$seconds" \
    -artifact_prefix="$artifacts" "$work" "fuzz/corpus/$target" "$seeds" >"$log" 2>&1 || status=$?
  grep -E '^(#[0-9]+[[:space:]]+DONE|stat::number_of_executed_units|stat::peak_rss_mb)' "$log" || true
  if [ "$status" -ne 0 ]; then
    tail -n 60 "$log" >&2
    echo "fuzz/run.sh: $target FAILED (exit $status); the input is in $artifacts" >&2
    echo "  reproduce: $build/fuzz/fuzz_$target $artifacts<file>" >&2
  fi
  return "$status"
}

merge_target() {
  local target=$1
  check_target "$target"
  build_target "$target"
  local merged=$build/merged/$target seeds
  seeds=$(extra_seeds "$target")
  rm -rf "$merged"
  mkdir -p "$merged" "$build/corpus/$target"
  nice -n 19 "$build/fuzz/fuzz_$target" $(options "$target") -merge=1 "$merged" \
    "fuzz/corpus/$target" "$build/corpus/$target" "$seeds"
  rm -rf "fuzz/corpus/$target"
  mv "$merged" "fuzz/corpus/$target"
  echo "fuzz/run.sh: fuzz/corpus/$target has $(find "fuzz/corpus/$target" -type f | wc -l) files," \
       "$(du -sk "fuzz/corpus/$target" | cut -f1) KiB"
}

[ $# -ge 1 ] || usage
case "$1" in
  list) targets ;;
  merge) [ $# -eq 2 ] || usage; merge_target "$2" ;;
  all)
    [ $# -eq 2 ] || usage
    failed=()
    for t in $(targets); do
      run_target "$t" "$2" || failed+=("$t")
    done
    if [ ${#failed[@]} -ne 0 ]; then
      echo "fuzz/run.sh: failed: ${failed[*]}" >&2
      exit 1
    fi
    ;;
  *) [ $# -eq 2 ] || usage; run_target "$1" "$2" ;;
esac
