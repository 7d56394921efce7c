#!/usr/bin/env bash
# Long fuzzing on a many-core machine (the GPU machine has 16 cores and idles while it waits for us):
#   tools/gpu/fuzz-many.sh SECONDS PROCS RUNNER HARNESS...
# runs PROCS independent libFuzzer processes of each HARNESS (fuzz_<name>, run through RUNNER, e.g.
# .gpu/run) for SECONDS, each with its own -seed and scratch corpus, over the committed seeds
# (tests/fuzz/corpus/<name> plus the folders tests/fuzz/seeds.txt lists for it), then prints per
# harness the executions summed over its processes and any crash. Crashes land in $OUT/fuzz/artifacts/;
# the logs and artifacts are also packed into $OUT/fuzz.tar.gz (the device returns at most 8 files).
# FUZZ_MAX_LEN=N caps input length (-max_len) for more executions per second (the Khronos seeds are
# up to 240 KB; the broken corpus is small).
set -u
secs=${1:?usage: fuzz-many.sh SECONDS PROCS RUNNER HARNESS...} procs=${2:?} runner=${3:?}
shift 3
out=${OUT:-/tmp}/fuzz
mkdir -p "$out/artifacts"
scratch=$(mktemp -d)
pids=()
for n in "$@"; do
  seeds=(tests/fuzz/corpus/"$n")
  while read -r harness dirs; do # the extra seed folders (tests/fuzz/seeds.txt)
    if [[ $harness == "$n" ]]; then for d in $dirs; do seeds+=("$d"); done; fi
  done <tests/fuzz/seeds.txt
  dict=()
  [[ -n ${FUZZ_MAX_LEN:-} ]] && dict+=(-max_len="$FUZZ_MAX_LEN")
  [[ -f tests/fuzz/dict/$n.dict ]] && dict+=(-dict=tests/fuzz/dict/$n.dict)
  for ((p = 0; p < procs; ++p)); do
    mkdir -p "$scratch/$n-$p"
    ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$runner" "fuzz_$n" -seed=$((p + 1)) -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
      -malloc_limit_mb=768 -print_final_stats=1 -artifact_prefix="$out/artifacts/$n-$p-" "${dict[@]}" \
      "$scratch/$n-$p" "${seeds[@]}" >"$out/$n-$p.log" 2>&1 &
    pids+=($!)
  done
done
wait "${pids[@]}"
for n in "$@"; do
  total=0 crashed=0
  for ((p = 0; p < procs; ++p)); do
    e=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/$n-$p.log" | tail -1)
    total=$((total + ${e:-0}))
    grep -qE "ERROR: |SUMMARY: |Test unit written" "$out/$n-$p.log" && crashed=$((crashed + 1))
  done
  echo "fuzz-many: $n: $total executions in $procs processes x ${secs} s; processes with a finding: $crashed"
done
ls "$out/artifacts"
tar -C "$out" -czf "${OUT:-/tmp}/fuzz.tar.gz" .
