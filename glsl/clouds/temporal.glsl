// The low preset's temporal cloud march (src/passes/cloud_temporal.h): each frame Clouds.march marches
// one texel of every 2x2 block of the overlay (a fixed rotating order by frame index) and
// Clouds.reproject fills the other three from last frame's overlay. Shared here: the pass block, the
// ray of an overlay texel (the full-resolution pixel o * stride, as the composite assumes) and where a
// world point lay in last frame's overlay. CPU mirror: src/passes/cloud_temporal.cpp.
#ifndef CLOUDS_TEMPORAL_GLSL
#define CLOUDS_TEMPORAL_GLSL
#include "lib/gbuffer.glsl"
#include "lib/slots.glsl"
#include "lib/view_uniforms.glsl"
#include "lib/ray_sphere.glsl"
#include "clouds/cloud_layout.glsl"

// Mirror: passes::CloudTemporalParams (src/passes/cloud_temporal.h).
layout(std140, binding = PASS_BLOCK) uniform CloudTemporalBlock {
  ivec4 tLattice; // xy: the marched texel of each 2x2 block, z: lattice stride (1 = every texel, 2), w unused
};

// Far stand-in for "no scene depth" (sky): compared relatively, so any two sky rays match.
const float kCloudSkyDistance = 1e9;

struct CloudRay {
  vec3 dir;
  float tEnd; // distance to the scene along the ray (kCloudSkyDistance: none), clipped by the planet
};

CloudRay cloudRay(ivec2 o) {
  ivec2 fullSize = textureSize(uDepth, 0);
  ivec2 full = min(o * cSteps.z, fullSize - 1);
  float depth = texelFetch(uDepth, full, 0).r;
  vec2 ndc = (vec2(full) + 0.5) / vec2(fullSize) * 2.0 - 1.0;
  vec3 cam = uCameraPos.xyz;
  vec4 nearP = uInvViewProj * vec4(ndc, 1.0, 1.0); // reverse-Z: depth 1 is the near plane
  CloudRay r;
  r.dir = normalize(nearP.xyz / nearP.w - cam);
  r.tEnd = kCloudSkyDistance;
  if (depth > 0.0) {
    vec4 w = uInvViewProj * vec4(ndc, depth, 1.0);
    r.tEnd = length(w.xyz / w.w - cam);
  }
  // As the march: a background ray meeting the planet sphere ends there.
  vec2 g = raySphereRange(cam, r.dir, uCameraPos.w);
  if (g.x <= g.y && g.x > 0.0) r.tEnd = min(r.tEnd, g.x);
  return r;
}

// Last frame's overlay coordinate (texel centres at integers) of world point p: the previous
// unjittered view-projection plus the previous jitter (the jittered ray each texel was marched
// along), pixel index / stride. Far off-grid (-1e9) when p was behind the camera.
vec2 previousOverlayCoord(vec3 p) {
  vec4 clip = uPrevViewProj * vec4(p, 1.0);
  if (clip.w <= 1e-6) return vec2(-1e9);
  vec2 ndc = clip.xy / clip.w + uJitter.zw;
  vec2 pix = (ndc * 0.5 + 0.5) * vec2(textureSize(uDepth, 0)) - 0.5;
  return pix / float(cSteps.z);
}

// History taps agree with this ray's scene when their distances are within 10% (two sky rays agree).
bool sameSurface(float a, float b) { return abs(a - b) <= 0.1 * max(a, b); }
#endif
