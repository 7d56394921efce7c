// C++ mirror of glsl/planet/mc_layout.glsl: binding points, the march params block and the chunk job, with
// static_asserts on size and offsets so the CPU and GPU layouts cannot drift apart.
#pragma once

#include "planet/cpu_marcher.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>

namespace terranaut::planet::gpu {

// Binding points (keep in sync with mc_layout.glsl).
inline constexpr unsigned kParamsBinding = 0;    // uniform MarchParams
inline constexpr unsigned kDensityBinding = 0;   // buffer Density     { float density[]; }
inline constexpr unsigned kEdgeTableBinding = 1; // buffer EdgeTable   { int edgeTable[256]; }
inline constexpr unsigned kTriTableBinding = 2;  // buffer TriTable    { int triTable[256 * 16]; }
inline constexpr unsigned kVertexBinding = 3;    // buffer Vertices    { MeshVertex vertices[]; } (the pool)
inline constexpr unsigned kCounterBinding = 4;   // buffer Counters    { uint counters[]; } (per job)
inline constexpr unsigned kCommandBinding =
    5;                                     // buffer Commands    { DrawArraysIndirectCommand[]; } (per chunk)
inline constexpr unsigned kJobBinding = 6; // buffer Jobs        { ChunkJob jobs[]; }
// The per-view cull (glsl/planet/cull_layout.glsl) reads the density at kDensityBinding and the chunk
// draws at kCommandBinding, and adds:
inline constexpr unsigned kCullParamsBinding = 7; // buffer CullParams { CullParams; }
inline constexpr unsigned kCulledBinding = 8;     // buffer Culled     { DrawArraysIndirectCommand[]; }

inline constexpr unsigned kLocalSize = 4; // march.comp.glsl: local_size 4x4x4, one invocation per cell
inline constexpr unsigned kCommandGroupSize = 64; // write_commands.comp.glsl: local_size_x
inline constexpr unsigned kCullGroupSize = 64;    // cull.comp.glsl: local_size_x
inline constexpr unsigned kCullViews = 5;         // cull_layout.glsl: the G-buffer view + 4 shadow cascades

// std140 uniform block MarchParams (all vec4-sized members, so std140 == std430 here).
struct MarchParams {
  glm::uvec4 grid;      // x = N samples per axis, y = N - 1 cells per axis, z = jobs, w = bricks per chunk
  glm::vec4 originCell; // xyz = world position of sample (0,0,0), w = cell size
};
static_assert(sizeof(MarchParams) == 32);
static_assert(offsetof(MarchParams, grid) == 0);
static_assert(offsetof(MarchParams, originCell) == 16);

// std430 ChunkJob (src/planet/chunk_pool.h's Job on the GPU).
struct ChunkJob {
  glm::ivec4 cellMin;  // xyz first cell, w = chunk index
  glm::ivec4 cellMax;  // xyz one past the last cell
  glm::uvec4 range;    // x = first vertex, y = capacity (vertices)
  glm::ivec4 boundsLo; // xyz first cell that emits a triangle (the host's count), w unused
  glm::ivec4 boundsHi; // xyz one past the last such cell; <= boundsLo when the chunk is empty
};
static_assert(sizeof(ChunkJob) == 80);
static_assert(offsetof(ChunkJob, cellMax) == 16);
static_assert(offsetof(ChunkJob, range) == 32);
static_assert(offsetof(ChunkJob, boundsLo) == 48);
static_assert(offsetof(ChunkJob, boundsHi) == 64);

// std430 vertex record: identical to the CPU MeshVertex.
static_assert(sizeof(MeshVertex) == 32);
static_assert(offsetof(MeshVertex, position) == 0);
static_assert(offsetof(MeshVertex, normal) == 16);

// GL's DrawArraysIndirectCommand, one per chunk, written by write_commands.comp.glsl.
struct DrawArraysIndirectCommand {
  std::uint32_t count;
  std::uint32_t instanceCount;
  std::uint32_t first;
  std::uint32_t baseInstance;
};
static_assert(sizeof(DrawArraysIndirectCommand) == 16);

// std430 per-chunk record of the commands buffer, drawn with a 48-byte stride: the command and the
// cells its triangles lie in (every vertex lies inside those cells), which the cull tests.
struct ChunkDraw {
  DrawArraysIndirectCommand command;
  glm::ivec4 cellsLo; // xyz inclusive
  glm::ivec4 cellsHi; // xyz exclusive (the far corner of the last cell is sample cellsHi)
};
static_assert(sizeof(ChunkDraw) == 48);
static_assert(offsetof(ChunkDraw, cellsLo) == 16);
static_assert(offsetof(ChunkDraw, cellsHi) == 32);

// std430 CullView: one output command list. A chunk is drawn when its world box is on the inner
// side of every plane (dot(xyz, p) + w >= 0; unused planes are (0,0,0,1)) and, by mode, not hidden
// by the solid core ball (CullParams::occluder.x) seen from the eye.
enum CullMode : int { kCullPlanesOnly = 0, kCullEyePoint = 1, kCullEyeDirection = 2 };
struct CullView {
  glm::vec4 planes[6];
  glm::vec4
      eye; // xyz = camera position (kCullEyePoint) or unit toward the light (kCullEyeDirection), w = mode
};
static_assert(sizeof(CullView) == 112);
static_assert(offsetof(CullView, eye) == 96);

// std430 CullParams.
struct CullParams {
  glm::uvec4 counts;    // x = chunks, y = views, z = grid N (samples per axis), w unused
  glm::vec4 originCell; // xyz = world position of sample (0,0,0), w = cell size
  glm::vec4 occluder;   // x = radius of a ball that lies inside the solid for sure (0 = none)
  CullView views[kCullViews];
};
static_assert(offsetof(CullParams, originCell) == 16);
static_assert(offsetof(CullParams, occluder) == 32);
static_assert(offsetof(CullParams, views) == 48);
static_assert(sizeof(CullParams) == 48 + 5 * 112);

inline MarchParams makeMarchParams(int n, glm::vec3 origin, float cellSize, unsigned jobs,
                                   unsigned bricksPerChunk) {
  return {glm::uvec4(static_cast<unsigned>(n), static_cast<unsigned>(n - 1), jobs, bricksPerChunk),
          glm::vec4(origin, cellSize)};
}

} // namespace terranaut::planet::gpu
