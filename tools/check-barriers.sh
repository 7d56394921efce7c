#!/usr/bin/env bash
# Fails (exit 1) on a glMemoryBarrier call in src/ outside src/render_graph/ that does not say why it
# cannot be a graph usage: the call line or one of the three lines above it must hold a comment
# `barrier-outside-graph: <reason>` (e.g. a synchronous host read-back helper). Everywhere else the
# render graph derives the barriers from the passes' declared usages (src/render_graph/barriers.cpp);
# one-off work outside a frame runs through render_graph::ImmediateGraph (src/render_graph/gl_backend.h).
# Usage: tools/check-barriers.sh [ROOT]   (default: the repository; ctest also runs it on a bad fixture)
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root"
bad=$(find src -path src/render_graph -prune -o -type f \( -name '*.cpp' -o -name '*.h' \) -print 2>/dev/null |
  sort | xargs -r awk '
    FNR == 1 { h1 = h2 = h3 = "" }
    {
      code = $0
      sub(/\/\/.*/, "", code) # a mention in a comment is not a call
      if (code ~ /glMemoryBarrier(ByRegion)?[ \t]*\(/ && (h1 h2 h3 $0) !~ /barrier-outside-graph: *[^ ]/)
        printf "%s:%d: %s\n", FILENAME, FNR, $0
      h3 = h2; h2 = h1; h1 = $0
    }')
if [ -n "$bad" ]; then
  echo "check-barriers: glMemoryBarrier outside src/render_graph/ (declare a graph usage instead, or" >&2
  echo "  say why it cannot be one in a '// barrier-outside-graph: <reason>' comment just above):" >&2
  printf '%s\n' "$bad" | sed 's/^/  /' >&2
  exit 1
fi
echo "check-barriers: every glMemoryBarrier outside src/render_graph/ says why"
