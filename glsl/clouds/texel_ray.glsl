// The ray of one cloud-overlay texel: through the full-resolution pixel o * stride (as the composite's
// upsample assumes), ending at the scene depth there or where it meets the planet sphere. Shared by the
// march (clouds/march.comp.glsl) and the temporal reprojection (clouds/temporal.glsl), which must follow
// exactly the ray each texel was marched along. CPU mirror: src/passes/cloud_temporal.cpp.
#ifndef CLOUDS_TEXEL_RAY_GLSL
#define CLOUDS_TEXEL_RAY_GLSL
#include "lib/gbuffer.glsl"
#include "lib/view_uniforms.glsl"
#include "lib/ray_sphere.glsl"
#include "clouds/cloud_layout.glsl"

// Far stand-in for "no scene depth" (sky): compared relatively, so any two sky rays match.
const float kCloudSkyDistance = 1e9;

struct CloudRay {
  vec3 dir;
  float tEnd; // distance to the scene along the ray (kCloudSkyDistance: none), clipped by the planet
  ivec2 full; // the full-resolution pixel the ray goes through
};

CloudRay cloudRay(ivec2 o) {
  ivec2 fullSize = textureSize(uDepth, 0);
  CloudRay r;
  r.full = min(o * cSteps.z, fullSize - 1);
  float depth = texelFetch(uDepth, r.full, 0).r;
  vec2 ndc = (vec2(r.full) + 0.5) / vec2(fullSize) * 2.0 - 1.0;
  vec3 cam = uCameraPos.xyz;
  vec4 nearP = uInvViewProj * vec4(ndc, 1.0, 1.0); // reverse-Z: depth 1 is the near plane
  r.dir = normalize(nearP.xyz / nearP.w - cam);
  r.tEnd = kCloudSkyDistance;
  if (depth > 0.0) {
    vec4 w = uInvViewProj * vec4(ndc, depth, 1.0);
    r.tEnd = length(w.xyz / w.w - cam);
  }
  // A background pixel whose ray meets the planet sphere looks at ground the depth buffer lacks
  // (tests, holes): stop there rather than integrate the far side of the shell.
  vec2 g = raySphereRange(cam, r.dir, uCameraPos.w);
  if (g.x <= g.y && g.x > 0.0) r.tEnd = min(r.tEnd, g.x);
  return r;
}
#endif
