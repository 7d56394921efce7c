// Cloud shadow lookup for the deferred lighting: transmittance of the cloud shell toward the sun at a
// world position, from the Beer shadow map (glsl/clouds/shadow_map.comp.glsl). The lighting pass binds
// a 1x1 zero map and a zero block (cShadowU.w = 0) when there are no clouds: transmittance 1.
// CPU twin: src/passes/clouds_shell.h (cloudShadowTransmittance).
#ifndef CLOUDS_SHADOW_SAMPLE_GLSL
#define CLOUDS_SHADOW_SAMPLE_GLSL
#include "clouds/cloud_layout.glsl"
layout(binding = CLOUD_SHADOW_UNIT) uniform sampler2D uCloudShadow;

float cloudShadowTransmittance(vec3 p) {
  if (cShadowU.w <= 0.0) return 1.0;
  vec2 uv = vec2(dot(p, cShadowU.xyz), dot(p, cShadowV.xyz)) * cShadowU.w + 0.5;
  vec3 bsm = textureLod(uCloudShadow, uv, 0.0).xyz;
  float od = clamp(bsm.y * (bsm.x - dot(p, cShadowS.xyz)), 0.0, bsm.z);
  return exp(-od);
}
#endif
