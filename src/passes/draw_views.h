// DrawViews: what a geometry drawer needs to cull its draws per view (GeometryDrawer::addCullPass):
// the G-buffer camera as drawn and each active shadow cascade's light matrix. Filled by the renderer
// each frame from the same matrices the G-buffer and shadow passes draw with.
#pragma once
#include "passes/cascades.h"

#include <glm/glm.hpp>

#include <array>

namespace terranaut::passes {

struct DrawViews {
  glm::mat4 cameraViewProj{1.0f}; // jittered, as the G-buffer draws (reverse-Z, infinite far)
  glm::vec3 cameraPosition{0.0f};
  glm::vec3 towardSun{0.0f, 1.0f, 0.0f}; // unit
  int shadowCascades = 0;                // cascades the shadow pass draws this frame
  std::array<glm::mat4, kCascadeCount> shadowViewProj{};
};

inline DrawViews makeDrawViews(const glm::mat4& cameraViewProj, glm::vec3 cameraPosition, glm::vec3 towardSun,
                               const std::array<Cascade, kCascadeCount>& cascades, int count) {
  DrawViews v{cameraViewProj, cameraPosition, glm::normalize(towardSun), count < 1 ? 1 : count, {}};
  if (v.shadowCascades > kCascadeCount)
    v.shadowCascades = kCascadeCount;
  for (int i = 0; i < kCascadeCount; ++i)
    v.shadowViewProj[static_cast<std::size_t>(i)] = cascades[static_cast<std::size_t>(i)].viewProj;
  return v;
}

} // namespace terranaut::passes
