#version 450 core
// Bloom downsample (Jimenez, CoD:AW 2014): 13 bilinear taps as five overlapping 2x2 boxes (weights
// 0.5 centre, 0.125 corners). The first mip weights each box by 1/(1+luma) (partial Karis average)
// so single-pixel fireflies cannot flicker into the whole chain.
// BOX4 (quality low, the chain starting at 1/4 res): a 4x4 box of the source instead, four bilinear
// taps at the centres of its 2x2 quadrants, Karis-weighted like the boxes above. CPU reference:
// tests/passes/bloom_test.cpp (Bloom.QuarterStartFirstLevelIsAKarisWeighted4x4Box).
#include "lib/slots.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = BLOOM_SOURCE_UNIT) uniform sampler2D uSrc; // mip-nearest, bilinear, clamp
layout(binding = OUT_IMAGE, rgba16f) uniform writeonly image2D uOut;
// Mirror: passes::BloomDownParams (src/passes/pass_params.h), one upload per level.
layout(std140, binding = PASS_BLOCK) uniform BloomDownParams {
  float uSrcLod;
  int uKaris;
};

float luma(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }
vec3 tap(vec2 uv, vec2 texel, vec2 o) { return textureLod(uSrc, uv + o * texel, uSrcLod).rgb; }

void main() {
  ivec2 q = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(uOut);
  if (any(greaterThanEqual(q, size))) return;
  vec2 uv = (vec2(q) + 0.5) / vec2(size);
  vec2 texel = 1.0 / vec2(textureSize(uSrc, int(uSrcLod)));
#ifdef BOX4
  // The output texel covers source texels 4q .. 4q+3 (exactly, when the source is 4x the output).
  vec3 quads[4] = vec3[4](tap(uv, texel, vec2(-1, -1)), tap(uv, texel, vec2(1, -1)), tap(uv, texel, vec2(-1, 1)),
                          tap(uv, texel, vec2(1, 1)));
  vec3 sum = vec3(0.0);
  float wsum = 0.0;
  for (int n = 0; n < 4; ++n) {
    float w = uKaris != 0 ? 1.0 / (1.0 + luma(quads[n])) : 1.0;
    sum += quads[n] * w;
    wsum += w;
  }
  imageStore(uOut, q, vec4(sum / wsum, 1.0));
#else
  vec3 a = tap(uv, texel, vec2(-2, 2)), b = tap(uv, texel, vec2(0, 2)), c = tap(uv, texel, vec2(2, 2));
  vec3 d = tap(uv, texel, vec2(-1, 1)), e = tap(uv, texel, vec2(1, 1));
  vec3 f = tap(uv, texel, vec2(-2, 0)), g = tap(uv, texel, vec2(0, 0)), h = tap(uv, texel, vec2(2, 0));
  vec3 i = tap(uv, texel, vec2(-1, -1)), j = tap(uv, texel, vec2(1, -1));
  vec3 k = tap(uv, texel, vec2(-2, -2)), l = tap(uv, texel, vec2(0, -2)), m = tap(uv, texel, vec2(2, -2));
  vec3 boxes[5] = vec3[5]((d + e + i + j) * 0.25, (a + b + f + g) * 0.25, (b + c + g + h) * 0.25,
                          (f + g + k + l) * 0.25, (g + h + l + m) * 0.25);
  const float kWeights[5] = float[5](0.5, 0.125, 0.125, 0.125, 0.125);
  vec3 sum = vec3(0.0);
  float wsum = 0.0;
  for (int n = 0; n < 5; ++n) {
    float w = kWeights[n] * (uKaris != 0 ? 1.0 / (1.0 + luma(boxes[n])) : 1.0);
    sum += boxes[n] * w;
    wsum += w;
  }
  imageStore(uOut, q, vec4(sum / wsum, 1.0));
#endif
}
