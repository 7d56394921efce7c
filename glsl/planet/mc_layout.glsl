// Marching-cubes GPU layout: the params block and every SSBO the chunked march and the command writer
// share. Mirrored by src/planet/mc_gpu_layout.h (static_asserts on size/offsets). Tables come verbatim from
// src/planet/mc_tables.cpp (see mc_tables.h for the corner/edge numbering).
#ifndef PLANET_MC_LAYOUT_GLSL
#define PLANET_MC_LAYOUT_GLSL

struct MeshVertex {
  vec4 position; // w = 1
  vec4 normal;   // w = 0
};

struct DrawArraysIndirectCommand {
  uint count;
  uint instanceCount;
  uint first;
  uint baseInstance;
};

// One chunk's record of the commands buffer (drawn with a 48-byte stride): its command and the cells
// its triangles lie in, which the per-view cull tests (cull.comp.glsl).
struct ChunkDraw {
  DrawArraysIndirectCommand command;
  ivec4 cellsLo; // xyz inclusive
  ivec4 cellsHi; // xyz exclusive; <= cellsLo when the chunk is empty
};

// One chunk to re-march (src/planet/chunk_pool.h): its cells and its range of the pooled vertex buffer.
struct ChunkJob {
  ivec4 cellMin;  // xyz first cell, w = chunk index (its draw command)
  ivec4 cellMax;  // xyz one past the last cell, w unused
  uvec4 range;    // x = first vertex of the range, y = capacity in vertices, zw unused
  ivec4 boundsLo; // xyz first cell that emits a triangle (the host's table count)
  ivec4 boundsHi; // xyz one past the last such cell
};

#ifndef MC_LAYOUT_STRUCTS_ONLY

layout(std140, binding = 0) uniform MarchParams {
  uvec4 grid;       // x = N samples per axis, y = N - 1 cells per axis, z = jobs, w = bricks per chunk
  vec4 originCell;  // xyz = world position of sample (0,0,0), w = cell size
} params;

layout(std430, binding = 0) readonly buffer DensityBuffer { float density[]; };   // [x + N*(y + N*z)]
layout(std430, binding = 1) readonly buffer EdgeTableBuffer { int edgeTable[256]; };
layout(std430, binding = 2) readonly buffer TriTableBuffer { int triTable[256 * 16]; };
layout(std430, binding = 3) writeonly buffer VertexBuffer { MeshVertex vertices[]; }; // the pool
layout(std430, binding = 4) buffer CounterBuffer { uint counters[]; };              // per job, 0 at rest
layout(std430, binding = 5) writeonly buffer CommandBuffer { ChunkDraw draws[]; }; // per chunk
layout(std430, binding = 6) readonly buffer JobBuffer { ChunkJob jobs[]; };
#endif

#endif
