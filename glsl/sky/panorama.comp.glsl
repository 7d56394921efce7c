#version 450 core
// IBL panorama: world-space equirect (+Y pole) of the sky seen from the bake point, from a sky-view LUT
// built for that point. No sun disk (the lighting adds the sun directly; a disk here would only
// become fireflies in the prefiltered mips). Scaled by the bake exposure.
#include "lib/compute.glsl"
#include "lib/slots.glsl"
#include "sky/bake_params.glsl"
#include "lib/atmosphere.glsl"
#include "sky/ibl_common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform writeonly image2D uOut;

void main() {
  COMPUTE_TEXEL(p, size, uOut);
  vec3 dir = equirectDir(texelUv(p, size));
  vec3 L = skyFromLut(uOrigin, dir, normalize(uTowardSun)).rgb;
  imageStore(uOut, p, vec4(L * uExposure, 1.0));
}
