// Triangle-soup utilities for tests and exports: welding, closedness, and order-independent comparison
// of two soups (the GPU's atomic append order varies run to run). Plain functions, no GL.
#pragma once

#include "planet/cpu_marcher.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace terranaut::planet {

struct WeldedMesh {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;  // 3 per triangle; degenerate triangles are dropped
  std::size_t degenerateTriangles = 0; // triangles that collapsed when their corners welded together
};

// Merges vertices whose positions fall in the same cell of a grid of size quantum (world units).
WeldedMesh weldVertices(const std::vector<MeshVertex>& soup, float quantum);

struct ClosednessReport {
  bool closed = false;     // every undirected edge used by exactly two triangles
  bool consistent = false; // ...and those two traverse it in opposite directions (orientable, coherent)
  std::size_t edges = 0;
  std::size_t boundaryEdges = 0;    // used once
  std::size_t nonManifoldEdges = 0; // used three or more times
  std::size_t sameDirectionEdges = 0;
};
ClosednessReport checkClosed(const WeldedMesh& mesh);

struct SoupComparison {
  std::size_t trianglesA = 0, trianglesB = 0;
  std::size_t unmatchedA = 0; // vertices of A with no vertex of B within the tolerance
  std::size_t unmatchedB = 0;
  float maxNormalDelta = 0.0f; // worst |nA - nB| over matched pairs
  bool sameTriangleCount() const { return trianglesA == trianglesB; }
  bool sameVertexSet() const { return unmatchedA == 0 && unmatchedB == 0; }
};
// Compares the soups as sets of positions within positionTolerance (world units), both ways.
SoupComparison compareSoups(const std::vector<MeshVertex>& a, const std::vector<MeshVertex>& b,
                            float positionTolerance);

} // namespace terranaut::planet
