#!/usr/bin/env bash
# Builds everything with warnings as errors and runs every test (ctest: unit, GL on egl + osmesa,
# screenshot goldens, end-to-end scripts, the sanitized glTF corpus, the glTF validator, the fuzzers, the
# sanitized game sessions).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/setup-deps.sh"
# Formatting first: a file clang-format would change fails the run in seconds (tools/check-format.sh).
"$root/tools/check-format.sh"
if command -v npm >/dev/null 2>&1 && [[ -f "$root/tools/gltf-validate/package-lock.json" ]]; then
  (cd "$root/tools/gltf-validate" && npm ci --silent --no-audit --no-fund >/dev/null 2>&1) ||
    echo "test.sh: npm ci for gltf-validator failed; the validator test will report it" >&2
fi
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTERRANAUT_WERROR=ON >/dev/null
cmake --build "$root/build" -j"$(nproc)"
cd "$root/build"
ctest -j"$(nproc)" --output-on-failure --timeout 900
# The GL unit tests again on the other headless backend (egl ran above).
TERRANAUT_TEST_BACKEND=osmesa ctest -j"$(nproc)" --output-on-failure --timeout 900 -L "^(gl|passes)$"
# The libFuzzer harnesses (tests/fuzz/, clang-14 ASan+UBSan build in build-fuzz/), about 60 s in all.
"$root/tools/fuzz.sh"
# The game's scripted sessions and the soak under ASan + UBSan + LSan (build-asan/), a few minutes.
"$root/tools/sanitized-e2e.sh"
