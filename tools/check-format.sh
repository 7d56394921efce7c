#!/usr/bin/env bash
# Fails (exit 1) when any C++ file under src/, tests/ or tools/*/ differs from what clang-format
# (.clang-format at the repository root) would write, listing the files; exit 0 when all match.
# Usage: tools/check-format.sh [FILE...]   (no arguments: every tracked C++ file in those folders)
set -euo pipefail
cd "$(dirname "$0")/.."
CLANG_FORMAT=${CLANG_FORMAT:-clang-format}
if ! command -v "$CLANG_FORMAT" >/dev/null 2>&1; then
  echo "check-format: $CLANG_FORMAT not found (tools/setup-deps.sh installs clang-format)" >&2
  exit 2
fi
if [ "$#" -gt 0 ]; then
  files=("$@")
else
  mapfile -t files < <(git ls-files -- 'src/*.h' 'src/*.cpp' 'src/*.h.in' 'tests/*.h' 'tests/*.cpp' \
                                        'tools/*/*.h' 'tools/*/*.cpp' | grep -v '\.in$')
fi
# One clang-format run over all files; its diagnostics name each differing file ("FILE:LINE:COL: error").
mapfile -t bad < <("$CLANG_FORMAT" --dry-run -Werror "${files[@]}" 2>&1 | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error:.*/\1/p' | sort -u)
if [ "${#bad[@]}" -gt 0 ]; then
  echo "check-format: ${#bad[@]} of ${#files[@]} files differ from clang-format (run clang-format -i on them):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files match clang-format"
