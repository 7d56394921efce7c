#!/usr/bin/env bash
# Fails (exit 1) on a literal binding slot: a number as the unit/binding argument of a bind call in
# src/passes/, src/planet/ or src/astronaut/gpu/ (glBindTextureUnit, glBindImageTexture, glBindSampler,
# glBindBufferBase, and gl::ScopedBindings' texture/image/uniformBuffer/storageBuffer), or `binding = <number>` in a
# shader under glsl/ (except glsl/lib/slots.glsl, where the numbers are named, and the planet and
# astronaut layouts, mirrored by src/planet/mc_gpu_layout.h and src/astronaut/gpu/). Slots are named
# in glsl/lib/slots.glsl and src/passes/slots.h (tests/passes/slots_test.cpp keeps them equal).
# Usage: tools/check-slots.sh [ROOT]   (default: the repository; ctest also runs it on a bad fixture)
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root"
cpp='(glBindTextureUnit|glBindImageTexture|glBindSampler)\( *[0-9]|glBindBufferBase\( *GL_[A-Z_]+, *[0-9]|\.(texture|image|sampler|uniformBuffer|storageBuffer)\( *[0-9]|\.bindBase\( *GL_[A-Z_]+, *[0-9]'
bad=$( (grep -rnE "$cpp" --include='*.cpp' --include='*.h' src/passes src/planet src/astronaut/gpu 2>/dev/null || true;
        grep -rnE 'binding *= *[0-9]' --include='*.glsl' glsl 2>/dev/null |
          grep -vE '^glsl/(lib/slots\.glsl|planet/|astronaut/)' || true) )
if [ -n "$bad" ]; then
  echo "check-slots: literal binding slots (name them in glsl/lib/slots.glsl + src/passes/slots.h):" >&2
  printf '%s\n' "$bad" | sed 's/^/  /' >&2
  exit 1
fi
echo "check-slots: no literal binding slot in src/passes/, src/planet/, src/astronaut/gpu/ or the pass shaders"
