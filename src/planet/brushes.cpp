// Smooth, flatten and stamp kernels over PlanetDensity (see brushes.h).
#include "planet/brushes.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace terranaut::planet {
namespace {

bool finite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

template <typename F> void forEach(const DirtyBox& b, F&& f) {
  for (int z = b.min.z; z < b.max.z; ++z)
    for (int y = b.min.y; y < b.max.y; ++y)
      for (int x = b.min.x; x < b.max.x; ++x)
        f(x, y, z);
}

} // namespace

DirtyBox interiorBox(const PlanetDensity& d, glm::vec3 center, float halfExtent) {
  const glm::vec3 g0 = (center - glm::vec3(halfExtent) - d.origin()) / d.cellSize();
  const glm::vec3 g1 = (center + glm::vec3(halfExtent) - d.origin()) / d.cellSize();
  DirtyBox b;
  for (int a = 0; a < 3; ++a) {
    // Clamp in float first so a huge brush far away cannot overflow the int conversion.
    b.min[a] = static_cast<int>(std::clamp(std::ceil(g0[a]), 1.0f, static_cast<float>(d.size() - 1)));
    b.max[a] = static_cast<int>(std::clamp(std::floor(g1[a]) + 1.0f, 1.0f, static_cast<float>(d.size() - 1)));
  }
  return b;
}

float brushFalloff(float dist, float radius) {
  if (!(dist < radius))
    return 0.0f;
  const float t = 1.0f - dist / radius;
  return t * t * (3.0f - 2.0f * t);
}

bool smoothSphere(PlanetDensity& d, glm::vec3 center, float radius, float amount) {
  if (!finite(center) || !std::isfinite(radius) || !std::isfinite(amount) || radius <= 0.0f)
    return false;
  amount = std::clamp(amount, 0.0f, 1.0f);
  const DirtyBox box = interiorBox(d, center, radius);
  if (box.empty())
    return true;
  // Jacobi step: every neighbour read comes from the field before this call.
  const glm::ivec3 ext = box.max - box.min;
  std::vector<float> next(static_cast<std::size_t>(ext.x) * ext.y * ext.z);
  std::size_t i = 0;
  forEach(box, [&](int x, int y, int z) {
    const float c = d.at(x, y, z);
    const float w = amount * brushFalloff(glm::length(d.worldOf({x, y, z}) - center), radius);
    const float mean = (d.at(x - 1, y, z) + d.at(x + 1, y, z) + d.at(x, y - 1, z) + d.at(x, y + 1, z) +
                        d.at(x, y, z - 1) + d.at(x, y, z + 1)) /
                       6.0f;
    next[i++] = w > 0.0f ? c + w * (mean - c) : c;
  });
  i = 0;
  forEach(box, [&](int x, int y, int z) { d.at(x, y, z) = next[i++]; });
  d.markDirty(box);
  return true;
}

bool flattenSphere(PlanetDensity& d, glm::vec3 center, float radius, glm::vec3 planePoint,
                   glm::vec3 planeNormal, float amount) {
  if (!finite(center) || !finite(planePoint) || !finite(planeNormal) || !std::isfinite(radius) ||
      !std::isfinite(amount) || radius <= 0.0f)
    return false;
  const float len = glm::length(planeNormal);
  if (!(len > 1e-6f))
    return false;
  const glm::vec3 n = planeNormal / len;
  amount = std::clamp(amount, 0.0f, 1.0f);
  const DirtyBox box = interiorBox(d, center, radius);
  if (box.empty())
    return true;
  forEach(box, [&](int x, int y, int z) {
    const glm::vec3 p = d.worldOf({x, y, z});
    const float w = amount * brushFalloff(glm::length(p - center), radius);
    if (w <= 0.0f)
      return;
    const float target = glm::dot(p - planePoint, n);
    float& v = d.at(x, y, z);
    v = v + w * (target - v);
  });
  d.markDirty(box);
  return true;
}

float stampDistance(StampShape shape, glm::vec3 p, glm::vec3 center, glm::vec3 up, glm::vec3 forward,
                    float half) {
  const glm::vec3 q = p - center;
  const glm::vec3 right = glm::cross(up, forward);
  const glm::vec3 local(glm::dot(q, right), glm::dot(q, up), glm::dot(q, forward));
  if (shape == StampShape::Cube) {
    const glm::vec3 e = glm::abs(local) - glm::vec3(half);
    return glm::length(glm::max(e, glm::vec3(0.0f))) + std::min(std::max(e.x, std::max(e.y, e.z)), 0.0f);
  }
  const glm::vec2 e(std::sqrt(local.x * local.x + local.z * local.z) - half, std::fabs(local.y) - half);
  return glm::length(glm::max(e, glm::vec2(0.0f))) + std::min(std::max(e.x, e.y), 0.0f);
}

bool stamp(PlanetDensity& d, StampShape shape, glm::vec3 center, glm::vec3 up, glm::vec3 forward, float half,
           bool add) {
  if (!finite(center) || !finite(up) || !finite(forward) || !std::isfinite(half) || half <= 0.0f)
    return false;
  const float ul = glm::length(up);
  if (!(ul > 1e-6f))
    return false;
  up /= ul;
  forward -= up * glm::dot(forward, up); // orthonormal frame even from a loose hint
  const float fl = glm::length(forward);
  if (!(fl > 1e-6f))
    return false;
  forward /= fl;
  // The cube's corner reaches half*sqrt(3); one extra cell lets the field blend into its neighbours.
  const DirtyBox box = interiorBox(d, center, half * 1.7321f + d.cellSize());
  if (box.empty())
    return true;
  forEach(box, [&](int x, int y, int z) {
    const float s = stampDistance(shape, d.worldOf({x, y, z}), center, up, forward, half);
    float& v = d.at(x, y, z);
    v = add ? std::min(v, s) : std::max(v, -s);
  });
  d.markDirty(box);
  return true;
}

} // namespace terranaut::planet
