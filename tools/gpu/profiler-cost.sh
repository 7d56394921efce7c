#!/usr/bin/env bash
# What the F3 profiler overlay costs: --timedemo of the bench scene (assets/scripts/bench.txt) with and
# without --hud-profiler, alternating runs on the same machine and size, then the median frame time of
# each and the difference. Timing mode is the same in both (timedemo times every pass), so the
# difference is the overlay's own drawing.
#   tools/gpu/profiler-cost.sh [--bin PATH] [--size WxH] [--frames N] [--runs R] [--shader-dir DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=$root/build/terranaut shaders=$root/glsl size=1280x720 frames=240 runs=2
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
median() { tail -n 1 | python3 -c "import json,sys; print(json.load(sys.stdin)['frame_ms']['median'])"; }
off=() on=()
for ((i = 0; i < runs; ++i)); do
  off+=("$("$bin" --timedemo "$root/assets/scripts/bench.txt" --frames "$frames" --size "$size" --shader-dir "$shaders" 2>/dev/null | median)")
  on+=("$("$bin" --timedemo "$root/assets/scripts/bench.txt" --frames "$frames" --size "$size" --shader-dir "$shaders" --hud-profiler 2>/dev/null | median)")
done
renderer=$("$bin" --gl-info 2>/dev/null | python3 -c "import json,sys; print(json.load(sys.stdin)['renderer'])")
python3 - "$size" "$frames" "$renderer" "${off[*]}" "${on[*]}" <<'PY'
import statistics, sys
size, frames, renderer, off, on = sys.argv[1], sys.argv[2], sys.argv[3], list(map(float, sys.argv[4].split())), list(map(float, sys.argv[5].split()))
a, b = statistics.median(off), statistics.median(on)
print(f"profiler overlay at {size}, {frames} frames, {renderer}: frame median off {a:.3f} ms, on {b:.3f} ms, "
      f"overlay {b - a:+.3f} ms ({(b - a) / a * 100:+.1f}%); runs off {off} on {on}")
PY
