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

inline constexpr unsigned kLocalSize = 4; // march.comp.glsl: local_size 4x4x4, one invocation per cell
inline constexpr unsigned kCommandGroupSize = 64; // write_commands.comp.glsl: local_size_x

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
  glm::ivec4 cellMin; // xyz first cell, w = chunk index
  glm::ivec4 cellMax; // xyz one past the last cell
  glm::uvec4 range;   // x = first vertex, y = capacity (vertices)
};
static_assert(sizeof(ChunkJob) == 48);
static_assert(offsetof(ChunkJob, cellMax) == 16);
static_assert(offsetof(ChunkJob, range) == 32);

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

inline MarchParams makeMarchParams(int n, glm::vec3 origin, float cellSize, unsigned jobs,
                                   unsigned bricksPerChunk) {
  return {glm::uvec4(static_cast<unsigned>(n), static_cast<unsigned>(n - 1), jobs, bricksPerChunk),
          glm::vec4(origin, cellSize)};
}

} // namespace terranaut::planet::gpu
