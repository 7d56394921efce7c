// ChunkGrid: chunk indexing, dirty-box to chunk mapping and the per-chunk table count.
#include "planet/chunk_grid.h"

#include "planet/mc_tables.h"
#include "planet/parallel_for.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace terranaut::planet {

ChunkGrid::ChunkGrid(int n, int chunkCells) : n_(n), chunkCells_(chunkCells), perAxis_(0) {
  if (n < 2 || chunkCells < 4 || chunkCells % 4 != 0)
    throw std::invalid_argument("ChunkGrid: chunk size " + std::to_string(chunkCells) +
                                " must be a positive multiple of 4 (grid " + std::to_string(n) + ")");
  perAxis_ = (n - 1 + chunkCells - 1) / chunkCells;
}

glm::ivec3 ChunkGrid::coordOf(int index) const {
  return {index % perAxis_, (index / perAxis_) % perAxis_, index / (perAxis_ * perAxis_)};
}

CellBox ChunkGrid::cells(int index) const {
  const glm::ivec3 lo = coordOf(index) * chunkCells_;
  return {lo, glm::min(lo + glm::ivec3(chunkCells_), glm::ivec3(n_ - 1))};
}

void ChunkGrid::bounds(int index, const PlanetDensity& density, glm::vec3& lo, glm::vec3& hi) const {
  const CellBox c = cells(index);
  lo = density.worldOf(c.min);
  hi = density.worldOf(c.max); // the last cell's far corner is sample max
}

std::vector<int> ChunkGrid::touched(const DirtyBox& samples) const {
  std::vector<int> out;
  if (samples.empty())
    return out;
  const glm::ivec3 cellLo = glm::max(samples.min - 2, glm::ivec3(0));
  const glm::ivec3 cellHi = glm::min(samples.max + 1, glm::ivec3(n_ - 1)); // exclusive
  if (glm::any(glm::lessThanEqual(cellHi, cellLo)))
    return out;
  const glm::ivec3 c0 = cellLo / chunkCells_;
  const glm::ivec3 c1 = (cellHi - 1) / chunkCells_;
  for (int z = c0.z; z <= c1.z; ++z)
    for (int y = c0.y; y <= c1.y; ++y)
      for (int x = c0.x; x <= c1.x; ++x)
        out.push_back(x + perAxis_ * (y + perAxis_ * z));
  return out;
}

std::size_t countTriangles(const DensityGrid& grid, const CellBox& box, CellBox* occupied) {
  const std::size_t n = static_cast<std::size_t>(grid.n);
  std::size_t total = 0;
  glm::ivec3 lo(std::numeric_limits<int>::max()), hi(std::numeric_limits<int>::min());
  for (int z = box.min.z; z < box.max.z; ++z) {
    for (int y = box.min.y; y < box.max.y; ++y) {
      // Four rows of samples feed a row of cells; walk them with x so each sample is loaded once per row.
      const float* r00 = grid.data + n * (static_cast<std::size_t>(y) + n * static_cast<std::size_t>(z));
      const float* r10 = r00 + n;     // y + 1
      const float* r01 = r00 + n * n; // z + 1
      const float* r11 = r01 + n;     // y + 1, z + 1
      auto column = [&](int x) {      // corner bits of the x-column: 0 (0,0,0) 3 (0,1,0) 4 (0,0,1) 7 (0,1,1)
        return (r00[x] < 0.0f ? 1 : 0) | (r10[x] < 0.0f ? 8 : 0) | (r01[x] < 0.0f ? 16 : 0) |
               (r11[x] < 0.0f ? 128 : 0);
      };
      int left = column(box.min.x);
      for (int x = box.min.x; x < box.max.x; ++x) {
        const int right = column(x + 1);
        // Corners 1 (1,0,0) 2 (1,1,0) 5 (1,0,1) 6 (1,1,1) are the right column's 0, 3, 4, 7.
        const int cube =
            left | ((right & 1) << 1) | ((right & 8) >> 1) | ((right & 16) << 1) | ((right & 128) >> 1);
        if (const int t = triangleCount(cube)) {
          total += static_cast<std::size_t>(t);
          lo = glm::min(lo, glm::ivec3(x, y, z));
          hi = glm::max(hi, glm::ivec3(x + 1, y + 1, z + 1));
        }
        left = right;
      }
    }
  }
  if (occupied)
    *occupied = total ? CellBox{lo, hi} : CellBox{};
  return total;
}

void countChunkTriangles(const DensityGrid& grid, const ChunkGrid& chunks, const std::vector<int>& list,
                         std::vector<std::uint32_t>& out, int threads, std::vector<CellBox>* occupied) {
  out.assign(list.size(), 0u);
  if (occupied)
    occupied->assign(list.size(), CellBox{});
  parallelFor(static_cast<int>(list.size()), threads, [&](int i) {
    const std::size_t k = static_cast<std::size_t>(i);
    out[k] = static_cast<std::uint32_t>(
        countTriangles(grid, chunks.cells(list[k]), occupied ? &(*occupied)[k] : nullptr));
  });
}

} // namespace terranaut::planet
