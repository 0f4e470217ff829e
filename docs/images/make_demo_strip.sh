#!/usr/bin/env bash
# Regenerates docs/images/demo_strip.png, the README's picture of the built-in demo: four
# frames (0 s, 1.5 s, 3 s and 5.5 s) rendered headless by dfview, side by side at half size.
#   docs/images/make_demo_strip.sh [BUILD_DIR]   (default build/release, configured if needed)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/release}
if [ "$build" = build/release ]; then
  cmake --preset release >/dev/null
fi
cmake --build "$build" --target dfview dfstrip
frames=$(mktemp -d)
trap 'rm -rf "$frames"' EXIT
"$build/viewer/dfview" --headless --frames 166 -o "$frames" >/dev/null
"$build/tools/dfstrip" --half docs/images/demo_strip.png \
  "$frames/frame_0000.png" "$frames/frame_0045.png" "$frames/frame_0090.png" "$frames/frame_0165.png"
