#!/usr/bin/env bash
# GPU-machine figure for issue 19 (run there from a device-pack bundle, like tools/gpu/bench.sh):
#   tools/gpu/clouds-bench.sh SOURCE_DIR [SIZE...]
# Runs --bench with clouds and with --noclouds at each size (default 1920x1080) and prints the
# Clouds.* passes (Clouds.shadowMap, Clouds.march, Clouds.composite: GPU and CPU ms, median and p95),
# DeferredLighting (it samples the cloud shadow map)
# and the two frame totals. The raw JSON goes to $OUT/clouds_bench_<size>[_noclouds].json when $OUT is set.
set -u
src=${1:?usage: tools/gpu/clouds-bench.sh SOURCE_DIR [SIZE...]}
shift
sizes=("${@:-1920x1080}")
[[ -e $src ]] || { mkdir -p "$(dirname "$src")" && ln -s "$PWD" "$src"; }
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader 2>/dev/null
for size in ${sizes[@]}; do
  for mode in clouds noclouds; do
    flag=; [[ $mode == noclouds ]] && flag=--noclouds
    out="${OUT:-/tmp}/clouds_bench_${size}_${mode}.json"
    .gpu/run terranaut --bench --backend egl --size "$size" --frames 240 $flag > "$out"
    echo "== $size $mode"
    python3 - "$out" <<'PY' || tail -c 3000 "$out"
import json, sys
for line in open(sys.argv[1]):
    line = line.strip()
    if not line.startswith('{'):
        continue
    j = json.loads(line)
    if 'passes' not in j:
        continue
    passes = j['passes']
    rows = passes.items() if isinstance(passes, dict) else [(p.get('name'), p) for p in passes]
    for name, p in rows:
        if name and (name.startswith('Clouds.') or name == 'DeferredLighting'):
            print(name, json.dumps(p))
    for k in ('frame', 'frame_ms', 'renderer', 'timing'):
        if k in j:
            print(k, json.dumps(j[k]))
PY
  done
done
