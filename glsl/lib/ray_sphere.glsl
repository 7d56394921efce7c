// Ray / origin-centred sphere intersections, shared by the atmosphere (lib/atmosphere.glsl) and the
// cloud shell (clouds/shell.glsl). CPU twin: src/passes/clouds_shell.cpp.
#ifndef LIB_RAY_SPHERE_GLSL
#define LIB_RAY_SPHERE_GLSL
// Nearest positive hit of a ray with a sphere at the origin, or -1.
float raySphereNearest(vec3 ro, vec3 rd, float radius) {
  float b = dot(ro, rd);
  float c = dot(ro, ro) - radius * radius;
  float disc = b * b - c;
  if (disc < 0.0) return -1.0;
  float q = sqrt(disc);
  float t0 = -b - q, t1 = -b + q;
  if (t0 >= 0.0) return t0;
  return t1 >= 0.0 ? t1 : -1.0;
}
// Entry/exit distances (x may be negative when inside); x > y when missed.
vec2 raySphereRange(vec3 ro, vec3 rd, float radius) {
  float b = dot(ro, rd);
  float c = dot(ro, ro) - radius * radius;
  float disc = b * b - c;
  if (disc < 0.0) return vec2(1.0, -1.0);
  float q = sqrt(disc);
  return vec2(-b - q, -b + q);
}
#endif
