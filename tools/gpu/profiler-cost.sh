#!/usr/bin/env bash
# What the F3 profiler overlay costs the frame: the bench scene (assets/scripts/bench.txt) headless with
# and without --hud-profiler, alternating runs on the same machine and size, each run's wall ms per
# frame from --dump-state, then the median of each side and the difference. "on" pays everything F3
# adds: the overlay's drawing and, on llvmpipe, the glFinish per pass that its finish-cpu timings need
# (on a GPU the timestamp queries run either way).
#   tools/gpu/profiler-cost.sh [--bin PATH] [--size WxH] [--frames N] [--runs R] [--shader-dir DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=$root/build/terranaut shaders=$root/glsl size=1280x720 frames=240 runs=3
while [[ $# -gt 0 ]]; do
  case $1 in
  --bin) bin=$2; shift 2 ;;
  --size) size=$2; shift 2 ;;
  --frames) frames=$2; shift 2 ;;
  --runs) runs=$2; shift 2 ;;
  --shader-dir) shaders=$2; shift 2 ;;
  *) echo "profiler-cost: unknown argument $1" >&2; exit 2 ;;
  esac
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run() { # extra flags...; prints wall ms per frame
  "$bin" --headless --script "$root/assets/scripts/bench.txt" --frames "$frames" --size "$size" \
    --shader-dir "$shaders" --dump-state "$tmp/s.json" "$@" 2>/dev/null
  python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['wall_ms_per_frame'])" "$tmp/s.json"
}
off=() on=()
for ((i = 0; i < runs; ++i)); do
  off+=("$(run)")
  on+=("$(run --hud-profiler)")
done
renderer=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['renderer'])" "$tmp/s.json")
python3 - "$size" "$frames" "$renderer" "${off[*]}" "${on[*]}" <<'PY'
import statistics, sys
size, frames, renderer = sys.argv[1:4]
off, on = list(map(float, sys.argv[4].split())), list(map(float, sys.argv[5].split()))
a, b = statistics.median(off), statistics.median(on)
print(f"profiler overlay, bench scene {size} x {frames} frames on {renderer}: ms/frame off {a:.3f}, on {b:.3f}, "
      f"F3 costs {b - a:+.3f} ms ({(b - a) / a * 100:+.1f}%)  [runs off {off} on {on}]")
PY
