// CPU marching cubes over a DensityGrid: the reference the GPU march kernel is checked against.
#include "planet/cpu_marcher.h"

#include "planet/mc_tables.h"
#include "planet/planet_density.h"

#include <cmath>

namespace terranaut::planet {
namespace {

struct GridAccess {
  const DensityGrid& g;
  float at(int x, int y, int z) const {
    return g
        .data[static_cast<std::size_t>(x) +
              static_cast<std::size_t>(g.n) * (static_cast<std::size_t>(y) +
                                               static_cast<std::size_t>(g.n) * static_cast<std::size_t>(z))];
  }
  // Central differences inside, one-sided at the border (mirrored by gradientAt() in march.comp.glsl).
  float axisDiff(int x, int y, int z, int axis) const {
    glm::ivec3 i(x, y, z), lo = i, hi = i;
    float span = 2.0f * g.cellSize;
    if (i[axis] == 0) {
      hi[axis] += 1;
      span = g.cellSize;
    } else if (i[axis] == g.n - 1) {
      lo[axis] -= 1;
      span = g.cellSize;
    } else {
      lo[axis] -= 1;
      hi[axis] += 1;
    }
    return (at(hi.x, hi.y, hi.z) - at(lo.x, lo.y, lo.z)) / span;
  }
  glm::vec3 gradientAt(int x, int y, int z) const {
    return {axisDiff(x, y, z, 0), axisDiff(x, y, z, 1), axisDiff(x, y, z, 2)};
  }
  glm::vec3 worldOf(int x, int y, int z) const {
    return g.origin +
           glm::vec3(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)) * g.cellSize;
  }
};

int cubeIndexAt(const GridAccess& a, int x, int y, int z, float d[8]) {
  int cube = 0;
  for (int c = 0; c < 8; ++c) {
    d[c] = a.at(x + kCornerOffsets[c][0], y + kCornerOffsets[c][1], z + kCornerOffsets[c][2]);
    if (d[c] < 0.0f)
      cube |= 1 << c;
  }
  return cube;
}

} // namespace

DensityGrid gridOf(const PlanetDensity& density) {
  return {density.data().data(), density.size(), density.origin(), density.cellSize()};
}

void marchCubes(const DensityGrid& grid, std::vector<MeshVertex>& out) {
  const GridAccess a{grid};
  float d[8];
  MeshVertex edgeVertex[12];
  for (int z = 0; z + 1 < grid.n; ++z) {
    for (int y = 0; y + 1 < grid.n; ++y) {
      for (int x = 0; x + 1 < grid.n; ++x) {
        const int cube = cubeIndexAt(a, x, y, z, d);
        const int edges = kEdgeTable[cube];
        if (edges == 0)
          continue;
        for (int e = 0; e < 12; ++e) {
          if (!(edges & (1 << e)))
            continue;
          const int c0 = kEdgeCorners[e][0], c1 = kEdgeCorners[e][1];
          const glm::ivec3 i0 = glm::ivec3(x, y, z) + glm::ivec3(kCornerOffsets[c0][0], kCornerOffsets[c0][1],
                                                                 kCornerOffsets[c0][2]);
          const glm::ivec3 i1 = glm::ivec3(x, y, z) + glm::ivec3(kCornerOffsets[c1][0], kCornerOffsets[c1][1],
                                                                 kCornerOffsets[c1][2]);
          const float d0 = d[c0], d1 = d[c1];
          const float t = d0 == d1 ? 0.5f : d0 / (d0 - d1);
          const glm::vec3 p = glm::mix(a.worldOf(i0.x, i0.y, i0.z), a.worldOf(i1.x, i1.y, i1.z), t);
          glm::vec3 n = glm::mix(a.gradientAt(i0.x, i0.y, i0.z), a.gradientAt(i1.x, i1.y, i1.z), t);
          const float len2 = glm::dot(n, n);
          if (len2 > 1e-30f) {
            n = n / std::sqrt(len2);
          } else {
            const float pl = std::sqrt(glm::dot(p, p));
            n = pl > 0.0f ? p / pl : glm::vec3(0.0f, 1.0f, 0.0f);
          }
          edgeVertex[e] = {glm::vec4(p, 1.0f), glm::vec4(n, 0.0f)};
        }
        const std::int32_t* row = &kTriangleTable[static_cast<std::size_t>(cube) * kTriangleRowLength];
        for (int i = 0; row[i] >= 0; i += 3) {
          out.push_back(edgeVertex[row[i]]);
          out.push_back(edgeVertex[row[i + 2]]); // swapped: table winds CCW from the solid side
          out.push_back(edgeVertex[row[i + 1]]);
        }
      }
    }
  }
}

std::vector<MeshVertex> marchCubes(const PlanetDensity& density) {
  std::vector<MeshVertex> out;
  marchCubes(gridOf(density), out);
  return out;
}

std::size_t countTriangles(const DensityGrid& grid) {
  const GridAccess a{grid};
  float d[8];
  std::size_t total = 0;
  for (int z = 0; z + 1 < grid.n; ++z)
    for (int y = 0; y + 1 < grid.n; ++y)
      for (int x = 0; x + 1 < grid.n; ++x)
        total += static_cast<std::size_t>(triangleCount(cubeIndexAt(a, x, y, z, d)));
  return total;
}

} // namespace terranaut::planet
