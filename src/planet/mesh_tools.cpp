// Welding, closedness and set comparison of marching-cubes triangle soups (see mesh_tools.h).
#include "planet/mesh_tools.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace terranaut::planet {
namespace {

struct Key {
  std::int64_t x, y, z;
  bool operator==(const Key&) const = default;
};
struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h >> 29);
    h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull + (h >> 31);
    return static_cast<std::size_t>(h);
  }
};

Key quantise(glm::vec3 p, float quantum) {
  return {static_cast<std::int64_t>(std::llround(p.x / quantum)),
          static_cast<std::int64_t>(std::llround(p.y / quantum)),
          static_cast<std::int64_t>(std::llround(p.z / quantum))};
}

// Nearest-point queries within tol through a bucket grid of cell size tol (27-bucket search).
struct PointIndex {
  float cell;
  std::unordered_map<Key, std::vector<std::size_t>, KeyHash> buckets;
  const std::vector<MeshVertex>& points;
  PointIndex(const std::vector<MeshVertex>& pts, float tol) : cell(tol), points(pts) {
    buckets.reserve(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i)
      buckets[bucketOf(glm::vec3(pts[i].position))].push_back(i);
  }
  Key bucketOf(glm::vec3 p) const {
    return {static_cast<std::int64_t>(std::floor(p.x / cell)),
            static_cast<std::int64_t>(std::floor(p.y / cell)),
            static_cast<std::int64_t>(std::floor(p.z / cell))};
  }
  // Index of the nearest point within tol, or SIZE_MAX.
  std::size_t nearest(glm::vec3 p, float tol) const {
    const Key b = bucketOf(p);
    std::size_t best = SIZE_MAX;
    float bestD2 = tol * tol;
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          auto it = buckets.find({b.x + dx, b.y + dy, b.z + dz});
          if (it == buckets.end())
            continue;
          for (std::size_t i : it->second) {
            const glm::vec3 d = glm::vec3(points[i].position) - p;
            const float d2 = glm::dot(d, d);
            if (d2 <= bestD2) {
              bestD2 = d2;
              best = i;
            }
          }
        }
    return best;
  }
};

} // namespace

WeldedMesh weldVertices(const std::vector<MeshVertex>& soup, float quantum) {
  WeldedMesh mesh;
  std::unordered_map<Key, std::uint32_t, KeyHash> ids;
  ids.reserve(soup.size() / 2);
  std::uint32_t tri[3];
  for (std::size_t v = 0; v + 2 < soup.size(); v += 3) {
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 p(soup[v + k].position);
      auto [it, inserted] =
          ids.try_emplace(quantise(p, quantum), static_cast<std::uint32_t>(mesh.positions.size()));
      if (inserted)
        mesh.positions.push_back(p);
      tri[k] = it->second;
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      ++mesh.degenerateTriangles;
      continue;
    }
    mesh.indices.insert(mesh.indices.end(), tri, tri + 3);
  }
  return mesh;
}

ClosednessReport checkClosed(const WeldedMesh& mesh) {
  // Per undirected edge: uses, and the signed sum of directions (+1 for lo->hi, -1 for hi->lo).
  struct Use {
    int count = 0;
    int direction = 0;
  };
  std::unordered_map<std::uint64_t, Use> uses;
  uses.reserve(mesh.indices.size());
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = mesh.indices[t + k], b = mesh.indices[t + (k + 1) % 3];
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      Use& u = uses[key];
      ++u.count;
      u.direction += a < b ? 1 : -1;
    }
  }
  ClosednessReport r;
  r.edges = uses.size();
  for (const auto& [key, u] : uses) {
    if (u.count == 1)
      ++r.boundaryEdges;
    if (u.count > 2)
      ++r.nonManifoldEdges;
    if (u.count == 2 && u.direction != 0)
      ++r.sameDirectionEdges;
  }
  r.closed = r.boundaryEdges == 0 && r.nonManifoldEdges == 0 && !mesh.indices.empty();
  r.consistent = r.closed && r.sameDirectionEdges == 0;
  return r;
}

SoupComparison compareSoups(const std::vector<MeshVertex>& a, const std::vector<MeshVertex>& b,
                            float positionTolerance) {
  SoupComparison c;
  c.trianglesA = a.size() / 3;
  c.trianglesB = b.size() / 3;
  const float tol = positionTolerance > 0.0f ? positionTolerance : 1e-6f;
  const PointIndex indexA(a, tol), indexB(b, tol);
  for (const MeshVertex& v : a) {
    const std::size_t j = indexB.nearest(glm::vec3(v.position), tol);
    if (j == SIZE_MAX) {
      ++c.unmatchedA;
      continue;
    }
    c.maxNormalDelta = std::max(c.maxNormalDelta, glm::length(glm::vec3(v.normal) - glm::vec3(b[j].normal)));
  }
  for (const MeshVertex& v : b) {
    if (indexA.nearest(glm::vec3(v.position), tol) == SIZE_MAX)
      ++c.unmatchedB;
  }
  return c;
}

} // namespace terranaut::planet
