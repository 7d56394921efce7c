// Chunked remesh against the CPU reference: only the touched chunks re-march, a remeshed chunk's border
// matches its untouched neighbours, 256^3 after 200 seeded edits, ranges never overrun, and the guard
// cases (brush at the volume border, thousands of edits in one frame, a carve that empties a chunk, a
// fill that makes one solid, a pool that cannot grow).
#include "gl/debug_output.h"
#include "planet/mesh_tools.h"
#include "planet/planet_density.h"
#include "planet/planet_gpu.h"
#include "render_graph/gl_backend.h"

#include "common/gl_test_context.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace terranaut::planet {
namespace {

namespace rg = render_graph;

struct GraphEnv {
  rg::GlBackend backend{false};
  rg::GraphRuntime runtime{backend, rg::RuntimeOptions{rg::TimingMode::Off}};
  void frame(PlanetGpu& gpu, PlanetDensity& d) {
    gpu.sync(d);
    rg::RenderGraph graph(runtime);
    gpu.addMarchPass(graph);
    graph.compile();
    graph.execute();
  }
};

void expectMatchesCpu(const PlanetGpu& gpu, const PlanetDensity& d) {
  const std::vector<MeshVertex> gpuMesh = gpu.readMesh();
  const std::vector<MeshVertex> cpuMesh = marchCubes(d);
  const SoupComparison c = compareSoups(gpuMesh, cpuMesh, 1e-4f * d.cellSize());
  EXPECT_TRUE(c.sameTriangleCount()) << c.trianglesA << " GPU vs " << c.trianglesB << " CPU triangles";
  EXPECT_TRUE(c.sameVertexSet()) << c.unmatchedA << " GPU / " << c.unmatchedB << " CPU vertices unmatched";
  EXPECT_LT(c.maxNormalDelta, 1e-4f);
  EXPECT_EQ(gpu.triangleCount(), cpuMesh.size() / 3);
}

void expectClosed(const PlanetGpu& gpu, float cell) {
  const ClosednessReport r = checkClosed(weldVertices(gpu.readMesh(), 1e-4f * cell));
  EXPECT_TRUE(r.closed) << r.boundaryEdges << " boundary, " << r.nonManifoldEdges << " non-manifold of "
                        << r.edges;
  EXPECT_TRUE(r.consistent) << r.sameDirectionEdges << " edges traversed twice the same way";
}

// Every command points into its chunk's range with the host's count, and no record outside a drawn range
// was written (the pool was cleared to a sentinel before the march).
void expectRangesHold(const PlanetGpu& gpu, float sentinel) {
  const std::vector<gpu::DrawArraysIndirectCommand> cmds = gpu.readCommands();
  const std::vector<MeshVertex> pool = gpu.readPool();
  std::vector<char> drawn(pool.size(), 0);
  for (int i = 0; i < gpu.chunks().count(); ++i) {
    const ChunkPool::Chunk& c = gpu.pool().chunk(i);
    const gpu::DrawArraysIndirectCommand& k = cmds[static_cast<std::size_t>(i)];
    ASSERT_EQ(k.count, 3u * c.triangles) << "chunk " << i;
    if (k.count == 0)
      continue;
    ASSERT_EQ(k.first, c.first) << "chunk " << i;
    ASSERT_LE(k.count, c.capacity);
    ASSERT_LE(k.first + k.count, pool.size());
    for (std::uint32_t v = k.first; v < k.first + k.count; ++v)
      drawn[v] = 1;
  }
  for (std::size_t v = 0; v < pool.size(); ++v) {
    const bool isSentinel = pool[v].position.x == sentinel && pool[v].normal.w == sentinel;
    ASSERT_EQ(!drawn[v], isSentinel) << "record " << v
                                     << (drawn[v] ? " drawn but unwritten" : " written outside a range");
  }
}

TEST(PlanetChunks, GridMapsDirtyBoxesToTheChunksThatReadThem) {
  const ChunkGrid g(64, 16); // 63 cells: chunks of 16, 16, 16, 15
  EXPECT_EQ(g.perAxis(), 4);
  EXPECT_EQ(g.cells(3).max.x, 63);
  EXPECT_EQ(g.cells(3).cellCount(), 15 * 16 * 16);
  // Sample 17 is read by cells 15..17 (corners) and 14..18 (gradients): chunks 0 and 1 on x.
  EXPECT_EQ(g.touched({glm::ivec3(17, 20, 20), glm::ivec3(18, 21, 21)}),
            (std::vector<int>{4 * 1 + 16 * 1, 1 + 4 + 16}));
  EXPECT_EQ(g.touched({glm::ivec3(20), glm::ivec3(21)}), (std::vector<int>{1 + 4 + 16}));
  EXPECT_EQ(g.touched({glm::ivec3(0), glm::ivec3(64)}).size(), 64u);
  EXPECT_TRUE(g.touched({}).empty());
  EXPECT_THROW(ChunkGrid(64, 6), std::invalid_argument);
}

TEST(PlanetChunks, PoolMovesGrownChunksAndFreesEmptiedOnes) {
  ChunkPool p(3);
  p.setCounts({0, 1, 2}, {10, 0, 60});
  ASSERT_GT(p.place(), 0u) << "an empty pool must ask to grow";
  p.relayout(p.layoutVertices());
  std::size_t nonEmpty = 0;
  std::vector<ChunkPool::Job> jobs = p.takeJobs(nonEmpty);
  EXPECT_EQ(jobs.size(), 3u);
  EXPECT_EQ(nonEmpty, 2u);
  EXPECT_EQ(jobs[2].chunk, 1) << "empty chunks go last";
  const std::uint64_t first0 = p.chunk(0).first;
  p.setCounts({0}, {11}); // within its slack: stays put
  EXPECT_EQ(p.place(), 0u);
  EXPECT_EQ(p.chunk(0).first, first0);
  p.setCounts({2}, {0}); // emptied: its range is free again
  EXPECT_EQ(p.place(), 0u);
  EXPECT_EQ(p.chunk(2).capacity, 0u);
  p.setCounts({0}, {30}); // outgrows its range: moves into the freed one
  EXPECT_EQ(p.place(), 0u);
  EXPECT_NE(p.chunk(0).first, first0);
  EXPECT_GE(p.chunk(0).capacity, 90u);
  p.setCounts({1}, {1000}); // no room: must grow, the others keep their ranges
  EXPECT_GT(p.place(), 0u);
  EXPECT_EQ(p.unplacedCount(), 1u);
  jobs = p.takeJobs(nonEmpty);
  for (const ChunkPool::Job& j : jobs)
    EXPECT_NE(j.chunk, 1) << "a chunk without room is not marched";
  EXPECT_EQ(p.triangles(), 1030u);
}

TEST(PlanetChunks, AnEditRemarchesOnlyItsChunksAndBordersMatchTheNeighbours) {
  REQUIRE_GL();
  PlanetDensity d(64);
  d.generate(kDefaultSeed);
  PlanetGpu gpu(testing::shaderLoader(), d.size());
  GraphEnv env;
  env.frame(gpu, d);
  EXPECT_TRUE(gpu.lastRemesh().relayout);
  expectMatchesCpu(gpu, d);
  // Brushes beside the x = 16 cell face between chunk columns 0 and 1: at 19.5 cells chunk column 0 is
  // out of reach (its cells read samples up to 17), at 17.6 it is just in reach through the gradient,
  // at 16 the face itself moves. Each time the welded mesh must stay closed and equal the CPU's.
  const float cell = d.cellSize();
  std::vector<std::size_t> jobs;
  for (const float x : {19.5f, 17.6f, 16.0f}) {
    // Down the column from radius 24.5: above the relief, below the floating islands.
    const glm::vec3 column = d.origin() + glm::vec3(x, 0.0f, 24.0f) * cell;
    const float y0 = std::sqrt(24.5f * 24.5f - column.x * column.x - column.z * column.z);
    const auto hit = d.raycast(glm::vec3(column.x, y0, column.z), glm::vec3(0.0f, -1.0f, 0.0f), 100.0f);
    ASSERT_TRUE(hit && hit->distance > 0.0f);
    for (float strength : {4.0f, -7.0f}) {
      ASSERT_TRUE(d.edit(glm::vec3(d.origin().x + x * cell, hit->position.y, hit->position.z), 1.2f * cell,
                         strength));
      env.frame(gpu, d);
      EXPECT_FALSE(gpu.lastRemesh().relayout);
      jobs.push_back(gpu.lastRemesh().jobs);
      EXPECT_LE(jobs.back(), 8u) << "only the chunks around the brush";
      expectMatchesCpu(gpu, d);
      expectClosed(gpu, cell);
    }
  }
  EXPECT_LT(jobs[0], jobs[2]) << "19.5 cells must leave chunk column 0 alone, 17.6 must not";
  EXPECT_NO_GL_ERRORS();
}

TEST(PlanetChunks, RangesNeverOverrunAfterMovesAndGrowth) {
  REQUIRE_GL();
  PlanetDensity d(48);
  d.generate(kDefaultSeed);
  PlanetGpu gpu(testing::shaderLoader(), d.size(), {8, 0});
  GraphEnv env;
  const float kSentinel = -12345.5f;
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  for (int f = 0; f < 6; ++f) {
    for (int i = 0; i < 12; ++i) {
      const glm::vec3 c = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + 1e-3f) * 21.0f;
      ASSERT_TRUE(d.edit(c, 3.0f, (i % 2 ? 8.0f : -8.0f)));
    }
    gpu.sync(d);
    // Clear the pool, then march everything: only drawn ranges may be written.
    glClearNamedBufferData(gpu.poolBuffer(), GL_R32F, GL_RED, GL_FLOAT, &kSentinel);
    gpu.dispatchMarchNow();
    expectRangesHold(gpu, kSentinel);
  }
  expectMatchesCpu(gpu, d);
  EXPECT_NO_GL_ERRORS();
}

