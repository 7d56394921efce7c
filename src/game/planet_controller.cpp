// PlanetController: tangent-plane movement, radial jump/gravity and density-raycast grounding,
// plus the Fibonacci-sphere spawn search (spec §4).
#include "game/planet_controller.h"

#include "game/ground_motion.h"

#include <algorithm>
#include <cmath>

namespace terranaut::game {

using planet::PlanetDensity;

glm::vec3 transportTangent(glm::vec3 v, glm::vec3 newUp, glm::vec3 fallback) {
  glm::vec3 p = v - glm::dot(v, newUp) * newUp;
  float len = glm::length(p);
  if (len > 1e-6f)
    return p / len;
  p = fallback - glm::dot(fallback, newUp) * newUp;
  len = glm::length(p);
  if (len > 1e-6f)
    return p / len;
  // Both inputs are parallel to up: any perpendicular keeps the frame valid (never hit in play).
  glm::vec3 axis = std::fabs(newUp.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(newUp, axis));
}

glm::vec3 rotateAbout(glm::vec3 v, glm::vec3 axis, float angle) {
  float c = std::cos(angle);
  float s = std::sin(angle);
  return v * c + glm::cross(axis, v) * s + axis * (glm::dot(axis, v) * (1.0f - c));
}

glm::quat quatFromBasis(glm::vec3 x, glm::vec3 y, glm::vec3 z) {
  return glm::normalize(glm::quat_cast(glm::mat3(x, y, z)));
}

glm::vec3 fibonacciDirection(int i, int count) {
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  double y = 1.0 - (static_cast<double>(i) + 0.5) * 2.0 / static_cast<double>(count);
  double r = std::sqrt(std::max(0.0, 1.0 - y * y));
  double phi = golden * static_cast<double>(i);
  return glm::normalize(glm::vec3(static_cast<float>(std::cos(phi) * r), static_cast<float>(y),
                                  static_cast<float>(std::sin(phi) * r)));
}

namespace {

// Far enough outside the cube that every ray toward the origin starts in air.
constexpr float kOutsideRadius = planet::kVolumeHalfExtent * 1.7320508f + 1.0f;

// Solid from just below the ground down to half the planet radius: the ground belongs to the planet
// body, not to a floating island hanging over air.
bool solidColumnBelow(const PlanetDensity& density, glm::vec3 ground, glm::vec3 dir) {
  float step = density.cellSize() * 0.5f;
  float depth = glm::length(ground) - 0.5f * planet::kPlanetRadius;
  for (float t = step; t < depth; t += step) {
    if (density.sampleDensity(ground - dir * t) > 0.0f)
      return false;
  }
  return true;
}

} // namespace

SpawnPoint findSpawn(const PlanetDensity& density, glm::vec3 sunReference) {
  // Preference order: sunward dry land that is low enough and flat enough (the first view then shows
  // ground, horizon and sky under the clouds, and the crosshair meets the ground), then any sunward
  // dry land (the original rule), then the tallest point of any kind.
  SpawnPoint best, dry, fallback;
  float bestR = -1.0f, dryR = -1.0f, fallbackR = -1.0f;
  glm::vec3 ref = glm::normalize(sunReference);
  const float maxR = planet::kPlanetRadius + kSpawnMaxAltitude;
  const float minCos = std::cos(kSpawnMaxSlopeDeg * 0.0174532925f);
  for (int i = 0; i < kSpawnDirections; ++i) {
    glm::vec3 d = fibonacciDirection(i, kSpawnDirections);
    auto hit = density.raycast(d * kOutsideRadius, -d, kOutsideRadius);
    if (!hit)
      continue;
    glm::vec3 g = hit->position;
    float r = glm::length(g);
    if (r > fallbackR) {
      fallbackR = r;
      fallback = {g, d, true};
    }
    if (glm::dot(d, ref) <= 0.0f)
      continue;
    // Open sky: the ray from just above the ground up to the volume edge hits nothing.
    if (density.raycast(g + d * 0.25f, d, kOutsideRadius))
      continue;
    if (!solidColumnBelow(density, g, d))
      continue;
    if (r > dryR) {
      dryR = r;
      dry = {g, d, true};
    }
    if (r <= maxR && glm::dot(hit->normal, d) >= minCos && r > bestR) {
      bestR = r;
      best = {g, d, true};
    }
  }
  return best.found ? best : dry.found ? dry : fallback;
}

void PlanetController::placeAt(const PlanetDensity& density, glm::vec3 dir, glm::vec3 headingHint) {
  glm::vec3 d = glm::normalize(dir);
  auto hit = density.raycast(d * kOutsideRadius, -d, kOutsideRadius);
  state_ = ControllerState{};
  state_.position = hit ? hit->position : d * planet::kPlanetRadius;
  state_.up = glm::normalize(state_.position);
  state_.heading = transportTangent(headingHint, state_.up, glm::vec3(0, 1, 0));
  state_.grounded = true;
  groundNormal_ = hit ? hit->normal : state_.up;
  gait_ = Gait{};
  blocked_ = false;
  slideMemory_ = {};
}

bool PlanetController::headroomAt(const PlanetDensity& density, glm::vec3 foot) const {
  glm::vec3 up = glm::normalize(foot);
  return density.sampleDensity(foot + up * kHeadHeight) > 0.0f;
}

void PlanetController::step(const PlanetDensity& density, const MoveInput& in, glm::vec3 camForward,
                            glm::vec3 camRight, float dt) {
  ControllerState& s = state_;
  const glm::vec3 oldPos = s.position;
  s.up = glm::normalize(s.position);
  blocked_ = false;

  // Buried by an edit (head clearly inside solid): rise out instead of raycasting from inside the
  // terrain. A head just touching a ceiling (the gap fits the body exactly) is not buried.
  if (density.sampleDensity(s.position + s.up * kHeadHeight) < -kBuriedDepth) {
    s.position += s.up * 0.5f;
    s.up = glm::normalize(s.position);
    s.heading = transportTangent(s.heading, s.up, camForward);
    s.velocity = (s.position - oldPos) / dt;
    s.radialSpeed = 0.0f;
    s.slideSpeed = 0.0f;
    s.grounded = true;
    gait_ = Gait{true, false, 0.0f, false};
    return;
  }

  // An edit grew round the legs (the head is free): stand on top of the new material, else every
  // move would start inside it and be blocked.
  if (s.grounded && density.sampleDensity(s.position + s.up * (kStepHeight + 0.05f)) < 0.0f) {
    auto hit = density.raycast(s.position + s.up * kBodyTop, -s.up, kBodyTop);
    if (hit && headroomAt(density, hit->position)) {
      s.position = hit->position;
      groundNormal_ = hit->normal;
      s.up = glm::normalize(s.position);
    }
  }

  // Camera-relative intent in the tangent plane.
  glm::vec3 move = camForward * in.forward + camRight * in.strafe;
  move -= glm::dot(move, s.up) * s.up;
  float amount = glm::length(move);
  if (amount > 1.0f) {
    move /= amount;
    amount = 1.0f;
  }
  const bool moving = amount > 1e-4f;
  const float speed = in.run ? kRunSpeed : kWalkSpeed;
  glm::vec3 delta = moving ? move * (speed * dt) : glm::vec3(0.0f);

  // Standing on ground steeper than the slide limit: gravity's tangent part pulls the body downhill.
  if (s.grounded) {
    const float slope = slopeDegrees(groundNormal_, s.up);
    const bool sliding = s.slideSpeed > 0.0f ? slope > kSlideStopDeg : slope > kSlideStartDeg;
    glm::vec3 downhill = groundNormal_ - glm::dot(groundNormal_, s.up) * s.up;
    if (sliding && glm::length(downhill) > 1e-6f) {
      s.slideSpeed = std::min(s.slideSpeed + kGravity * std::sin(slope * 0.0174532925f) * dt, kMaxSlideSpeed);
      delta += glm::normalize(downhill) * (s.slideSpeed * dt);
    } else {
      s.slideSpeed = 0.0f;
    }
  }

  const SlideResult slid = collideAndSlide(density, s.position, delta, s.grounded, slideMemory_);
  blocked_ = slid.blocked;
  const float groundSpeed = moving ? std::min(slid.tangentDistance / dt, speed * amount) : 0.0f;
  s.position = slid.foot;
  if (s.grounded) {
    if (slid.onGround) {
      if (glm::length(slid.groundNormal) > 1e-6f)
        groundNormal_ = slid.groundNormal;
    } else {
      s.grounded = false; // walked off a ledge: fall from rest
      s.radialSpeed = 0.0f;
      s.slideSpeed = 0.0f;
    }
  }
  s.up = glm::normalize(s.position);
  s.heading = transportTangent(s.heading, s.up, camForward);
  if (moving) {
    glm::vec3 target = transportTangent(move, s.up, s.heading);
    float angle = std::atan2(glm::dot(glm::cross(s.heading, target), s.up), glm::dot(s.heading, target));
    float maxTurn = kTurnRate * dt;
    angle = std::clamp(angle, -maxTurn, maxTurn);
    s.heading = transportTangent(rotateAbout(s.heading, s.up, angle), s.up, target);
  }

  if (in.jump && s.grounded) {
    s.grounded = false;
    s.radialSpeed = kJumpSpeed;
    s.slideSpeed = 0.0f;
  }
  if (!s.grounded) {
    s.radialSpeed -= kGravity * dt;
    const glm::vec3 head = s.position + s.up * kHeadHeight;
    glm::vec3 cand = s.position + s.up * (s.radialSpeed * dt);
    if (s.radialSpeed > 0.0f && !headroomAt(density, cand)) {
      s.radialSpeed = 0.0f; // head bumped a ceiling: start falling from here
    } else if (s.radialSpeed > 0.0f) {
      s.position = cand;
    } else {
      // Landed once the foot reaches the live ground. The probe starts at this step's head, which is in
      // air, so it never starts inside an overhang and snaps the body into it.
      const float fall = -s.radialSpeed * dt;
      auto hit = density.sampleDensity(head) > 0.0f ? density.raycast(head, -s.up, kHeadHeight + fall)
                                                    : std::nullopt;
      if (hit) {
        s.position = hit->position;
        groundNormal_ = hit->normal;
        s.radialSpeed = 0.0f;
        s.grounded = true;
      } else {
        s.position = cand;
      }
    }
  }

  s.up = glm::normalize(s.position);
  s.heading = transportTangent(s.heading, s.up, camForward);
  s.velocity = (s.position - oldPos) / dt;
  gait_.grounded = s.grounded;
  gait_.jumping = !s.grounded;
  gait_.groundSpeed = groundSpeed;
  gait_.running = in.run && groundSpeed > 0.0f;
}

glm::quat PlanetController::orientation() const {
  return quatFromBasis(glm::cross(state_.up, state_.heading), state_.up, state_.heading);
}

} // namespace terranaut::game
