#!/usr/bin/env bash
# The game's scripted end-to-end sessions under AddressSanitizer + UndefinedBehaviorSanitizer +
# LeakSanitizer (issue 17): builds the game, the soak test and the glTF corpus driver in build-asan/
# (-DTERRANAUT_SANITIZE=ON, -O1), then runs each session below at a tiny size and fails on any
# sanitizer report, a leak, or an exit code other than the one expected. Then the glTF loader over the
# broken-file corpus (tests/astronaut/corpus/) and, last, the soak test (tests/app/soak_test.cpp) under LSan.
#   tools/sanitized-e2e.sh                 what CI runs (tools/test.sh), a few minutes
#   SOAK_FRAMES=10000 tools/sanitized-e2e.sh   the long soak under LSan (README: Reliability)
# Leaks inside the GL driver (Mesa's compiler caches live until exit) are suppressed by library name
# in tests/sanitize/lsan.supp; a leak whose stack is ours still fails.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ASAN_BUILD:-$root/build-asan}
size=96x54
# -g1: line tables and function names, all a sanitizer report prints (file:line of every frame), and
# about a quarter less compile time than full -g (no variable or type information).
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTERRANAUT_SANITIZE=ON -DTERRANAUT_WERROR=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" >/dev/null
cmake --build "$build" -j"$(nproc)" --target terranaut soak_sanitized gltf_corpus_sanitized

bin=$build/terranaut
out=$build/sanitized-e2e
rm -rf "$out" && mkdir -p "$out"
export ASAN_OPTIONS="detect_leaks=1:exitcode=86:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=86"
export LSAN_OPTIONS="suppressions=$root/tests/sanitize/lsan.supp:print_suppressions=0"
export XDG_DATA_HOME=$out/xdg XDG_CACHE_HOME=$out/cache
# Mesa unloads its DRI driver (swrast_dri.so) in eglTerminate, before LeakSanitizer looks at exit: the few
# blocks the driver still holds from its globals then look leaked, allocated from an "<unknown module>"
# that no suppression can name. Preloading the driver keeps it mapped, so its globals stay roots
# (libasan has to come first in the preload list). Only the sessions get it, not the build.
preload=()
dri=/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so
[[ -f $dri ]] && preload=(env "LD_PRELOAD=$(gcc -print-file-name=libasan.so):$dri")
failures=0 n=0

# check NAME EXPECTED_RC COMMAND...: one run (under the driver preload); its stdout and stderr are kept
# in $out/NAME.out and $out/NAME.err. It fails on another exit code or any sanitizer report.
check() {
  local name=$1 want=$2
  shift 2
  n=$((n + 1))
  local start=$SECONDS rc=0
  (cd "$root" && "${preload[@]}" "$@") >"$out/$name.out" 2>"$out/$name.err" || rc=$?
  local report=""
  if grep -qE "ERROR: (Address|Leak)Sanitizer|runtime error:|SUMMARY: (Address|UndefinedBehavior|Leak)Sanitizer" "$out/$name.err"; then
    report=" (sanitizer report)"
  fi
  if [[ $rc -ne $want || -n $report ]]; then
    failures=$((failures + 1))
    echo "sanitized-e2e: FAIL $name: exit $rc, expected $want$report; stderr ($out/$name.err), end of stdout:" >&2
    head -40 "$out/$name.err" >&2
    tail -n 20 "$out/$name.out" >&2
  else
    echo "sanitized-e2e: ok   $name ($((SECONDS - start)) s)"
  fi
}
# run NAME EXPECTED_RC ARGS...: one game session.
run() {
  local name=$1 want=$2
  shift 2
  check "$name" "$want" "$bin" "$@"
}

common=(--headless --size "$size" --grid 32)
# Walk, sculpt with every brush, toggles, the final image and every dump.
run game_bench 0 "${common[@]}" --backend egl --frames 120 --script assets/scripts/bench.txt \
  --screenshot "$out/bench.png" --dump-state "$out/bench.json" --trace "$out/bench.trace.json" \
  --dump-graph "$out/bench.graph.json"
run game_high_views 0 "${common[@]}" --backend egl --quality high --frames 24 --script tests/data/scripts/toggles.txt \
  --view ao --screenshot "$out/ao.png"
run game_osmesa 0 "${common[@]}" --backend osmesa --frames 30 --script tests/data/scripts/brush_keys.txt \
  --screenshot "$out/osmesa.png"
# Save, undo and load back; export the mesh and the density.
run save 0 "${common[@]}" --backend egl --script tests/data/scripts/save_undo.txt --save "$out/game.sav" \
  --export-mesh "$out/mesh.obj" --export-density "$out/density.raw"
run load 0 "${common[@]}" --backend egl --frames 8 --load "$out/game.sav" --screenshot "$out/load.png"
# Record a session, then timedemo the recording.
mkdir -p "$out/frames"
run record 0 "${common[@]}" --backend egl --frames 60 --script tests/data/scripts/record_session.txt \
  --record "$out/rec.txt" --screenshot-every 20 "$out/frames"
run timedemo 0 --size "$size" --grid 32 --backend egl --timedemo "$out/rec.txt"
# The model viewer: a skinned sample with its clips.
run view_model 0 --headless --size "$size" --backend egl --frames 6 --view-model tests/data/gltf/Fox.gltf \
  --screenshot "$out/fox.png"
# Refused input: a clear error and exit 3/2, nothing else (the error paths allocate and unwind too).
printf 'not a script line\n' >"$out/bad_script.txt"
run bad_script 3 "${common[@]}" --backend egl --script "$out/bad_script.txt"
run bad_model 3 --headless --size "$size" --backend egl --frames 2 --view-model tests/data/gltf_broken/accessor_out_of_range.gltf
run bad_flags 2 --size 0x0

# The glTF loader over the broken-file corpus (a clean error for each) and the good models.
check gltf_corpus 0 "$build/tests/gltf_corpus_sanitized" tests/data/gltf_broken "$root"/tests/data/gltf/*.gltf \
  assets/astronaut.glb
# The soak under LSan: live GL objects back to baseline, no GL error, no leak at exit.
check soak 0 env TERRANAUT_SOAK_FRAMES="${SOAK_FRAMES:-900}" TERRANAUT_BIN="$bin" "$build/tests/soak_sanitized" \
  --gtest_filter='Soak.*'

if ((failures)); then
  echo "sanitized-e2e: $failures of $n sessions failed" >&2
  exit 1
fi
echo "sanitized-e2e: all $n sessions clean under ASan + UBSan + LSan"
