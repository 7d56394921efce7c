// ChunkCull: view planes, the solid core ball, and the reference cull (glsl/planet/cull.comp.glsl).
#include "planet/chunk_cull.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace terranaut::planet {

namespace {

glm::vec4 row(const glm::mat4& m, int i) {
  return {m[0][i], m[1][i], m[2][i], m[3][i]};
}

glm::vec4 normalised(glm::vec4 p) {
  const float len = glm::length(glm::vec3(p));
  if (!(len > 0.0f))
    return {0.0f, 0.0f, 0.0f, 1.0f}; // a plane at infinity (the reverse-Z far plane): always inside
  p /= len;
  p.w += kPlaneSlack;
  return p;
}

bool behindBall(glm::vec3 eye, glm::vec3 p, float r2) {
  const glm::vec3 v = p - eye;
  const float vv = glm::dot(v, v);
  const float t = vv > 0.0f ? std::clamp(-glm::dot(eye, v) / vv, 0.0f, 1.0f) : 0.0f;
  const glm::vec3 q = eye + t * v;
  return glm::dot(q, q) < r2;
}

bool inBallShadow(glm::vec3 toLight, glm::vec3 p, float r2) {
  const float a = glm::dot(p, toLight);
  return a < 0.0f && glm::dot(p, p) - a * a < r2;
}

} // namespace

gpu::CullView clipRectView(const glm::mat4& viewProj, glm::vec4 rect, bool nearPlane, glm::vec3 eye,
                           gpu::CullMode mode) {
  const glm::vec4 r0 = row(viewProj, 0), r1 = row(viewProj, 1), r2 = row(viewProj, 2), r3 = row(viewProj, 3);
  gpu::CullView v{};
  v.planes[0] = normalised(r0 - rect.x * r3);
  v.planes[1] = normalised(rect.z * r3 - r0);
  v.planes[2] = normalised(r1 - rect.y * r3);
  v.planes[3] = normalised(rect.w * r3 - r1);
  v.planes[4] = nearPlane ? normalised(r3 - r2) : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  v.planes[5] = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  v.eye = glm::vec4(eye, static_cast<float>(mode));
  return v;
}

float nearestAirSample(const PlanetDensity& density, const DirtyBox& box) {
  const int n = density.size();
  const glm::ivec3 lo = glm::clamp(box.min, glm::ivec3(0), glm::ivec3(n));
  const glm::ivec3 hi = glm::clamp(box.max, glm::ivec3(0), glm::ivec3(n));
  float best2 = std::numeric_limits<float>::infinity();
  if (glm::any(glm::lessThanEqual(hi, lo)))
    return best2;
  const float cell = density.cellSize();
  const float o = density.origin().x; // the volume is a cube: the same origin on every axis
  // The sample of the box's x-range nearest x = 0; walking away from it on either side, |x| only grows,
  // so each row stops at its first air sample per side, and rows already farther than the best skip.
  const int mid = std::clamp(static_cast<int>(std::lround(-o / cell)), lo.x, hi.x - 1);
  for (int z = lo.z; z < hi.z; ++z) {
    const float wz = o + static_cast<float>(z) * cell;
    for (int y = lo.y; y < hi.y; ++y) {
      const float wy = o + static_cast<float>(y) * cell;
      const float yz2 = wy * wy + wz * wz;
      if (yz2 >= best2)
        continue;
      for (int dir : {-1, 1}) {
        for (int x = dir < 0 ? mid : mid + 1; x >= lo.x && x < hi.x; x += dir) {
          if (density.at(x, y, z) >= 0.0f) {
            const float wx = o + static_cast<float>(x) * cell;
            best2 = std::min(best2, yz2 + wx * wx);
            break;
          }
        }
      }
    }
  }
  return std::sqrt(best2);
}

float occluderRadius(float nearestAir, float cellSize) {
  if (!std::isfinite(nearestAir))
    return 0.0f; // no air sample at all: nothing sensible to cull against
  // A cell touching the ball has a corner within sqrt(3) cells of any of its points.
  return std::max(0.0f, nearestAir - std::sqrt(3.0f) * cellSize - kOccluderMargin);
}

bool eyeInAir(const DensityGrid& grid, glm::vec3 eye) {
  const glm::ivec3 c(glm::floor((eye - grid.origin) / grid.cellSize));
  const int cells = grid.n - 1;
  if (glm::any(glm::lessThan(c, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(c, glm::ivec3(cells))))
    return true;
  const std::size_t n = static_cast<std::size_t>(grid.n);
  for (int k = 0; k < 8; ++k) {
    const glm::ivec3 i = c + glm::ivec3(k & 1, (k >> 1) & 1, k >> 2);
    const std::size_t at = static_cast<std::size_t>(i.x) +
                           n * (static_cast<std::size_t>(i.y) + n * static_cast<std::size_t>(i.z));
    if (grid.data[at] < 0.0f)
      return false;
  }
  return true;
}

bool cullKeeps(const gpu::CullParams& params, int view, const gpu::ChunkDraw& draw, const DensityGrid& grid,
               float bias) {
  if (draw.command.count == 0 || draw.command.instanceCount == 0)
    return false; // nothing to draw either way: the copy keeps the zero
  const gpu::CullView& v = params.views[view];
  const glm::vec3 origin(params.originCell), cell(params.originCell.w);
  const glm::vec3 lo = origin + glm::vec3(glm::ivec3(draw.cellsLo)) * cell;
  const glm::vec3 hi = origin + glm::vec3(glm::ivec3(draw.cellsHi)) * cell;
  for (const glm::vec4& pl : v.planes) {
    const glm::vec3 far(pl.x >= 0.0f ? hi.x : lo.x, pl.y >= 0.0f ? hi.y : lo.y, pl.z >= 0.0f ? hi.z : lo.z);
    if (glm::dot(glm::vec3(pl), far) + pl.w + bias < 0.0f)
      return false;
  }
  const int mode = static_cast<int>(v.eye.w);
  const float r = params.occluder.x - bias;
  if (params.occluder.x <= 0.0f || r <= 0.0f || mode == gpu::kCullPlanesOnly)
    return true;
  const glm::vec3 eye(v.eye);
  if (mode == gpu::kCullEyePoint && !eyeInAir(grid, eye))
    return true;
  const float r2 = r * r;
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 p((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z);
    const bool hidden = mode == gpu::kCullEyePoint ? behindBall(eye, p, r2) : inBallShadow(eye, p, r2);
    if (!hidden)
      return true;
  }
  return false;
}

std::vector<gpu::DrawArraysIndirectCommand> cullReference(const gpu::CullParams& params,
                                                          const std::vector<gpu::ChunkDraw>& draws,
                                                          const DensityGrid& grid, float bias) {
  const std::size_t chunks = params.counts.x;
  std::vector<gpu::DrawArraysIndirectCommand> out(chunks * params.counts.y);
  for (std::size_t v = 0; v < params.counts.y; ++v)
    for (std::size_t c = 0; c < chunks && c < draws.size(); ++c) {
      gpu::DrawArraysIndirectCommand cmd = draws[c].command;
      if (cmd.count > 0 && cmd.instanceCount > 0 &&
          !cullKeeps(params, static_cast<int>(v), draws[c], grid, bias))
        cmd.instanceCount = 0;
      out[v * chunks + c] = cmd;
    }
  return out;
}

} // namespace terranaut::planet
