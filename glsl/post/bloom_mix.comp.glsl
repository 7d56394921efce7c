#version 450 core
// Bloom mix as its own pass (glsl/post/bloom_mix.glsl): the debug views and the tests' unmerged
// reference; the final frame adds the bloom in the composite instead (one full-res HDR write and
// read fewer).
#include "lib/compute.glsl"
#include "lib/slots.glsl"
#include "post/bloom_mix.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = HDR_UNIT) uniform sampler2D uHdr;
layout(binding = BLOOM_CHAIN_UNIT) uniform sampler2D uBloom;
layout(binding = OUT_IMAGE, rgba16f) uniform writeonly image2D uOut;

void main() {
  COMPUTE_TEXEL(p, size, uOut);
  vec4 hdr = texelFetch(uHdr, p, 0);
  imageStore(uOut, p, vec4(bloomMix(hdr.rgb, uBloom, texelUv(p, size)), hdr.a));
}
