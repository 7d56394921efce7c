// CPU marching cubes and its tables: closedness (default planet, edits at the bounds), normals,
// plain-sphere accuracy and winding, triangle count against a brute-force recount, table consistency.
#include "planet/cpu_marcher.h"
#include "planet/mc_tables.h"
#include "planet/mesh_tools.h"
#include "planet/planet_density.h"

#include <glm/gtx/component_wise.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace terranaut::planet {
namespace {

void expectClosed(const std::vector<MeshVertex>& soup, float cell) {
  ASSERT_FALSE(soup.empty());
  ASSERT_EQ(soup.size() % 3, 0u);
  const WeldedMesh mesh = weldVertices(soup, 1e-4f * cell);
  const ClosednessReport r = checkClosed(mesh);
  EXPECT_TRUE(r.closed) << r.boundaryEdges << " boundary, " << r.nonManifoldEdges << " non-manifold edges of "
                        << r.edges;
  EXPECT_TRUE(r.consistent) << r.sameDirectionEdges << " edges traversed twice the same way";
  EXPECT_EQ(r.edges * 2, mesh.indices.size()); // closed triangle mesh: E = 3F/2
}

void expectUnitNormals(const std::vector<MeshVertex>& soup) {
  for (const MeshVertex& v : soup) {
    ASSERT_NEAR(glm::length(glm::vec3(v.normal)), 1.0f, 1e-5f);
    ASSERT_EQ(v.position.w, 1.0f);
    ASSERT_EQ(v.normal.w, 0.0f);
  }
}

// Independent recount straight from the density: cube index by hand, triangles until the -1 terminator.
std::size_t bruteForceTriangles(const PlanetDensity& d) {
  const int n = d.size();
  std::size_t total = 0;
  for (int z = 0; z < n - 1; ++z)
    for (int y = 0; y < n - 1; ++y)
      for (int x = 0; x < n - 1; ++x) {
        int cube = 0;
        const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                  {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
        for (int c = 0; c < 8; ++c)
          cube |= (d.at(x + corner[c][0], y + corner[c][1], z + corner[c][2]) < 0.0f) << c;
        int entries = 0;
        while (entries < 16 && kTriangleTable[cube * 16 + entries] != -1)
          ++entries;
        total += entries / 3;
      }
  return total;
}

TEST(McTables, EdgeTableMatchesTriangleRowsAndCornerNumbering) {
  EXPECT_EQ(kEdgeTable[0], 0);
  EXPECT_EQ(kEdgeTable[255], 0);
  EXPECT_EQ(kEdgeTable[1], 0x109);
  EXPECT_EQ(kEdgeTable[128], 0x8c0);
  for (int c = 0; c < 256; ++c) {
    int used = 0, entries = 0;
    for (; entries < 16 && kTriangleTable[c * 16 + entries] >= 0; ++entries) {
      ASSERT_LT(kTriangleTable[c * 16 + entries], 12);
      used |= 1 << kTriangleTable[c * 16 + entries];
    }
    ASSERT_LT(entries, 16) << "row " << c << " lacks its terminator";
    ASSERT_EQ(entries % 3, 0);
    EXPECT_EQ(used, kEdgeTable[c]) << "case " << c;
    EXPECT_EQ(triangleCount(c), entries / 3);
    for (int i = entries; i < 16; ++i)
      ASSERT_EQ(kTriangleTable[c * 16 + i], -1);
    // Complementary cases cross the same edges.
    EXPECT_EQ(kEdgeTable[c], kEdgeTable[255 - c]);
  }
  for (int e = 0; e < 12; ++e) { // +axis orientation: endpoints differ in exactly one coordinate, upward
    const int* a = kCornerOffsets[kEdgeCorners[e][0]];
    const int* b = kCornerOffsets[kEdgeCorners[e][1]];
    EXPECT_EQ((b[0] - a[0]) + (b[1] - a[1]) + (b[2] - a[2]), 1) << "edge " << e;
    EXPECT_EQ(std::abs(b[0] - a[0]) + std::abs(b[1] - a[1]) + std::abs(b[2] - a[2]), 1) << "edge " << e;
  }
}

TEST(CpuMarcher, DefaultPlanetIsClosedWithUnitNormals) {
  PlanetDensity d(64);
  d.generate(1);
  const std::vector<MeshVertex> soup = marchCubes(d);
  expectClosed(soup, d.cellSize());
  expectUnitNormals(soup);
  EXPECT_EQ(soup.size() / 3, bruteForceTriangles(d));
  EXPECT_EQ(soup.size() / 3, countTriangles(gridOf(d)));
  // Every vertex lies inside the volume, strictly within the outer ring of cells.
  for (const MeshVertex& v : soup)
    ASSERT_LE(glm::compMax(glm::abs(glm::vec3(v.position))), kVolumeHalfExtent - d.cellSize() * 0.5f);
}

TEST(CpuMarcher, StaysClosedAfterEditsAtTheVolumeBounds) {
  PlanetDensity d(48);
  d.generate(6);
  std::mt19937 rng(77);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), rad(2.0f, 12.0f), str(-30.0f, 60.0f);
  for (int i = 0; i < 60; ++i) {
    glm::vec3 c(u(rng), u(rng), u(rng));
    c[i % 3] = (i % 2 ? 1.0f : -1.0f); // pinned to a face of the volume
    ASSERT_TRUE(d.edit(c * kVolumeHalfExtent * glm::vec3(1.0f, 0.9f, 1.0f), rad(rng), str(rng)));
  }
  ASSERT_TRUE(d.edit(glm::vec3(kVolumeHalfExtent), 20.0f, 200.0f)); // a solid corner block
  const std::vector<MeshVertex> soup = marchCubes(d);
  expectClosed(soup, d.cellSize());
  expectUnitNormals(soup);
  EXPECT_EQ(soup.size() / 3, bruteForceTriangles(d));
}

TEST(CpuMarcher, PlainSphereIsAccurateAndFacesOutward) {
  PlanetDensity d(64);
  const glm::vec3 centre(0.41f, 0.17f, -0.29f);
  const float radius = 19.0f;
  const int n = d.size();
  auto& v = d.mutableData();
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        v[x + n * (y + n * z)] = glm::length(d.worldOf({x, y, z}) - centre) - radius;
  d.markAllDirty();
  const std::vector<MeshVertex> soup = marchCubes(d);
  expectClosed(soup, d.cellSize());
  expectUnitNormals(soup);
  float worst = 0.0f;
  for (const MeshVertex& m : soup) {
    const glm::vec3 p(m.position);
    worst = std::max(worst, std::abs(glm::length(p - centre) - radius));
    ASSERT_GT(glm::dot(glm::vec3(m.normal), glm::normalize(p - centre)), 0.99f);
  }
  EXPECT_LT(worst, 0.05f * d.cellSize());
  for (std::size_t t = 0; t < soup.size(); t += 3) {
    const glm::vec3 a(soup[t].position), b(soup[t + 1].position), c(soup[t + 2].position);
    const glm::vec3 faceNormal = glm::cross(b - a, c - a); // counter-clockwise seen from outside
    if (glm::length(faceNormal) < 1e-8f)
      continue;
    ASSERT_GT(glm::dot(faceNormal, (a + b + c) / 3.0f - centre), 0.0f)
        << "triangle " << t / 3 << " winds inward";
  }
  // Surface area of the mesh approaches 4 pi r^2.
  double area = 0.0;
  for (std::size_t t = 0; t < soup.size(); t += 3)
    area += 0.5 * glm::length(glm::cross(glm::vec3(soup[t + 1].position - soup[t].position),
                                         glm::vec3(soup[t + 2].position - soup[t].position)));
  EXPECT_NEAR(area, 4.0 * 3.14159265358979 * radius * radius,
              0.03 * 4.0 * 3.14159265358979 * radius * radius);
}

TEST(CpuMarcher, TriangleCountMatchesBruteForceOnManySeeds) {
  for (std::uint64_t seed : {10ull, 11ull, 12ull}) {
    PlanetDensity d(40);
    d.generate(seed);
    EXPECT_EQ(marchCubes(d).size() / 3, bruteForceTriangles(d)) << "seed " << seed;
  }
}

TEST(MeshTools, CompareSoupsIsOrderIndependentAndSeesDifferences) {
  PlanetDensity d(40);
  d.generate(2);
  const std::vector<MeshVertex> a = marchCubes(d);
  std::vector<MeshVertex> b = a;
  // Shuffle whole triangles, as the GPU's atomic append order would, and jitter below tolerance.
  std::mt19937 rng(1);
  for (std::size_t t = b.size() / 3 - 1; t > 0; --t) {
    const std::size_t j = std::uniform_int_distribution<std::size_t>(0, t)(rng);
    for (int k = 0; k < 3; ++k)
      std::swap(b[3 * t + k], b[3 * j + k]);
  }
  const float tol = 1e-4f * d.cellSize();
  for (MeshVertex& v : b)
    v.position.x += 0.3f * tol;
  SoupComparison c = compareSoups(a, b, tol);
  EXPECT_TRUE(c.sameTriangleCount());
  EXPECT_TRUE(c.sameVertexSet()) << c.unmatchedA << " / " << c.unmatchedB;
  EXPECT_LT(c.maxNormalDelta, 1e-6f);

  b[7].position.y += 0.5f; // one vertex moved well beyond tolerance
  b.resize(b.size() - 3);  // and one triangle fewer
  c = compareSoups(a, b, tol);
  EXPECT_FALSE(c.sameTriangleCount());
  EXPECT_FALSE(c.sameVertexSet());
  EXPECT_GE(c.unmatchedB, 1u);
}

TEST(MeshTools, OpenMeshIsReported) {
  PlanetDensity d(40);
  d.generate(2);
  std::vector<MeshVertex> soup = marchCubes(d);
  soup.resize(soup.size() - 3); // drop a triangle: three boundary edges appear
  const ClosednessReport r = checkClosed(weldVertices(soup, 1e-5f));
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.boundaryEdges, 3u);
}

} // namespace
} // namespace terranaut::planet
