#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz/, clang-14 with -fsanitize=fuzzer,address,undefined) in
# build-fuzz/ and runs them.
#   tools/fuzz.sh                       build, then the short ctest run (what CI does, ~60 s in all)
#   tools/fuzz.sh --seconds N [NAME..]  build, then fuzz each harness (default: all) for N seconds,
#                                       keeping new inputs in build-fuzz/fuzz-corpus/NAME; crashes go
#                                       to build-fuzz/fuzz-artifacts/ (copy them into tests/fuzz/corpus/NAME)
#   tools/fuzz.sh --build-only          build only
# Environment: FUZZ_JOBS (parallel fuzz workers per harness, default 1), FUZZ_BUILD (build dir).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${FUZZ_BUILD:-$root/build-fuzz}
seconds="" build_only=0 names=()
while [[ $# -gt 0 ]]; do
  case $1 in
  --seconds) seconds=$2; shift 2 ;;
  --build-only) build_only=1; shift ;;
  -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
  -*) echo "fuzz.sh: unknown argument $1" >&2; exit 2 ;;
  *) names+=("$1"); shift ;;
  esac
done
cc=$(command -v clang-14 || true) cxx=$(command -v clang++-14 || true)
if [[ -z $cxx ]] || ! compgen -G "/usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a" >/dev/null; then
  echo "fuzz.sh: needs clang-14 and libfuzzer-14-dev (tools/setup-deps.sh installs them)" >&2
  exit 1
fi
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTERRANAUT_FUZZ=ON \
  -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" "${launcher[@]}" >/dev/null
cmake --build "$build" -j"$(nproc)"
((build_only)) && exit 0
cd "$build"
if [[ -z $seconds ]]; then
  exec ctest --output-on-failure -L fuzz
fi
if ((${#names[@]} == 0)); then
  for f in "$root"/tests/fuzz/*_fuzz.cpp; do n=$(basename "$f" _fuzz.cpp); names+=("$n"); done
fi
mkdir -p fuzz-artifacts
for n in "${names[@]}"; do
  mkdir -p "fuzz-corpus/$n"
  dict=() seeds=("$root/tests/fuzz/corpus/$n")
  [[ -f $root/tests/fuzz/dict/$n.dict ]] && dict=(-dict="$root/tests/fuzz/dict/$n.dict")
  while read -r harness dirs; do # the extra seed folders (tests/fuzz/seeds.txt)
    if [[ $harness == "$n" ]]; then for d in $dirs; do seeds+=("$root/$d"); done; fi
  done <"$root/tests/fuzz/seeds.txt"
  echo "fuzz.sh: $n for ${seconds}s" >&2
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "./fuzz_$n" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=768 -print_final_stats=1 \
    -jobs="${FUZZ_JOBS:-1}" -workers="${FUZZ_JOBS:-1}" -artifact_prefix="$build/fuzz-artifacts/$n-" "${dict[@]}" \
    "fuzz-corpus/$n" "${seeds[@]}" 2>&1 | tee "fuzz-$n.log" | grep -E "^#[0-9]+ +(DONE|INITED)|stat::|ERROR|SUMMARY|Test unit" || true
done
