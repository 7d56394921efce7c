#version 450 core
// cs_march: one work group per 4^3 brick of a chunk job (x = brick, y = job), one invocation per cell.
// Mirrors src/planet/cpu_marcher.cpp exactly: corner order, +axis edge orientation, t = d0/(d0-d1),
// gradient normals mixed by the same t, triangles emitted (e0, e2, e1) so they wind counter-clockwise
// seen from the air. The group sums its vertices in shared memory and makes one atomic on the job's
// counter, so global atomics drop from one per triangle to one per brick that has any surface.
#include "planet/mc_layout.glsl"

layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

const ivec3 kCorner[8] = ivec3[8](ivec3(0, 0, 0), ivec3(1, 0, 0), ivec3(1, 1, 0), ivec3(0, 1, 0),
                                  ivec3(0, 0, 1), ivec3(1, 0, 1), ivec3(1, 1, 1), ivec3(0, 1, 1));
const ivec2 kEdge[12] = ivec2[12](ivec2(0, 1), ivec2(1, 2), ivec2(3, 2), ivec2(0, 3), ivec2(4, 5), ivec2(5, 6),
                                  ivec2(7, 6), ivec2(4, 7), ivec2(0, 4), ivec2(1, 5), ivec2(2, 6), ivec2(3, 7));

shared uint sVertices; // this group's vertices (then read once for the group's atomic)
shared uint sBase;     // the group's first vertex within the job's range

float densityAt(ivec3 i) {
  int n = int(params.grid.x);
  return density[i.x + n * (i.y + n * i.z)];
}

// Central differences inside, one-sided on the volume border (as GridAccess::axisDiff on the CPU).
float axisDiff(ivec3 i, int axis) {
  int n = int(params.grid.x);
  float h = params.originCell.w;
  ivec3 lo = i;
  ivec3 hi = i;
  float span = 2.0 * h;
  if (i[axis] == 0) {
    hi[axis] += 1;
    span = h;
  } else if (i[axis] == n - 1) {
    lo[axis] -= 1;
    span = h;
  } else {
    lo[axis] -= 1;
    hi[axis] += 1;
  }
  return (densityAt(hi) - densityAt(lo)) / span;
}

vec3 gradientAt(ivec3 i) { return vec3(axisDiff(i, 0), axisDiff(i, 1), axisDiff(i, 2)); }

vec3 worldOf(ivec3 i) { return params.originCell.xyz + vec3(i) * params.originCell.w; }

void main() {
  uint jobIndex = gl_WorkGroupID.y;
  ChunkJob job = jobs[jobIndex];
  ivec3 bricks = (job.cellMax.xyz - job.cellMin.xyz + 3) / 4;
  int b = int(gl_WorkGroupID.x);
  ivec3 brick = ivec3(b % bricks.x, (b / bricks.x) % bricks.y, b / (bricks.x * bricks.y));
  ivec3 cell = job.cellMin.xyz + brick * 4 + ivec3(gl_LocalInvocationID);
  bool inside = brick.z < bricks.z && all(lessThan(cell, job.cellMax.xyz));

  if (gl_LocalInvocationIndex == 0u) sVertices = 0u;
  barrier();

  float d[8];
  int cube = 0;
  uint tris = 0u;
  if (inside) {
    for (int c = 0; c < 8; ++c) {
      d[c] = densityAt(cell + kCorner[c]);
      if (d[c] < 0.0) cube |= 1 << c;
    }
    while (tris < 5u && triTable[cube * 16 + int(3u * tris)] >= 0) ++tris;
  }
  uint local = tris > 0u ? atomicAdd(sVertices, 3u * tris) : 0u;
  barrier();
  if (gl_LocalInvocationIndex == 0u && sVertices > 0u) sBase = atomicAdd(counters[jobIndex], sVertices);
  barrier();
  if (tris == 0u) return;

  int edges = edgeTable[cube];
  vec3 pos[12];
  vec3 nrm[12];
  for (int e = 0; e < 12; ++e) {
    if ((edges & (1 << e)) == 0) continue;
    ivec3 i0 = cell + kCorner[kEdge[e].x];
    ivec3 i1 = cell + kCorner[kEdge[e].y];
    float d0 = d[kEdge[e].x];
    float d1 = d[kEdge[e].y];
    float t = d0 == d1 ? 0.5 : d0 / (d0 - d1);
    pos[e] = mix(worldOf(i0), worldOf(i1), t);
    vec3 g = mix(gradientAt(i0), gradientAt(i1), t);
    float len2 = dot(g, g);
    if (len2 > 1e-30) {
      nrm[e] = g / sqrt(len2);
    } else {
      float pl = length(pos[e]);
      nrm[e] = pl > 0.0 ? pos[e] / pl : vec3(0.0, 1.0, 0.0);
    }
  }

  // The host sized the range from the same table count; the guard only matters if they ever disagree.
  uint capacity = job.range.y;
  int row = cube * 16;
  for (uint t = 0u; t < tris; ++t) {
    uint v = sBase + local + 3u * t;
    if (v + 3u > capacity) break;
    uint o = job.range.x + v;
    int i = row + int(3u * t);
    int e0 = triTable[i];
    int e1 = triTable[i + 2];
    int e2 = triTable[i + 1];
    vertices[o + 0u] = MeshVertex(vec4(pos[e0], 1.0), vec4(nrm[e0], 0.0));
    vertices[o + 1u] = MeshVertex(vec4(pos[e1], 1.0), vec4(nrm[e1], 0.0));
    vertices[o + 2u] = MeshVertex(vec4(pos[e2], 1.0), vec4(nrm[e2], 0.0));
  }
}
