// Cook-Torrance pieces: GGX distribution, Smith height-correlated visibility, Schlick Fresnel.
#ifndef LIGHTING_BRDF_GLSL
#define LIGHTING_BRDF_GLSL
#include "lib/constants.glsl"

float dGgx(float ndh, float a) {
  float a2 = a * a;
  float d = ndh * ndh * (a2 - 1.0) + 1.0;
  return a2 / (kPi * d * d);
}
// Heitz 2014 height-correlated Smith, folded with the 1/(4 n.l n.v) denominator (Filament's V_SmithGGXCorrelated).
float vSmithGgxCorrelated(float ndv, float ndl, float a) {
  float a2 = a * a;
  float gv = ndl * sqrt(ndv * ndv * (1.0 - a2) + a2);
  float gl = ndv * sqrt(ndl * ndl * (1.0 - a2) + a2);
  return 0.5 / max(gv + gl, 1e-5);
}
vec3 fSchlick(float vdh, vec3 f0) { return f0 + (1.0 - f0) * pow(1.0 - vdh, 5.0); }
vec3 fSchlickRoughness(float ndv, vec3 f0, float rough) {
  return f0 + (max(vec3(1.0 - rough), f0) - f0) * pow(1.0 - ndv, 5.0);
}
#endif
