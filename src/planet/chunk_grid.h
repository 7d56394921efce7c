// ChunkGrid: the marching-cubes cells of an N^3 density grid split into cubic chunks, the unit of remeshing
// (PlanetGpu re-marches only the chunks an edit touches). Engine-free. Every cell belongs to exactly one
// chunk and reads its samples straight from the global field (corners one sample past the chunk, gradients
// two), so neighbouring chunks agree bit for bit on their shared faces.
#pragma once

#include "planet/cpu_marcher.h"
#include "planet/planet_density.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace terranaut::planet {

struct CellBox {
  glm::ivec3 min{0}; // inclusive cell index
  glm::ivec3 max{0}; // exclusive
  int cellCount() const {
    const glm::ivec3 e = max - min;
    return e.x * e.y * e.z;
  }
};

class ChunkGrid {
public:
  static constexpr int kDefaultChunkCells = 16; // tests/bench/planet_gpu_bench.cpp measures 16 vs 32

  // chunkCells must be a positive multiple of 4 (the march's work-group edge); throws otherwise.
  ChunkGrid(int n, int chunkCells = kDefaultChunkCells);

  int grid() const { return n_; }
  int chunkCells() const { return chunkCells_; }
  int perAxis() const { return perAxis_; }
  int count() const { return perAxis_ * perAxis_ * perAxis_; }
  glm::ivec3 coordOf(int index) const;
  CellBox cells(int index) const; // clamped to the (n-1)^3 cells
  // World-space bounds of everything a chunk can emit (its cells' sample corners).
  void bounds(int index, const PlanetDensity& density, glm::vec3& lo, glm::vec3& hi) const;
  // Chunks whose mesh depends on a sample in `samples` (a PlanetDensity dirty box), sorted by index.
  // A cell reads corners c..c+1 and their central-difference neighbours c-1..c+2.
  std::vector<int> touched(const DirtyBox& samples) const;

private:
  int n_, chunkCells_, perAxis_;
};

// Triangles the marcher emits for the cells in `box` (the table count; no geometry). With `occupied`,
// also the smallest box of the cells that emit any (empty, {0, 0}, when none do): every vertex of the
// chunk lies inside it (the per-view cull's bounds, planet/chunk_cull.h).
std::size_t countTriangles(const DensityGrid& grid, const CellBox& box, CellBox* occupied = nullptr);

// countTriangles for each listed chunk, spread over `threads` (0 = all hardware threads); out[i] is
// chunk chunks[i]'s count, the same for any thread count, and occupied[i] (when given) its cells.
void countChunkTriangles(const DensityGrid& grid, const ChunkGrid& chunks, const std::vector<int>& list,
                         std::vector<std::uint32_t>& out, int threads = 0,
                         std::vector<CellBox>* occupied = nullptr);

} // namespace terranaut::planet
