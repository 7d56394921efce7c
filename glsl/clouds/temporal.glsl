// The low preset's temporal cloud march (src/passes/cloud_temporal.h): each frame Clouds.march marches
// one texel of every 2x2 block of the overlay (a fixed rotating order by frame index) and
// Clouds.reproject fills the other three from last frame's overlay. Shared here: the pass block and
// where a world point lay in last frame's overlay (each texel's ray is clouds/texel_ray.glsl's).
// CPU mirror: src/passes/cloud_temporal.cpp.
#ifndef CLOUDS_TEMPORAL_GLSL
#define CLOUDS_TEMPORAL_GLSL
#include "lib/slots.glsl"
#include "clouds/texel_ray.glsl"

// Mirror: passes::CloudTemporalParams (src/passes/cloud_temporal.h).
layout(std140, binding = PASS_BLOCK) uniform CloudTemporalBlock {
  ivec4 tLattice; // xy: the marched texel of each 2x2 block, z: lattice stride (1 = every texel, 2), w unused
};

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
