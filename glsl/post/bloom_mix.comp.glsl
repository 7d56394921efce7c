#version 450 core
// Bloom mix: hdr + intensity * (bloom - hdr), bloom = the accumulated finest (half-res) level / level
// count, so the mix is energy conserving (a lerp between two images of about the same total). One
// bilinear tap upsamples it: every coarser step already had its tent, and full-res taps are costly.
#include "lib/compute.glsl"
#include "lib/slots.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = HDR_UNIT) uniform sampler2D uHdr;
layout(binding = BLOOM_CHAIN_UNIT) uniform sampler2D uBloom;
layout(binding = OUT_IMAGE, rgba16f) uniform writeonly image2D uOut;
// Mirror: passes::BloomMixParams (src/passes/pass_params.h).
layout(std140, binding = PASS_BLOCK) uniform BloomMixParams {
  float uIntensity;
  float uInvLevels;
};

void main() {
  COMPUTE_TEXEL(p, size, uOut);
  vec2 uv = texelUv(p, size);
  vec3 b = textureLod(uBloom, uv, 0.0).rgb * uInvLevels;
  vec4 hdr = texelFetch(uHdr, p, 0);
  imageStore(uOut, p, vec4(mix(hdr.rgb, b, uIntensity), hdr.a));
}
