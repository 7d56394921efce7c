#version 450 core
// cs_write_commands: one invocation per chunk job turns the march's per-job vertex counter into that
// chunk's DrawArraysIndirectCommand (first = its range) and resets the counter for the next march, so
// the host neither reads a count nor clears a buffer the GPU wrote. Clamped to whole triangles in range.
// The chunk's occupied cells (the host's count) ride along for the per-view cull (cull.comp.glsl).
#include "planet/mc_layout.glsl"

layout(local_size_x = 64) in;

void main() {
  uint j = gl_GlobalInvocationID.x;
  if (j >= params.grid.z) return;
  ChunkJob job = jobs[j];
  uint capacity = job.range.y - job.range.y % 3u;
  draws[job.cellMin.w] = ChunkDraw(DrawArraysIndirectCommand(min(counters[j], capacity), 1u, job.range.x, 0u),
                                   job.boundsLo, job.boundsHi);
  counters[j] = 0u;
}
