#version 450 core
// Bloom upsample: 3x3 tent (1-2-1) of the coarser level, added to this level's downsample, so the
// finest level ends up holding the sum of every level's blur (normalised by the mix).
#include "lib/slots.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = BLOOM_SOURCE_UNIT) uniform sampler2D uLow;  // the coarser accumulated level
layout(binding = BLOOM_CHAIN_UNIT) uniform sampler2D uBase; // the down chain
layout(binding = OUT_IMAGE, rgba16f) uniform writeonly image2D uOut;
// Mirror: passes::BloomUpParams (src/passes/pass_params.h), one upload per level.
layout(std140, binding = PASS_BLOCK) uniform BloomUpParams {
  float uLowLod;
  float uBaseLod;
  int uHasBase; // 0: output the tent only
};

vec3 tent(sampler2D s, vec2 uv, vec2 t, float lod) {
  vec3 r = textureLod(s, uv, lod).rgb * 4.0;
  r += (textureLod(s, uv + vec2(-t.x, 0), lod).rgb + textureLod(s, uv + vec2(t.x, 0), lod).rgb +
        textureLod(s, uv + vec2(0, -t.y), lod).rgb + textureLod(s, uv + vec2(0, t.y), lod).rgb) * 2.0;
  r += textureLod(s, uv + vec2(-t.x, -t.y), lod).rgb + textureLod(s, uv + vec2(t.x, -t.y), lod).rgb +
       textureLod(s, uv + vec2(-t.x, t.y), lod).rgb + textureLod(s, uv + vec2(t.x, t.y), lod).rgb;
  return r / 16.0;
}

void main() {
  ivec2 q = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(uOut);
  if (any(greaterThanEqual(q, size))) return;
  vec2 uv = (vec2(q) + 0.5) / vec2(size);
  vec3 c = tent(uLow, uv, 1.0 / vec2(size), uLowLod); // radius: one texel of this level
  if (uHasBase != 0) c += texelFetch(uBase, q, int(uBaseLod)).rgb;
  imageStore(uOut, q, vec4(c, 1.0));
}
