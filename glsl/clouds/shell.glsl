// Spherical cloud shell traversal, shared by the march and the test probe.
// Mirror: src/passes/clouds_shell.{h,cpp} (shellRange, cloudStepCount); keep the two in step.
#ifndef CLOUDS_SHELL_GLSL
#define CLOUDS_SHELL_GLSL
#include "lib/ray_sphere.glsl"

// [t0, t1] of the first stretch of the ray inside rInner <= |p| <= rOuter; t1 <= t0 when missed.
// Below the shell: inner exit -> outer exit. Inside: 0 -> first of inner-ahead / outer exit.
// Above: outer entry -> first boundary after it.
vec2 shellRange(vec3 ro, vec3 rd, float rInner, float rOuter) {
  float r = length(ro);
  vec2 inner = raySphereRange(ro, rd, rInner);
  vec2 outer = raySphereRange(ro, rd, rOuter);
  bool innerAhead = inner.x <= inner.y && inner.x > 0.0;
  if (r < rInner) return vec2(inner.y, outer.y);
  if (r <= rOuter) return vec2(0.0, innerAhead ? min(inner.x, outer.y) : outer.y);
  if (outer.x > outer.y || outer.x < 0.0) return vec2(0.0, -1.0);
  return vec2(outer.x, innerAhead ? inner.x : outer.y);
}

int cloudStepCount(float span, float thickness, int minSteps, int maxSteps) {
  return int(clamp(ceil(span / (thickness * 0.4)), float(minSteps), float(maxSteps)));
}
#endif
