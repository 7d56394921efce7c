// Player-pinned sun (spec §8): the sun sits 0.45 rad off the astronaut's local zenith, its azimuth
// taken from world X (not the heading, so turning in place never moves it), plus the IBL re-bake gate.
#pragma once

#include <glm/glm.hpp>

namespace terranaut::game {

inline constexpr float kSunTilt = 0.8f;            // rad off the local zenith (issue 16: was 0.45)
inline constexpr float kTangentDegenerate = 1e-3f; // |worldX projected| below this: use world Z
inline constexpr float kIblBakeAngle = 0.02f;      // rad the toward-sun may move before a re-bake

// Unit vector from the ground toward the sun for a unit local up.
glm::vec3 towardSun(glm::vec3 up);
// The light-travel direction the lighting pass wants: -towardSun(up).
inline glm::vec3 sunLightDirection(glm::vec3 up) {
  return -towardSun(up);
}
// Angle between two unit vectors, accurate for small angles (atan2 of |a x b| and a . b).
float angleBetween(glm::vec3 a, glm::vec3 b);

// Decides when the sky panorama + IBL must be re-baked. The first call always bakes.
class IblBakeGate {
public:
  // Returns true when this frame must bake (and records it as baked).
  bool update(glm::vec3 towardSunDir);
  int bakeCount() const { return bakes_; }
  glm::vec3 lastBaked() const { return last_; }
  void reset() { bakes_ = 0; }

private:
  glm::vec3 last_{0.0f};
  int bakes_ = 0;
};

} // namespace terranaut::game
