#!/usr/bin/env bash
# dfview --headless writes, frame for frame, the same PNG files as dfrender for a .dfs scene
# (a `frame` sequence, keyframes or a still picture): the viewer plays scenes as the script
# library defines them. dfview draws on one thread, dfrender on two: the thread count changes
# no pixel.
#   dfview_matches_dfrender.sh DFVIEW DFRENDER SCENE WORK_DIR
set -euo pipefail
dfview=$1
dfrender=$2
scene=$3
work=$4
rm -rf "$work"
mkdir -p "$work/dfview" "$work/dfrender"
"$dfview" "$scene" --headless --threads 1 -o "$work/dfview" >/dev/null
"$dfrender" -q --threads 2 "$scene" -o "$work/dfrender/frame_%04d.png"
count=0
for expected in "$work"/dfrender/*.png; do
  actual="$work/dfview/$(basename "$expected")"
  [ -f "$actual" ] || { echo "FAIL: dfview wrote no $(basename "$expected")"; exit 1; }
  cmp -s "$expected" "$actual" || { echo "FAIL: $(basename "$expected") differs"; exit 1; }
  count=$((count + 1))
done
extra=$(ls "$work/dfview" | wc -l)
[ "$extra" -eq "$count" ] || { echo "FAIL: dfview wrote $extra frames, dfrender $count"; exit 1; }
echo "ok: $count frames equal"
