// Ground motion: collide-and-slide of the astronaut's tangent move against the density field, with a
// step-up height and a slope limit (issue 16). Plain functions over PlanetDensity, no GL, no world up:
// every frame is built from normalize(foot), so the poles stay seamless.
#pragma once

#include "planet/planet_density.h"

#include <glm/glm.hpp>

namespace terranaut::game {

inline constexpr float kStepHeight = 0.5f;       // ledges up to this are walked up in one step
inline constexpr float kMaxSlopeDeg = 50.0f;     // steeper ground is slid along, not climbed
inline constexpr float kSlideStartDeg = 56.0f;   // standing on steeper ground slides down...
inline constexpr float kSlideStopDeg = 46.0f;    // ...until it is flatter than this (hysteresis: no jitter)
inline constexpr float kBodyRadius = 0.3f;       // the body's front is sampled this far along the move
inline constexpr float kSlopeBaseline = 0.5f;    // the slope is the rise over this run ahead of the foot
inline constexpr float kSnapDownDepth = 0.75f;   // walking downhill re-grounds within this drop per step
inline constexpr float kBodyTop = 1.6f;          // head height: the highest body sample
inline constexpr float kMinSlideFraction = 0.4f; // of the intent, along an obstacle met (nearly) head-on

// What blocked a move: the obstacle's normal in the tangent plane of the foot, pointing back toward the
// mover (a wall's face, a too-steep slope's downhill, or -move for a ceiling).
struct MoveBlock {
  glm::vec3 normal{0.0f};
  bool wall = false;  // a body sample was in solid (wall, ledge above the step height, low ceiling)
  bool steep = false; // the ground ahead rises faster than the slope limit
};

struct ProbeResult {
  bool ok = false;       // the move is free
  glm::vec3 foot{0.0f};  // where the foot ends (on the ground when grounded and ground was found)
  bool onGround = false; // ground found within the snap-down depth (always false when airborne)
  glm::vec3 groundNormal{0.0f};
  MoveBlock block; // when !ok
};

// Tries one tangent displacement from foot. Grounded: the candidate keeps the current radius, the body
// (step height to head, on the axis and kBodyRadius ahead) must be air, the ground is probed from the
// head down (so overhangs we fit under stay overhead) and the rise over kSlopeBaseline ahead must stay
// under kMaxSlopeDeg. Airborne: only the body check.
ProbeResult probeMove(const planet::PlanetDensity& density, glm::vec3 foot, glm::vec3 delta, bool grounded);

struct SlideResult {
  glm::vec3 foot{0.0f};
  bool onGround = false; // grounded move ended on ground (false: walked off a ledge)
  glm::vec3 groundNormal{0.0f};
  bool blocked = false;         // some part of the move was removed by an obstacle
  float tangentDistance = 0.0f; // distance actually moved along the surface, before the ground snap
  MoveBlock lastBlock;          // the last obstacle met (when blocked)
  int blocks = 0;
};

// Which way the mover is rounding an obstacle: kept while the intent stays blocked and within ~30
// degrees of the intent it was set for, so a crease (a slide that runs into a second face) turns the
// slide round once and it then follows the obstacle that way instead of flip-flopping at the crease.
struct SlideMemory {
  bool active = false;
  glm::vec3 follow{0.0f}; // unit tangent along the obstacle
  glm::vec3 intent{0.0f}; // the move direction it was set for
  int freeSteps = 0;      // unblocked steps since the last block
};
inline constexpr int kSlideMemorySteps = 30;

// Collide-and-slide: tries delta; on a block removes the component into the obstacle and slides along
// it (at least kMinSlideFraction of the intent); if that runs into a crease, slides the other way.
SlideResult collideAndSlide(const planet::PlanetDensity& density, glm::vec3 foot, glm::vec3 delta,
                            bool grounded, SlideMemory& memory);

// Slope of the ground under the foot in degrees from its local up, from the density gradient.
float slopeDegrees(glm::vec3 groundNormal, glm::vec3 up);

} // namespace terranaut::game
