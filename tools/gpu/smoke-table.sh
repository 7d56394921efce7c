#!/usr/bin/env bash
# The real-scenes driver table (tools/smoke-scenes) on the GPU machine's NVIDIA egl, from a device-pack
# bundle holding terranaut and imgdiff: tools/gpu/smoke-table.sh SOURCE_DIR. Tolerance: the llvmpipe
# goldens' 0.001 first, so the table shows how far NVIDIA is from them; --out keeps the PNGs and diffs.
set -u
src=${1:?usage: tools/gpu/smoke-table.sh SOURCE_DIR}
[[ -e $src ]] || { mkdir -p "$(dirname "$src")" && ln -s "$PWD" "$src"; }
tools/gpu/wrap.sh terranaut /tmp/tn-smoke
tools/gpu/wrap.sh imgdiff /tmp/tn-imgdiff
tools/smoke-scenes --backends egl --bin /tmp/tn-smoke --imgdiff /tmp/tn-imgdiff --shader-dir "$src/glsl" \
  --out "${OUT:-/tmp}/smoke"
