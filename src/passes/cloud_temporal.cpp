// CPU mirror of glsl/clouds/temporal.glsl's reprojection maths and the march order (cloud_temporal.h).
#include "passes/cloud_temporal.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace terranaut::passes {

glm::ivec2 cloudMarchPhase(std::uint64_t frame) {
  static constexpr std::array<glm::ivec2, 4> kOrder{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}};
  return kOrder[frame % kOrder.size()];
}

glm::vec3 cloudTexelRay(glm::ivec2 o, int stride, glm::ivec2 fullSize, const glm::mat4& invViewProj,
                        glm::vec3 cameraPos) {
  const glm::ivec2 full = glm::min(o * stride, fullSize - 1);
  const glm::vec2 ndc = (glm::vec2(full) + 0.5f) / glm::vec2(fullSize) * 2.0f - 1.0f;
  const glm::vec4 nearP = invViewProj * glm::vec4(ndc, 1.0f, 1.0f); // reverse-Z: 1 = near plane
  return glm::normalize(glm::vec3(nearP) / nearP.w - cameraPos);
}

glm::vec2 previousOverlayCoord(glm::vec3 p, const glm::mat4& prevViewProj, glm::vec2 prevJitter,
                               glm::ivec2 fullSize, int stride) {
  const glm::vec4 clip = prevViewProj * glm::vec4(p, 1.0f);
  if (clip.w <= 1e-6f)
    return glm::vec2(-1e9f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w + prevJitter;
  const glm::vec2 pix = (ndc * 0.5f + 0.5f) * glm::vec2(fullSize) - 0.5f;
  return pix / static_cast<float>(stride);
}

bool cloudSameSurface(float a, float b) {
  return std::abs(a - b) <= 0.1f * std::max(a, b);
}

} // namespace terranaut::passes
