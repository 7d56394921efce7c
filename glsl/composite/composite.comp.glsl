#version 450 core
// Composite: (HDR + bloom) x exposure -> ACES fitted -> sRGB -> RGBA8 output image. The HDR may be at
// a lower render scale than the output (RendererOptions::renderScale): then it is upsampled
// bilinearly. The bloom chain's finest level is mixed in here at the output's pixel (the same lerp as
// Bloom.mix, glsl/post/bloom_mix.glsl), so no full-res bloomed HDR is written and read back.
#include "lib/slots.glsl"
#include "lib/color.glsl"
#include "composite/tonemap.glsl"
#include "exposure/exposure_layout.glsl"
#include "post/bloom_mix.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = HDR_UNIT) uniform sampler2D uHdr;
layout(binding = BLOOM_CHAIN_UNIT) uniform sampler2D uBloom; // bilinear; unbound when uIntensity == 0
layout(std430, binding = EXPOSURE_STATE_BUFFER) readonly buffer Exposure { ExposureState state; };
layout(binding = OUT_IMAGE, rgba8) uniform writeonly image2D uOut;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(uOut)))) return;
  const ivec2 outSize = imageSize(uOut);
  const vec2 uv = (vec2(p) + 0.5) / vec2(outSize);
  vec3 hdr = textureSize(uHdr, 0) == outSize ? texelFetch(uHdr, p, 0).rgb : textureLod(uHdr, uv, 0.0).rgb;
  hdr = bloomMix(hdr, uBloom, uv);
  imageStore(uOut, p, vec4(linearToSrgb(tonemapAcesFitted(hdr * state.exposure)), 1.0));
}
