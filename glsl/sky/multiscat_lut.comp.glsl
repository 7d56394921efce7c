#version 450 core
// Multiple-scattering LUT (32x32, Hillaire 2020 §5.5): second-order isotropic luminance Psi_ms for
// (sun zenith cos, altitude), summed to infinite order as L2 / (1 - f_ms). One invocation per texel.
#include "lib/compute.glsl"
#include "lib/slots.glsl"
#include "lib/atmosphere.glsl"
#ifndef MS_DIRS_SQRT
#define MS_DIRS_SQRT 8
#endif
#ifndef MS_STEPS
#define MS_STEPS 20
#endif
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform writeonly image2D uOut;

void main() {
  COMPUTE_TEXEL(p, size, uOut);
  vec2 uv = lutTexelToUnit(p, size);
  float sunCos = uv.x * 2.0 - 1.0;
  float r = bottomRadius() + clamp(uv.y, 0.0, 1.0) * (topRadius() - bottomRadius());
  r = clamp(r, bottomRadius() + 2.0 * kPlanetEps, topRadius() - 2.0 * kPlanetEps);
  vec3 pos = vec3(0.0, r, 0.0);
  vec3 sunDir = normalize(vec3(sqrt(max(1.0 - sunCos * sunCos, 0.0)), sunCos, 0.0));

  vec3 L2 = vec3(0.0), fms = vec3(0.0);
  const int n = MS_DIRS_SQRT;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      // Uniform directions over the sphere: stratified in cos(theta) and phi.
      float ct = 1.0 - 2.0 * (float(i) + 0.5) / float(n);
      float phi = 2.0 * kPi * (float(j) + 0.5) / float(n);
      float st = sqrt(max(1.0 - ct * ct, 0.0));
      vec3 dir = vec3(st * cos(phi), ct, st * sin(phi));
      ScatteringResult s = integrateScattering(pos, dir, sunDir, vec3(1.0), MS_STEPS, true, false, true, -1.0);
      L2 += s.luminance;
      fms += s.multiScatAs1;
    }
  }
  // Each direction covers 4pi / n^2 sr; the isotropic phase 1/(4pi) then cancels the solid angle.
  float w = 1.0 / float(n * n);
  L2 *= w;
  fms *= w;
  vec3 psi = L2 / max(vec3(1.0) - fms, vec3(1e-4));
  imageStore(uOut, p, vec4(psi * aSun.w, 1.0));
}
