// Planet-aware cloud density (spec §7): Perlin-Worley shape + large-scale coverage + detail erosion,
// with the height gradient driven by the radial altitude length(p). The noise is read in the rotated,
// wind-advected frame cNoiseFrame (src/passes/clouds_shell.h: cloudNoiseFrame), so the march and the
// shadow map see the same moving field.
#ifndef CLOUDS_DENSITY_GLSL
#define CLOUDS_DENSITY_GLSL
#include "clouds/cloud_layout.glsl"
layout(binding = CLOUD_BASE_NOISE_UNIT) uniform sampler3D uBaseNoise;
layout(binding = CLOUD_DETAIL_NOISE_UNIT) uniform sampler3D uDetailNoise;

float cloudRemap(float v, float lo, float hi, float nlo, float nhi) {
  return nlo + (v - lo) / (hi - lo) * (nhi - nlo);
}
// 0..1 altitude inside the shell.
float cloudHeight(vec3 p) { return (length(p) - cShell.x) / (cShell.y - cShell.x); }
// Cumulus-like profile: flat-ish bases, rounded tops.
float cloudHeightGradient(float h) {
  return clamp(h / 0.12, 0.0, 1.0) * clamp((1.0 - h) / 0.45, 0.0, 1.0);
}

// Density in [0, 1]; `detail` = false gives the cheap base shape (light taps, empty-space skipping,
// the shadow map).
float cloudDensity(vec3 p, bool detail) {
  float h = cloudHeight(p);
  if (h < 0.0 || h > 1.0) return 0.0;
  vec3 q = mat3(cNoiseFrame) * p;
  vec4 n = textureLod(uBaseNoise, q * cNoise.x, 0.0);
  float lowFbm = dot(n.gba, vec3(0.625, 0.25, 0.125));
  float shape = clamp(cloudRemap(n.r, lowFbm - 1.0, 1.0, 0.0, 1.0), 0.0, 1.0);
  // Large pass: the same field at a third of the frequency spreads coverage into clear and cloudy areas.
  float large = textureLod(uBaseNoise, q * (cNoise.x * 0.29) + 0.37, 0.0).r;
  // User coverage 0..1 -> internal 0.12 (a few wisps) .. 0.5 (overcast): the visible response of the
  // remap below is steep, this keeps the knob roughly linear in sky fraction.
  float cover = clamp((0.12 + 0.38 * cShell.z) * (0.35 + 1.3 * large), 0.0, 1.0);
  shape *= cloudHeightGradient(h);
  float base = clamp(cloudRemap(shape, 1.0 - cover, 1.0, 0.0, 1.0), 0.0, 1.0) * cover;
  if (base <= 0.0 || !detail) return base;
  vec3 dn = textureLod(uDetailNoise, q * cNoise.y, 0.0).rgb;
  float dfbm = dot(dn, vec3(0.625, 0.25, 0.125));
  // Wispy erosion at the base, billowy at the top.
  float erode = mix(dfbm, 1.0 - dfbm, clamp(h * 4.0, 0.0, 1.0));
  return clamp(cloudRemap(base, erode * cNoise.z, 1.0, 0.0, 1.0), 0.0, 1.0);
}
#endif
