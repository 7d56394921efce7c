// Framing measures for the third-person view (issue 16): how much of the screen the astronaut covers,
// from an analytic capsule proxy ray-cast on a coarse grid (no GL, so the playtest tool and the tests
// measure it without rendering), and the fade the renderer applies when the camera is forced close.
#pragma once

#include <glm/glm.hpp>

namespace terranaut::game {

// Below kFadeStart units from the head the astronaut dithers out; at kFadeEnd it is gone.
inline constexpr float kFadeStart = 2.4f;
inline constexpr float kFadeEnd = 1.7f;

// 0 = fully drawn, 1 = invisible, for the camera's distance to the head (OrbitCamera's target).
float astronautFadeForDistance(float headDistance);

// A 1.8-unit astronaut as a capsule along up: from foot + up*(radius) to foot + up*(1.8 - radius).
struct AstronautProxy {
  glm::vec3 a{0.0f}, b{0.0f};
  float radius = 0.38f;
};
AstronautProxy astronautProxy(glm::vec3 foot, glm::vec3 up);

// Distance from `point` to the proxy's surface (negative inside): a brush of radius r centred at the
// aim hit overlaps the astronaut exactly when this is below r.
float distanceToProxy(glm::vec3 point, const AstronautProxy& proxy);

struct ViewRays {
  glm::vec3 position{0.0f}, forward{0.0f, 0.0f, -1.0f}, right{1.0f, 0.0f, 0.0f}, up{0.0f, 1.0f, 0.0f};
  float fovY = 1.04719755f;
  float aspect = 16.0f / 9.0f;
};

// Fraction of a cols x rows grid of pixel-centre rays that hit the proxy (0..1).
float screenCoverage(const ViewRays& view, const AstronautProxy& proxy, int cols = 64, int rows = 36);

} // namespace terranaut::game
