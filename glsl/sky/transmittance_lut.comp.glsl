#version 450 core
// Transmittance LUT (256x64): transmittance to the top of the atmosphere for (r, mu).
#include "lib/compute.glsl"
#include "lib/slots.glsl"
#include "lib/atmosphere.glsl"
#ifndef TRANSMITTANCE_STEPS
#define TRANSMITTANCE_STEPS 40
#endif
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform writeonly image2D uOut;

void main() {
  COMPUTE_TEXEL(p, size, uOut);
  vec2 uv = lutTexelToUnit(p, size);
  float r, mu;
  transmittanceRMu(uv, r, mu);
  vec3 pos = vec3(0.0, r, 0.0);
  vec3 dir = vec3(sqrt(max(1.0 - mu * mu, 0.0)), mu, 0.0);
  imageStore(uOut, p, vec4(exp(-opticalDepthToTop(pos, dir, TRANSMITTANCE_STEPS)), 1.0));
}
