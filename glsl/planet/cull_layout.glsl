// Per-view chunk cull layout (cull.comp.glsl): the params block and the buffers it reads and writes.
// Mirrored by src/planet/mc_gpu_layout.h (CullParams, CullView, kCull*Binding; static_asserts there).
#ifndef PLANET_CULL_LAYOUT_GLSL
#define PLANET_CULL_LAYOUT_GLSL
#define MC_LAYOUT_STRUCTS_ONLY
#include "planet/mc_layout.glsl"

const int kCullPlanesOnly = 0;   // planes only
const int kCullEyePoint = 1;     // + hidden behind the core ball seen from eye.xyz (the camera)
const int kCullEyeDirection = 2; // + in the core ball's shadow along eye.xyz (toward the light)
const int kCullViews = 5;        // the G-buffer view + 4 shadow cascades

struct CullView {
  vec4 planes[6]; // inside: dot(xyz, p) + w >= 0; unused (0,0,0,1)
  vec4 eye;       // xyz = camera position or unit toward the light, w = mode
};

layout(std430, binding = 0) readonly buffer CullDensity { float cullDensity[]; }; // [x + N*(y + N*z)]
layout(std430, binding = 5) readonly buffer CullDraws { ChunkDraw cullDraws[]; };  // per chunk
layout(std430, binding = 7) readonly buffer CullParamsBuffer {
  uvec4 cullCounts;     // x = chunks, y = views, z = grid N
  vec4 cullOriginCell;  // xyz = world position of sample (0,0,0), w = cell size
  vec4 cullOccluder;    // x = radius of a ball inside the solid for sure (0 = none)
  CullView cullViews[kCullViews];
};
// view-major: culled[view * chunks + chunk], instanceCount 0 where culled
layout(std430, binding = 8) writeonly buffer CulledBuffer { DrawArraysIndirectCommand culled[]; };

#endif