TEST(PlanetChunks, GuardCasesStayClosedAndMatchTheCpu) {
  REQUIRE_GL();
  PlanetDensity d(64);
  d.generate(kDefaultSeed);
  PlanetGpu gpu(testing::shaderLoader(), d.size());
  GraphEnv env;
  env.frame(gpu, d);
  // Brushes on and past the volume border, corners included.
  for (const glm::vec3 c : {glm::vec3(kVolumeHalfExtent), glm::vec3(-kVolumeHalfExtent, 0.0f, 0.0f),
                            glm::vec3(0.0f, 31.5f, 0.0f)})
    ASSERT_TRUE(d.edit(c, 8.0f, -30.0f));
  env.frame(gpu, d);
  expectMatchesCpu(gpu, d);
  expectClosed(gpu, d.cellSize());
  // Three thousand edits in one frame.
  std::mt19937 rng(77);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  for (int i = 0; i < 3000; ++i)
    ASSERT_TRUE(d.edit(glm::vec3(unit(rng), unit(rng), unit(rng)) * 26.0f, 1.5f, i % 2 ? 2.0f : -2.0f));
  env.frame(gpu, d);
  expectMatchesCpu(gpu, d);
  expectClosed(gpu, d.cellSize());
  // A carve that empties a surface chunk off the volume border (a border chunk keeps the forced-air
  // ring's surface), then a fill that makes it solid: both brushes cover the chunk with strength to spare.
  const auto hit = d.raycast(glm::vec3(14.1f), glm::vec3(-1.0f), 100.0f);
  ASSERT_TRUE(hit && hit->distance > 0.0f);
  const glm::ivec3 coord =
      glm::ivec3((hit->position - d.origin()) / d.cellSize()) / gpu.chunks().chunkCells();
  const int chunk = coord.x + gpu.chunks().perAxis() * (coord.y + gpu.chunks().perAxis() * coord.z);
  glm::vec3 lo, hi;
  gpu.chunks().bounds(chunk, d, lo, hi);
  const glm::vec3 centre = 0.5f * (lo + hi);
  ASSERT_GT(gpu.pool().chunk(chunk).triangles, 0u);
  ASSERT_TRUE(d.edit(centre, 40.0f, -5000.0f));
  env.frame(gpu, d);
  EXPECT_EQ(gpu.pool().chunk(chunk).triangles, 0u);
  EXPECT_EQ(gpu.pool().chunk(chunk).capacity, 0u) << "an emptied chunk gives its range back";
  EXPECT_EQ(gpu.readCommands()[static_cast<std::size_t>(chunk)].count, 0u);
  expectMatchesCpu(gpu, d);
  expectClosed(gpu, d.cellSize());
  ASSERT_TRUE(d.edit(centre, 40.0f, 20000.0f));
  env.frame(gpu, d);
  EXPECT_EQ(gpu.pool().chunk(chunk).triangles, 0u) << "solid: no surface either";
  EXPECT_EQ(gpu.readCommands()[static_cast<std::size_t>(chunk)].count, 0u);
  expectMatchesCpu(gpu, d);
  expectClosed(gpu, d.cellSize());
  EXPECT_NO_GL_ERRORS();
}

