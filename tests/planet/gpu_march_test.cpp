// GPU marching cubes against the CPU reference: same triangle count and vertex set on the default planet
// and after 200 seeded edits, unit normals and a closed mesh (the chunk cases are in gpu_chunk_test.cpp).
#include "gl/debug_output.h"
#include "planet/mesh_tools.h"
#include "planet/planet_density.h"
#include "planet/planet_gpu.h"
#include "render_graph/gl_backend.h"

#include "common/gl_test_context.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace terranaut::planet {
namespace {

namespace rg = render_graph;

struct GraphEnv {
  rg::GlBackend backend{false};
  rg::GraphRuntime runtime{backend, rg::RuntimeOptions{rg::TimingMode::Off}};
  // One frame's worth of the game loop: mirror the field, march if it changed.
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
  ASSERT_FALSE(cpuMesh.empty());
  const SoupComparison c = compareSoups(gpuMesh, cpuMesh, 1e-4f * d.cellSize());
  EXPECT_TRUE(c.sameTriangleCount()) << c.trianglesA << " GPU vs " << c.trianglesB << " CPU triangles";
  EXPECT_TRUE(c.sameVertexSet()) << c.unmatchedA << " GPU / " << c.unmatchedB << " CPU vertices unmatched";
  EXPECT_LT(c.maxNormalDelta, 1e-4f);
  EXPECT_EQ(gpuMesh.size(), countTriangles(gridOf(d)) * 3);
}

void expectUnitNormalsAndClosed(const std::vector<MeshVertex>& mesh, float cell) {
  ASSERT_FALSE(mesh.empty());
  ASSERT_EQ(mesh.size() % 3, 0u);
  for (const MeshVertex& v : mesh) {
    ASSERT_NEAR(glm::length(glm::vec3(v.normal)), 1.0f, 1e-5f);
    ASSERT_EQ(v.position.w, 1.0f);
    ASSERT_EQ(v.normal.w, 0.0f);
  }
  const WeldedMesh welded = weldVertices(mesh, 1e-4f * cell);
  const ClosednessReport r = checkClosed(welded);
  EXPECT_TRUE(r.closed) << r.boundaryEdges << " boundary, " << r.nonManifoldEdges << " non-manifold of "
                        << r.edges;
  EXPECT_TRUE(r.consistent) << r.sameDirectionEdges << " edges traversed twice the same way";
}

TEST(PlanetGpu, DefaultPlanetMatchesCpuMarcher) {
  REQUIRE_GL();
  PlanetDensity d(64);
  d.generate(kDefaultSeed);
  PlanetGpu gpu(testing::shaderLoader(), d.size());
  GraphEnv env;
  env.frame(gpu, d);
  EXPECT_EQ(gpu.marchCount(), 1u);
  expectMatchesCpu(gpu, d);
  expectUnitNormalsAndClosed(gpu.readMesh(), d.cellSize());
  EXPECT_NO_GL_ERRORS();
}

TEST(PlanetGpu, MatchesCpuAfter200SeededEdits) {
  REQUIRE_GL();
  PlanetDensity d(64);
  d.generate(kDefaultSeed);
  PlanetGpu gpu(testing::shaderLoader(), d.size());
  GraphEnv env;
  env.frame(gpu, d);
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), rad(1.5f, 5.0f), str(2.0f, 9.0f),
      dist(12.0f, 34.0f);
  for (int i = 0; i < 200; ++i) {
    glm::vec3 dir(unit(rng), unit(rng), unit(rng));
    if (glm::length(dir) < 1e-3f)
      dir = glm::vec3(1.0f, 0.0f, 0.0f);
    const glm::vec3 center = glm::normalize(dir) * dist(rng); // some land past the volume bounds
    ASSERT_TRUE(d.edit(center, rad(rng), (i % 3 == 0 ? -1.0f : 1.0f) * str(rng)));
    if (i % 7 == 6)
      env.frame(gpu, d); // several edits per frame, as a held brush does
  }
  env.frame(gpu, d);
  expectMatchesCpu(gpu, d);
  expectUnitNormalsAndClosed(gpu.readMesh(), d.cellSize());
  const std::vector<float> mirror = gpu.readDensityMirror();
  ASSERT_EQ(mirror.size(), d.data().size());
  EXPECT_EQ(std::memcmp(mirror.data(), d.data().data(), mirror.size() * sizeof(float)), 0);
  EXPECT_NO_GL_ERRORS();
}

TEST(PlanetGpu, RejectsAMismatchedGrid) {
  REQUIRE_GL();
  PlanetGpu gpu(testing::shaderLoader(), 48);
  PlanetDensity d(64);
  d.generate(kDefaultSeed);
  EXPECT_THROW(gpu.sync(d), std::invalid_argument);
  EXPECT_TRUE(d.isDirty()) << "a rejected sync must not consume the dirty box";
  EXPECT_THROW(PlanetGpu(testing::shaderLoader(), 8), std::invalid_argument);
  EXPECT_THROW(PlanetGpu(testing::shaderLoader(), 64, {6, 0}), std::invalid_argument);
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::planet
