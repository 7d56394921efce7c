#!/usr/bin/env bash
# Planet measurements for the GPU machine (issue 13), run there from a device-pack bundle (README "GPU machine"):
#   tools/gpu/planet-bench.sh SOURCE_DIR
# SOURCE_DIR is the absolute source path the binary was built in (glsl/ and assets/ are found there); it
# is linked to this working tree. Prints the planet --bench lines (per grid 64/128/256: planet_march full
# re-march GPU ms, planet_edit edit-to-remesh per brush radius 2/4/8 cells, planet_memory mesh bytes),
# then the frame summary of a 1920x1080 --bench run at --grid 128 and --grid 256 (the frame budget
# decides the default grid). Everything also lands in $OUT/planet_bench_<grid>.json when $OUT is set.
set -u
src=${1:?usage: tools/gpu/planet-bench.sh SOURCE_DIR}
[[ -e $src ]] || { mkdir -p "$(dirname "$src")" && ln -s "$PWD" "$src"; }
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader 2>/dev/null
first=1
for grid in 128 256; do
  out="${OUT:-/tmp}/planet_bench_$grid.json"
  .gpu/run terranaut --bench --backend egl --size 1920x1080 --frames 240 --grid "$grid" > "$out"
  echo "== exit $? (grid $grid)"
  if [[ $first == 1 ]]; then grep '"item":"planet_' "$out"; first=0; fi
  echo "== frame summary at --grid $grid"
  tail -n 1 "$out" | tail -c 3000
  echo
done