TEST(PlanetChunks, APoolThatCannotGrowKeepsTheLastGoodMesh) {
  REQUIRE_GL();
  PlanetDensity d(64);
  d.generate(kDefaultSeed);
  const std::size_t exact = [&] {
    PlanetGpu probe(testing::shaderLoader(), d.size(), {8, 0});
    probe.sync(d);
    return static_cast<std::size_t>(probe.pool().layoutVertices()) * sizeof(MeshVertex);
  }();
  d.markAllDirty();
  PlanetGpu gpu(testing::shaderLoader(), d.size(), {8, exact}); // no headroom
  GraphEnv env;
  env.frame(gpu, d);
  ASSERT_TRUE(gpu.poolError().empty()) << gpu.poolError();
  EXPECT_EQ(gpu.poolBytes(), exact);
  const std::vector<gpu::DrawArraysIndirectCommand> before = gpu.readCommands();
  // A cavity inside the solid chunk (3,3,3) (cells 24..31 of 8-cell chunks: no surface, so no range)
  // needs room the exact-size pool does not have.
  const int cavityChunk = 3 + 8 * (3 + 8 * 3);
  ASSERT_EQ(gpu.pool().chunk(cavityChunk).triangles, 0u);
  glm::vec3 lo, hi;
  gpu.chunks().bounds(cavityChunk, d, lo, hi);
  const glm::vec3 cavity = 0.5f * (lo + hi);
  ASSERT_TRUE(d.edit(cavity, 3.0f, -30.0f));
  env.frame(gpu, d);
  EXPECT_FALSE(gpu.poolError().empty()) << "the HUD and stderr must say the pool is full";
  EXPECT_EQ(gpu.pool().unplacedCount(), 1u);
  EXPECT_GT(gpu.pool().chunk(cavityChunk).triangles, 0u);
  EXPECT_EQ(gpu.poolBytes(), exact);
  const std::vector<gpu::DrawArraysIndirectCommand> after = gpu.readCommands();
  for (int i = 0; i < gpu.chunks().count(); ++i) {
    const ChunkPool::Chunk& c = gpu.pool().chunk(i);
    const auto& a = after[static_cast<std::size_t>(i)];
    const auto& b = before[static_cast<std::size_t>(i)];
    if (c.pending) { // did not fit: still drawing its old mesh from its old range
      EXPECT_EQ(a.count, b.count) << "chunk " << i;
      EXPECT_EQ(a.first, b.first) << "chunk " << i;
    } else {
      EXPECT_EQ(a.count, 3u * c.triangles) << "chunk " << i;
    }
  }
  // Filling the cavity back needs no room: the pool is whole again and the error clears.
  ASSERT_TRUE(d.edit(cavity, 3.0f, 30.0f));
  env.frame(gpu, d);
  EXPECT_TRUE(gpu.poolError().empty()) << gpu.poolError();
  EXPECT_EQ(gpu.pool().unplacedCount(), 0u);
  expectMatchesCpu(gpu, d);
  EXPECT_NO_GL_ERRORS();
}

