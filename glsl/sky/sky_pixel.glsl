// The sky's radiance at one render pixel (reverse-Z depth 0): sky-view LUT, the transmittance-tinted
// sun disk and stars where the sky is dark. Shared by the sky pass (sky/sky.comp.glsl) and the low
// preset's merged shading pass (lighting/shading.comp.glsl).
#ifndef SKY_SKY_PIXEL_GLSL
#define SKY_SKY_PIXEL_GLSL
#include "lib/compute.glsl"
#include "lib/atmosphere.glsl"
#include "lib/view_uniforms.glsl"
#include "sky/sky_common.glsl"

vec3 skyRadianceAt(ivec2 p, ivec2 size) {
  vec2 ndc = texelUv(p, size) * 2.0 - 1.0;
  vec4 nearH = uInvViewProj * vec4(ndc, 1.0, 1.0); // reverse-Z: depth 1 is the near plane
  vec3 pos = uCameraPos.xyz;
  vec3 dir = normalize(nearH.xyz / nearH.w - pos);
  vec3 sunDir = normalize(uTowardSun.xyz);

  vec4 sky = skyFromLut(pos, dir, sunDir);
  vec3 L = sky.rgb;
  vec3 viewPos = normalize(pos) * lutViewHeight(pos);
  bool ground = raySphereNearest(viewPos, dir, bottomRadius()) > 0.0;
  if (!ground) {
    vec3 tView = transmittanceToTop(length(viewPos), dot(dir, normalize(viewPos)));
    L += sunDiskRadiance(dir, sunDir) * tView;
    float starVis = 1.0 - smoothstep(0.0, aStars.y, dot(sky.rgb, vec3(0.2126, 0.7152, 0.0722)));
    L += starField(dir) * aStars.x * starVis * tView;
  }
  return min(L, vec3(60000.0));
}
#endif
