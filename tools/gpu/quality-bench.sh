#!/usr/bin/env bash
# GPU-machine figures for issue 14 (run there from a device-pack bundle, like tools/gpu/bench.sh):
#   tools/gpu/quality-bench.sh SOURCE_DIR
# Prints, per quality preset and size, the --bench frame median and the start-up line, then the
# start-up to first frame at 64^3 cold (empty program cache) and warm (cache filled by the cold run).
# Everything is also written under $OUT when it is set.
set -u
src=${1:?usage: tools/gpu/quality-bench.sh SOURCE_DIR}
[[ -e $src ]] || { mkdir -p "$(dirname "$src")" && ln -s "$PWD" "$src"; }
out=${OUT:-/tmp}
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader 2>/dev/null
summary() { # the start-up total and the frame median of one --bench output
  python3 -c '
import json, sys
for line in open(sys.argv[1]):
    j = json.loads(line)
    if j.get("item") == "startup":
        print("  startup %.0f ms wall, %.0f ms cpu, cache %s" % (j["total_wall_ms"], j["total_cpu_ms"], j.get("program_cache")))
    elif "passes" in j:
        f = j["frame"]  # gpu: the timestamp span of the frame; cpu: recording it
        print("  frame gpu median %.2f ms p95 %.2f ms over %d of %d frames; cpu %.2f ms (%s)" % (
            f["gpu_ms_median"], f["gpu_ms_p95"], f["gpu_samples"], f["samples"], f["cpu_ms_median"], j["timing"]))
' "$1"
}
for q in low medium high; do
  for size in 640x360 1280x720 1920x1080; do
    echo "== $q $size"
    .gpu/run terranaut --bench --backend egl --quality "$q" --size "$size" --frames 240 >"$out/q_${q}_$size.json"
    summary "$out/q_${q}_$size.json"
  done
done
cache=$(mktemp -d)
for run in cold warm; do
  echo "== start-up 64^3 $run"
  TERRANAUT_CACHE_DIR=$cache .gpu/run terranaut --bench --backend egl --frames 1 >"$out/startup_$run.json"
  summary "$out/startup_$run.json"
done