// The scale: 256^3 after 200 seeded edits, the GPU soup equal to the CPU reference.
TEST(PlanetChunks, Grid256MatchesCpuAfter200SeededEdits) {
  REQUIRE_GL();
  PlanetDensity d(256);
  d.generate(kDefaultSeed);
  PlanetGpu gpu(testing::shaderLoader(), d.size());
  GraphEnv env;
  env.frame(gpu, d);
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), rad(0.6f, 3.0f), str(2.0f, 9.0f),
      dist(12.0f, 34.0f);
  for (int i = 0; i < 200; ++i) {
    glm::vec3 dir(unit(rng), unit(rng), unit(rng));
    if (glm::length(dir) < 1e-3f)
      dir = glm::vec3(1.0f, 0.0f, 0.0f);
    ASSERT_TRUE(d.edit(glm::normalize(dir) * dist(rng), rad(rng), (i % 3 == 0 ? -1.0f : 1.0f) * str(rng)));
    if (i % 7 == 6)
      env.frame(gpu, d); // several edits per frame, as a held brush does
  }
  env.frame(gpu, d);
  expectMatchesCpu(gpu, d);
  EXPECT_LE(gpu.poolBytes(), 48u << 20) << "the default planet's mesh at 256^3 fits 48 MB";
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::planet
