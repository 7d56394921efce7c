// OrbitCamera: third-person orbit in the astronaut's local tangent frame (spec §4). Its forward
// reference is a tangent vector parallel-transported with the player. Beyond the spec (issue 16): the
// view looks past the right shoulder, the arm is sphere-cast against the terrain (snaps in, eases
// out), it never comes closer than kCamHelmetMinDistance to the helmet (a blocked arm swings up over
// the head, or round it, instead; where nothing fits round the head, e.g. ground raised over it, the
// pivot rises out of the ground), its end point never lies in terrain, and the pivot's height is
// smoothed so rough ground does not shake the view.
#pragma once

#include "planet/planet_density.h"

#include <glm/glm.hpp>

namespace terranaut::game {

inline constexpr float kCamMinDistance = 2.5f;
inline constexpr float kCamMaxDistance = 14.0f;
inline constexpr float kCamDefaultDistance = 7.0f;
inline constexpr float kCamPitchMin = -0.35f; // rad below the horizontal (camera under the head)
inline constexpr float kCamPitchMax = 1.2f;   // rad above the horizontal (looking down)
inline constexpr float kCamDefaultPitch =
    0.5f; // on a radius-20 sphere the crosshair meets the ground ~3 units ahead
inline constexpr float kMouseSensitivity = 0.0025f;  // rad per pixel
inline constexpr float kWheelStep = 0.8f;            // units per wheel notch
inline constexpr float kLookHeight = 1.5f;           // the camera looks at pos + up * kLookHeight
inline constexpr float kCamCollisionMargin = 0.3f;   // stop this far in front of the terrain hit
inline constexpr float kCamProbeRadius = 0.25f;      // the arm is cast as a sphere of this radius
inline constexpr float kCamHelmetMinDistance = 1.5f; // never closer to the head than this
inline constexpr float kCamShoulder = 0.6f;          // the view looks past the right shoulder
inline constexpr float kCamLiftStep = 0.1f;          // rad: a blocked arm swings up in these steps...
inline constexpr float kCamLiftMax = 1.5f;           // ...up to this pitch (almost over the head)
inline constexpr float kCamLiftReturnRate = 2.5f;    // 1/s, the swing eases back down once clear
inline constexpr float kCamPivotRate = 12.0f;        // 1/s, the pivot height follows the foot
inline constexpr float kCamPivotLag = 0.6f;          // units: the smoothed height never lags more
inline constexpr float kCamAirDensity = 0.05f;       // the camera's end point stays above this density
inline constexpr float kCamPivotRiseStep = 0.4f;     // a pivot with no arm that fits rises in these steps...
inline constexpr int kCamPivotRiseSteps = 8;         // ...up to this many above the head
inline constexpr float kCamReturnRate = 4.0f;        // 1/s, exponential ease back out
inline constexpr float kCamFovY = 1.04719755f;       // 60 degrees
inline constexpr float kCamNear = 0.1f;
inline constexpr float kCamFar = 500.0f;

class OrbitCamera {
public:
  // Yaw 0 looks along forwardTangent (projected onto the tangent plane at up).
  void reset(glm::vec3 up, glm::vec3 forwardTangent);
  // Mouse right turns the view right, mouse down (GLFW +y) raises the camera to look further down.
  void look(glm::vec2 mouseDeltaPixels);
  void zoom(float wheelSteps); // positive = scroll up = closer
  void setYawPitch(float yaw, float pitch);
  void setDistance(float d);

  // Horizontal view frame at up, what WASD moves along (use before the controller steps).
  glm::vec3 moveForward(glm::vec3 up) const;
  glm::vec3 moveRight(glm::vec3 up) const;

  // Transports the forward reference to the astronaut's new up, places the camera behind the head
  // and resolves terrain occlusion. Call once per step after the controller.
  void update(const planet::PlanetDensity& density, glm::vec3 footPosition, glm::vec3 up, float dt);

  glm::vec3 position() const { return position_; }
  glm::vec3 forward() const { return forward_; }
  glm::vec3 right() const { return right_; }
  glm::vec3 up() const { return up_; }
  glm::vec3 target() const { return target_; }       // the pivot: foot + up * kLookHeight (height smoothed)
  glm::vec3 reference() const { return reference_; } // the transported tangent yaw is measured from
  float yaw() const { return yaw_; }
  float pitch() const { return pitch_; }
  float distance() const { return distance_; }             // the zoom the player asked for
  float actualDistance() const { return actualDistance_; } // arm length after the terrain pull-in
  glm::vec3 helmet() const { return helmet_; }             // foot + up * kLookHeight, not smoothed
  float headDistance() const { return glm::length(position_ - helmet_); } // includes the shoulder offset
  float lift() const { return lift_; }   // extra pitch a blocked arm swung up by
  float swing() const { return swing_; } // yaw it swung round the head by
  bool occluded() const { return occluded_; }
  float astronautFade() const; // 0 drawn .. 1 invisible, from headDistance() (framing.h)

  glm::mat4 view() const;                   // built from the (right, up, forward) basis, no world-up lookAt
  glm::mat4 projection(float aspect) const; // 60 deg, [0.1, 500], depth [0, 1]

private:
  // Clear length of the arm from `from` along `dir` (up to maxLen), cast as a kCamProbeRadius sphere.
  float castArm(const planet::PlanetDensity& density, glm::vec3 from, glm::vec3 dir, glm::vec3 side,
                float maxLen) const;
  // castArm up to distance_, also stopped by the camera ceiling.
  float armClear(const planet::PlanetDensity& density, glm::vec3 from, glm::vec3 dir, glm::vec3 side) const;
  glm::vec3 armDirection(glm::vec3 h, glm::vec3 up, float pitch) const;
  struct ArmChoice {
    bool found = false; // clear for the minimum arm and far enough from the helmet
    float lift = 0.0f, swing = 0.0f, clear = -1.0f;
  };
  ArmChoice searchArm(const planet::PlanetDensity& density, glm::vec3 from, glm::vec3 h, glm::vec3 up,
                      float minArm) const;

  glm::vec3 reference_{0.0f, 1.0f, 0.0f}; // transported tangent; yaw is measured from it
  float yaw_ = 0.0f;
  float pitch_ = kCamDefaultPitch;
  float distance_ = kCamDefaultDistance;
  float actualDistance_ = kCamDefaultDistance;
  float lift_ = 0.0f;
  float swing_ = 0.0f;        // yaw the arm swung round the head by (a wall right behind it)
  float pivotHeight_ = -1.0f; // smoothed |foot|; < 0 = snap on the next update
  bool occluded_ = false;
  glm::vec3 position_{0.0f};
  glm::vec3 forward_{0.0f, 0.0f, -1.0f};
  glm::vec3 right_{1.0f, 0.0f, 0.0f};
  glm::vec3 up_{0.0f, 1.0f, 0.0f};
  glm::vec3 target_{0.0f};
  glm::vec3 helmet_{0.0f};
};

} // namespace terranaut::game
