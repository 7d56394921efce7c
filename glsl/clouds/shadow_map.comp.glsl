#version 450 core
// Cloud shadow map: the shell seen from the sun, one ray per texel of a square that covers the
// planet (frame in cShadowU/V/S, clouds_shell.h: cloudShadowFrame). Each ray runs toward the planet
// from above the shell through the first shell crossing (to the inner sphere, or out of the outer
// one) and stores a Beer shadow map texel (Frostbite 2016, Hillaire): the height along the sun
// direction where cloud starts, the mean extinction over the cloudy part and its total optical
// depth, so points inside the shell get partial shadow (glsl/clouds/shadow_sample.glsl).
#include "lib/compute.glsl"
#include "lib/slots.glsl"
#include "clouds/shell.glsl"
#include "clouds/density.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform writeonly image2D uShadowMap;

void main() {
  COMPUTE_TEXEL(p, size, uShadowMap);
  vec2 uv = texelUv(p, size) - 0.5; // [-0.5, 0.5]: texel centres
  float extent = 0.5 / cShadowU.w;              // half side of the square, world units
  vec3 sun = cShadowS.xyz;
  vec3 ro = (cShadowU.xyz * uv.x + cShadowV.xyz * uv.y) * (2.0 * extent) + sun * cShadowS.w;
  vec3 rd = -sun;
  vec2 outer = raySphereRange(ro, rd, cShell.y);
  vec2 inner = raySphereRange(ro, rd, cShell.x);
  // Cloudless texels keep their front high (the map plane / the shell entry) with zero extinction,
  // so bilinear filtering at a cloud's edge halves the optical depth instead of dropping the front.
  if (outer.x > outer.y) {
    imageStore(uShadowMap, p, vec4(cShadowS.w, 0.0, 0.0, 0.0));
    return;
  }
  float t0 = max(outer.x, 0.0);
  float t1 = inner.x <= inner.y ? inner.x : outer.y;
  int steps = max(cSteps.w, 1);
  float ds = (t1 - t0) / float(steps);
  float od = 0.0, front = -1.0, back = t0;
  for (int i = 0; i < steps; ++i) {
    float t = t0 + ds * (float(i) + 0.5);
    float d = cloudDensity(ro + rd * t, true); // the eroded shape the march shows, not the fatter base
    if (d <= 0.0) continue;
    if (front < 0.0) front = t - 0.5 * ds;
    back = t + 0.5 * ds;
    od += d * ds;
  }
  od *= cShell.w * cFade.z;
  if (front < 0.0) {
    imageStore(uShadowMap, p, vec4(cShadowS.w - t0, 0.0, 0.0, 0.0));
    return;
  }
  // x: height of the cloud front along the sun direction; y: mean extinction; z: total optical depth.
  imageStore(uShadowMap, p, vec4(cShadowS.w - front, od / max(back - front, 1e-3), od, 1.0));
}
