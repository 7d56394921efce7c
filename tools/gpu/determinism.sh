#!/usr/bin/env bash
# Where the game's state comes from on this machine: the C library, the CPU, and the seed-1 spawn
# scene's --dump-state (density hash, astronaut position, state hash) for the driver table's game
# scenes. Compare with the same lines on the development machine: tools/gpu/determinism.sh SOURCE_DIR
# [RUNNER] (RUNNER: .gpu/run on the GPU machine; empty runs build/terranaut).
set -u
src=${1:?usage: tools/gpu/determinism.sh SOURCE_DIR [RUNNER]}
runner=${2:-}
bin=terranaut
[[ -z $runner ]] && bin=$src/build/terranaut
ldd --version 2>&1 | head -1
grep -m1 "model name" /proc/cpuinfo
for q in low high; do
  state=$(mktemp)
  $runner $bin --headless --size 320x180 --frames 12 --nohud --quality "$q" --shader-dir "$src/glsl" \
    --dump-state "$state" >/dev/null 2>&1
  python3 - "$state" "$q" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
a = d["astronaut"]
print(f"{sys.argv[2]}: density {d['density']['xxh64']} triangles {d['terrain_triangles']} "
      f"position {[round(v, 5) for v in a['position']]} state {d['state_hash']}")
PY
  rm -f "$state"
done
