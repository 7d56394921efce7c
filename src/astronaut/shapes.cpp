// Procedural primitives for generated meshes: rings of vertices around an axis, closed by pole fans.
#include "astronaut/shapes.h"

#include <cmath>

#include <glm/gtc/constants.hpp>

namespace terranaut::astronaut {
namespace {

// Builds a closed surface of revolution from latitude rings (exclusive of the two poles) and
// fixes winding so every face normal agrees with its vertices' analytic normals.
struct RingBuilder {
  ShapeMesh mesh;
  int segments = 0;
  void orient() {
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      const glm::vec3 &a = mesh.positions[mesh.indices[t]], &b = mesh.positions[mesh.indices[t + 1]],
                      &c = mesh.positions[mesh.indices[t + 2]];
      const glm::vec3 n = mesh.normals[mesh.indices[t]] + mesh.normals[mesh.indices[t + 1]] +
                          mesh.normals[mesh.indices[t + 2]];
      if (glm::dot(glm::cross(b - a, c - a), n) < 0.0f)
        std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
    }
  }
  // ringCount rings of `segments` vertices each were pushed after the south pole (index 0); the
  // north pole is the last vertex.
  void stitch(int ringCount) {
    const auto ring = [&](int r, int s) { return std::uint32_t(1 + r * segments + (s % segments)); };
    const std::uint32_t north = std::uint32_t(mesh.positions.size() - 1);
    for (int s = 0; s < segments; ++s) {
      mesh.indices.insert(mesh.indices.end(), {0u, ring(0, s + 1), ring(0, s)});
      mesh.indices.insert(mesh.indices.end(), {north, ring(ringCount - 1, s), ring(ringCount - 1, s + 1)});
      for (int r = 0; r + 1 < ringCount; ++r) {
        mesh.indices.insert(mesh.indices.end(), {ring(r, s), ring(r, s + 1), ring(r + 1, s + 1)});
        mesh.indices.insert(mesh.indices.end(), {ring(r, s), ring(r + 1, s + 1), ring(r + 1, s)});
      }
    }
    orient();
  }
};

} // namespace

void ShapeMesh::append(const ShapeMesh& other) {
  const std::uint32_t base = std::uint32_t(positions.size());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  for (std::uint32_t i : other.indices)
    indices.push_back(base + i);
}

ShapeMesh makeEllipsoid(glm::vec3 center, glm::vec3 radii, int segments, int rings) {
  RingBuilder b;
  b.segments = segments;
  auto push = [&](glm::vec3 unit) {
    b.mesh.positions.push_back(center + unit * radii);
    b.mesh.normals.push_back(glm::normalize(unit / radii)); // gradient of the implicit ellipsoid
  };
  push({0, -1, 0});
  for (int r = 1; r < rings; ++r) {
    const float phi = -glm::half_pi<float>() + glm::pi<float>() * float(r) / float(rings);
    for (int s = 0; s < segments; ++s) {
      const float theta = glm::two_pi<float>() * float(s) / float(segments);
      push({std::cos(phi) * std::sin(theta), std::sin(phi), std::cos(phi) * std::cos(theta)});
    }
  }
  push({0, 1, 0});
  b.stitch(rings - 1);
  return b.mesh;
}

ShapeMesh makeCapsule(glm::vec3 a, glm::vec3 bEnd, float radius, int segments, int capRings) {
  RingBuilder b;
  b.segments = segments;
  const glm::vec3 d = glm::normalize(bEnd - a);
  const glm::vec3 ref = std::abs(d.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  const glm::vec3 u = glm::normalize(glm::cross(d, ref)), v = glm::cross(d, u);
  auto push = [&](glm::vec3 c, glm::vec3 n) {
    b.mesh.positions.push_back(c + radius * n);
    b.mesh.normals.push_back(n);
  };
  push(a, -d);
  int ringCount = 0;
  for (int half = 0; half < 2; ++half) {
    const glm::vec3 c = half == 0 ? a : bEnd;
    // South cap: latitudes -90..0 (exclusive of the pole); north cap: 0..90.
    for (int r = half == 0 ? 1 : 0; r <= (half == 0 ? capRings : capRings - 1); ++r) {
      const float phi = half == 0
                            ? -glm::half_pi<float>() + glm::half_pi<float>() * float(r) / float(capRings)
                            : glm::half_pi<float>() * float(r) / float(capRings);
      for (int s = 0; s < segments; ++s) {
        const float theta = glm::two_pi<float>() * float(s) / float(segments);
        push(c, std::cos(phi) * (std::cos(theta) * u + std::sin(theta) * v) + std::sin(phi) * d);
      }
      ++ringCount;
    }
  }
  push(bEnd, d);
  b.stitch(ringCount);
  return b.mesh;
}

ShapeMesh makeBox(glm::vec3 center, glm::vec3 h) {
  ShapeMesh m;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      glm::vec3 n(0.0f);
      n[axis] = float(sign);
      const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
      const std::uint32_t base = std::uint32_t(m.positions.size());
      for (int k = 0; k < 4; ++k) {
        glm::vec3 p = n * h;
        p[ua] = ((k == 1 || k == 2) ? 1.0f : -1.0f) * h[ua];
        p[va] = (k >= 2 ? 1.0f : -1.0f) * h[va];
        m.positions.push_back(center + p);
        m.normals.push_back(n);
      }
      // Quad corners (-,-) (+,-) (+,+) (-,+) in (ua, va); ua x va = axis, so this winds outward for +.
      if (sign > 0)
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      else
        m.indices.insert(m.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
    }
  }
  return m;
}

} // namespace terranaut::astronaut
