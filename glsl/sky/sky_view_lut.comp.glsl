#version 450 core
// Sky-view LUT (192x108) for one viewpoint and sun: radiance (rgb) and luminance-weighted view-ray
// transmittance (a). Viewpoint from the view block (per-frame sky) or from SkyBakeParams (IBL bake).
#include "lib/compute.glsl"
#include "lib/slots.glsl"
#include "lib/atmosphere.glsl"
#ifdef FROM_VIEW_BLOCK
#include "lib/view_uniforms.glsl"
#else
#include "sky/bake_params.glsl"
#endif
#ifndef SKY_VIEW_STEPS
#define SKY_VIEW_STEPS 24
#endif
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform writeonly image2D uOut;

void main() {
  COMPUTE_TEXEL(p, size, uOut);
#ifdef FROM_VIEW_BLOCK
  vec3 origin = uCameraPos.xyz;
  vec3 towardSun = uTowardSun.xyz;
#else
  vec3 origin = uOrigin;
  vec3 towardSun = uTowardSun;
#endif
  float h = lutViewHeight(origin);
  vec3 up = length(origin) > 1e-6 ? normalize(origin) : vec3(0.0, 1.0, 0.0);
  float sunZenithCos = clamp(dot(normalize(towardSun), up), -1.0, 1.0);
  // Local frame: +Y zenith, the sun in the XY plane (x >= 0); the azimuth is relative to the sun.
  vec3 sunDir = vec3(sqrt(max(1.0 - sunZenithCos * sunZenithCos, 0.0)), sunZenithCos, 0.0);
  float viewZenithCos, lightViewCos;
  skyViewParams(texelUv(p, size), h, viewZenithCos, lightViewCos);
  float s = sqrt(max(1.0 - viewZenithCos * viewZenithCos, 0.0));
  vec3 dir = vec3(s * lightViewCos, viewZenithCos, s * sqrt(max(1.0 - lightViewCos * lightViewCos, 0.0)));
  ScatteringResult r =
      integrateScattering(vec3(0.0, h, 0.0), dir, sunDir, aSun.rgb, SKY_VIEW_STEPS, false, true, true, -1.0);
  float t = dot(r.transmittance, vec3(0.2126, 0.7152, 0.0722));
  imageStore(uOut, p, vec4(r.luminance, t));
}
