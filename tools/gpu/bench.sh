#!/usr/bin/env bash
# GPU-machine measurement batch (run there from a device-pack bundle, see README "GPU machine"):
#   tools/gpu/bench.sh SOURCE_DIR [SIZE...]
# SOURCE_DIR is the absolute source path the binary was built in (it finds glsl/ and assets/ there);
# it is linked to this working tree. Prints --gl-info, then one --bench JSON per size, also written
# to $OUT/bench_<size>.json when $OUT is set.
set -u
src=${1:?usage: tools/gpu/bench.sh SOURCE_DIR [SIZE...]}
shift
sizes=("${@:-1920x1080 3840x2160}")
[[ -e $src ]] || { mkdir -p "$(dirname "$src")" && ln -s "$PWD" "$src"; }
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader 2>/dev/null
.gpu/run terranaut --gl-info
for size in ${sizes[@]}; do
  echo "== bench $size"
  .gpu/run terranaut --bench --backend egl --size "$size" --frames 240 | tee "${OUT:-/tmp}/bench_$size.json" | tail -c 4000
done
