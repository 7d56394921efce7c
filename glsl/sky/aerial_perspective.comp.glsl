#version 450 core
// Aerial perspective on lit geometry: hdr = hdr * T(camera -> surface) + in-scatter(camera -> surface),
// ray-marched per pixel with the LUTs (a 12-unit atmosphere is thin enough that a froxel volume
// would not pay for itself at these resolutions).
#include "lib/compute.glsl"
#include "lib/gbuffer.glsl"
#include "lib/slots.glsl"
#include "lib/atmosphere.glsl"
#include "lib/view_uniforms.glsl"
#ifndef AERIAL_STEPS
#define AERIAL_STEPS 12
#endif
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform image2D uHdr;

void main() {
  COMPUTE_TEXEL(p, size, uHdr);
  float depth = texelFetch(uDepth, p, 0).r;
  if (depth == 0.0) return;
  vec2 ndc = texelUv(p, size) * 2.0 - 1.0;
  vec4 w = uInvViewProj * vec4(ndc, depth, 1.0);
  vec3 world = w.xyz / w.w;
  vec3 pos = uCameraPos.xyz;
  vec3 dir = world - pos;
  float dist = length(dir);
  dir /= max(dist, 1e-6);
  ScatteringResult s = integrateScattering(pos, dir, normalize(uTowardSun.xyz), aSun.rgb, AERIAL_STEPS, false,
                                           true, false, dist);
  vec4 c = imageLoad(uHdr, p);
  imageStore(uHdr, p, vec4(c.rgb * s.transmittance + s.luminance, c.a));
}
