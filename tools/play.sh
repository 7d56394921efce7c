#!/usr/bin/env bash
# Builds Terranaut (Release) and runs it: a window when a display exists, otherwise a headless
# scripted render to terranaut.png (640x360, 240 frames: well under a minute on llvmpipe, with a
# progress line on a terminal). Extra arguments go to the game (e.g. --seed 7, --noclouds).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/setup-deps.sh"
cmake -S "$root" -B "$root/build-release" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTERRANAUT_TESTS=OFF >/dev/null
cmake --build "$root/build-release" --target terranaut
bin="$root/build-release/terranaut"
if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]]; then
  exec "$bin" "$@"
fi
out="$root/terranaut.png"
"$bin" --headless --size 640x360 --frames 240 --script "$root/assets/scripts/demo.txt" --screenshot "$out" "$@"
echo "no display: rendered a headless frame to $out"
