// PlanetController: third-person planet-gravity controller (spec §4). Gravity points at the world
// origin, facing is a parallel-transported tangent vector, moves collide-and-slide (ground_motion.h).
#pragma once

#include "game/ground_motion.h"
#include "planet/planet_density.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace terranaut::game {

inline constexpr float kFixedDt = 1.0f / 60.0f;
inline constexpr float kHeadHeight = 1.6f; // grounding probe origin and headroom sample, above the foot
// Ground speeds (u/s) for a 1.8-unit astronaut; the clips play at speed / clip speed so feet do not slide.
inline constexpr float kWalkSpeed = 1.8f;     // u/s
inline constexpr float kRunSpeed = 4.0f;      // u/s
inline constexpr float kGravity = 20.0f;      // u/s^2, radial
inline constexpr float kJumpSpeed = 7.0f;     // u/s, radial launch
inline constexpr float kTurnRate = 6.0f;      // rad/s: the body turns toward the move direction this fast
inline constexpr float kBuriedDepth = 0.1f;   // density at the head below which an edit buried us
inline constexpr float kMaxSlideSpeed = 6.0f; // u/s, cap of the slide down too-steep ground
inline constexpr int kSpawnDirections = 240;
// Spawn ground at most this far above kPlanetRadius: the camera (about 5.5 above the ground at the
// default zoom and pitch, with the shoulder offset) then stays over a unit under the cloud base
// (passes::CloudSettings baseAltitude 9.5; tools/playtest checks it per seed), so the first view is
// not a wall of cloud.
inline constexpr float kSpawnMaxAltitude = 2.5f;
inline constexpr float kSpawnMaxSlopeDeg = 20.0f; // flat enough that the crosshair meets the ground

// Reference for "sunward" at spawn. The live sun is pinned to the player (always overhead), so the
// spawn uses this fixed direction instead: world +X tilted up and back a little, so the day side is
// not centred on the degenerate spot of the sun's tangent reference (world +X, see sun.h).
inline const glm::vec3 kSpawnSunReference = glm::normalize(glm::vec3(1.0f, 0.35f, 0.25f));

// What the animation state machine needs from the controller.
struct Gait {
  bool grounded = true;
  bool jumping = false;     // airborne (launched or falling)
  float groundSpeed = 0.0f; // tangent speed actually achieved this step, u/s
  bool running = false;     // Shift held while moving
};

struct ControllerState {
  glm::vec3 position{0.0f, 0.0f, planet::kPlanetRadius}; // the foot
  glm::vec3 up{0.0f, 0.0f, 1.0f};                        // normalize(position)
  glm::vec3 heading{0.0f, 1.0f, 0.0f};                   // unit tangent, the body's facing
  glm::vec3 velocity{0.0f};                              // tangent move + radial, u/s
  float radialSpeed = 0.0f;                              // along up, while airborne
  float slideSpeed = 0.0f;                               // downhill, while standing on too steep ground
  bool grounded = true;
};

// Per-step intent, already resolved from keys: forward/strafe in [-1, 1].
struct MoveInput {
  float forward = 0.0f;
  float strafe = 0.0f; // +1 = right
  bool run = false;
  bool jump = false; // edge: pressed this step
};

// Re-projects a tangent vector onto the plane orthogonal to newUp and renormalises it; uses fallback
// (also projected) if v collapses, and any perpendicular as a last resort. Never returns NaN.
glm::vec3 transportTangent(glm::vec3 v, glm::vec3 newUp, glm::vec3 fallback);
// Rotates v about the unit axis by angle (Rodrigues).
glm::vec3 rotateAbout(glm::vec3 v, glm::vec3 axis, float angle);
// Standard rotation-matrix-to-quaternion of the basis with columns (x, y, z).
glm::quat quatFromBasis(glm::vec3 x, glm::vec3 y, glm::vec3 z);

struct SpawnPoint {
  glm::vec3 position{0.0f};
  glm::vec3 up{0.0f, 0.0f, 1.0f};
  bool found = false;
};

// Scans kSpawnDirections Fibonacci-sphere directions, raycasts each from outside the volume down to
// the ground, keeps dry land (open sky above the hit and a solid column beneath it down to the core,
// so neither under nor on top of a floating island) with dot(up, sunReference) > 0, and returns the
// tallest of those no higher than kSpawnMaxAltitude and no steeper than kSpawnMaxSlopeDeg (issue 16:
// the tallest peak put the camera in the clouds). Falls back to the tallest sunward dry land, then
// to the tallest point of any kind.
SpawnPoint findSpawn(const planet::PlanetDensity& density, glm::vec3 sunReference = kSpawnSunReference);
// i-th of count points of the Fibonacci sphere (unit vectors), deterministic.
glm::vec3 fibonacciDirection(int i, int count);

class PlanetController {
public:
  // Places the foot on the ground below the direction dir (raycast from outside), heading chosen as
  // the projection of headingHint onto the tangent plane.
  void placeAt(const planet::PlanetDensity& density, glm::vec3 dir, glm::vec3 headingHint);
  void setState(const ControllerState& s) { state_ = s; }

  // One fixed step. camForward/camRight are the camera's tangent vectors at the current up (the
  // movement frame); the controller moves, then the caller transports the camera to the new up.
  void step(const planet::PlanetDensity& density, const MoveInput& in, glm::vec3 camForward,
            glm::vec3 camRight, float dt);

  const ControllerState& state() const { return state_; }
  const Gait& gait() const { return gait_; }
  // Body orientation: local +Y = up, +Z = heading, +X = cross(up, heading).
  glm::quat orientation() const;
  // An obstacle removed part (or all) of the last step's move (collide-and-slide, ground_motion.h).
  bool blockedLastStep() const { return blocked_; }

private:
  bool headroomAt(const planet::PlanetDensity& density, glm::vec3 foot) const;
  ControllerState state_;
  Gait gait_;
  glm::vec3 groundNormal_{0.0f, 0.0f, 1.0f}; // density gradient at the last ground contact
  bool blocked_ = false;
  SlideMemory slideMemory_;
};

} // namespace terranaut::game
