#!/usr/bin/env bash
# One device call's worth of GPU measurements (the device machine is often refused, so everything
# is batched): tools/gpu/all.sh SOURCE_DIR. Runs bench.sh, planet-bench.sh, quality-bench.sh and any
# other tools/gpu/*-bench.sh present, each with its own output folder, then packs every output into
# $OUT/gpu.tar.gz (the device returns at most 8 files). Each script's stdout also goes to the console.
set -u
src=${1:?usage: tools/gpu/all.sh SOURCE_DIR}
final=${OUT:-/tmp}
work=$(mktemp -d)
for s in tools/gpu/bench.sh tools/gpu/smoke-table.sh tools/gpu/*-bench.sh tools/gpu/*-cost.sh; do
  [[ -x $s ]] || continue
  name=$(basename "$s" .sh)
  mkdir -p "$work/$name"
  echo "######## $name"
  if [[ $name == bench ]]; then
    OUT="$work/$name" timeout 180 "$s" "$src" 1920x1080 3840x2160 2>&1 | tee "$work/$name/console.txt"
  elif [[ $name == profiler-cost ]]; then # takes a binary, not the source dir
    tools/gpu/wrap.sh terranaut "$work/tn"
    timeout 180 "$s" --bin "$work/tn" --shader-dir "$src/glsl" --size 1920x1080 2>&1 | tee "$work/$name/console.txt"
  else
    OUT="$work/$name" timeout 180 "$s" "$src" 2>&1 | tee "$work/$name/console.txt"
  fi
  tar -C "$work" -czf "$final/gpu.tar.gz" .  # after each script, so a timeout still returns the rest
done
