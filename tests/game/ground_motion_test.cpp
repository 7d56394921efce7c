// Collide-and-slide on known fields: sliding along an angled wall, step-up height, slope limit,
// sliding down too-steep ground, walking round a hill met head-on, the poles stay seamless.
#include "game/game_state.h"
#include "game/ground_motion.h"
#include "game/planet_controller.h"
#include "game_test_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace terranaut::game {
namespace {

using namespace testutil;
using planet::kPlanetRadius;

constexpr float kDeg = 0.0174532925f;

Simulation simOn(PlanetDensity&& d, glm::vec3 start, glm::vec3 heading) {
  SimOptions o;
  o.scriptDriven = true;
  Simulation sim(o, std::move(d));
  sim.controller().placeAt(sim.density(), start, heading);
  const ControllerState& s = sim.controller().state();
  sim.camera().reset(s.up, s.heading);
  sim.camera().update(sim.density(), s.position, s.up, 0.0f);
  return sim;
}

// A tall wall across the walk path (+Y from +Z), its face turned `angle` away from facing the walker.
PlanetDensity wallField(float angle, float arcAhead) {
  PlanetDensity d(64);
  const glm::vec3 dir =
      glm::normalize(glm::vec3(0.0f, std::sin(arcAhead / kPlanetRadius), std::cos(arcAhead / kPlanetRadius)));
  const glm::vec3 along = rotateAbout(transportTangent({0, 1, 0}, dir, {0, 1, 0}), dir, angle);
  Box wall = radialBox(dir, along, kPlanetRadius - 2.0f, kPlanetRadius + 6.0f, 1.0f, 12.0f);
  fillField(d, [wall](glm::vec3 p) { return std::min(sphereSdf(p), wall.sdf(p)); });
  return d;
}

TEST(GroundMotion, SlidesAlongAnAngledWallKeepingTheTangentialPart) {
  Simulation sim = simOn(wallField(35.0f * kDeg, 4.0f), {0, 0, 1}, {0, 1, 0});
  Frame f;
  f.hold(GLFW_KEY_W);
  int blockedSteps = 0;
  float minSpeedWhileBlocked = 1e9f;
  double blockedDistance = 0.0;
  for (int i = 0; i < 8 * 60; ++i) {
    const glm::vec3 before = sim.controller().state().position;
    sim.step(f.state);
    const ControllerState& s = sim.controller().state();
    ASSERT_GT(sim.density().sampleDensity(s.position + s.up * 1.0f), 0.0f)
        << "walked into the wall, step " << i;
    ASSERT_TRUE(s.grounded);
    if (sim.controller().blockedLastStep()) {
      ++blockedSteps;
      minSpeedWhileBlocked = std::min(minSpeedWhileBlocked, glm::length(s.position - before) / kFixedDt);
      blockedDistance += glm::length(s.position - before);
    }
  }
  EXPECT_GT(blockedSteps, 60); // it really met the wall
  // The face is 35 degrees off square: sin(35) ~ 0.57 of the walk speed survives along it on average,
  // and never less than the minimum slide.
  EXPECT_GT(blockedDistance / (blockedSteps * kFixedDt), 0.5f * kWalkSpeed);
  EXPECT_GT(minSpeedWhileBlocked, 0.95f * kMinSlideFraction * kWalkSpeed);
}

TEST(GroundMotion, HeadOnIntoAWallWalksRoundIt) {
  Simulation sim = simOn(wallField(0.0f, 3.0f), {0, 0, 1}, {0, 1, 0});
  Frame f;
  f.hold(GLFW_KEY_W);
  double stuck = 0.0;
  for (int i = 0; i < 20 * 60; ++i) {
    const glm::vec3 before = sim.controller().state().position;
    sim.step(f.state);
    if (glm::length(sim.controller().state().position - before) / kFixedDt < 0.1f * kWalkSpeed)
      stuck += kFixedDt;
  }
  EXPECT_EQ(stuck, 0.0);
  // Went past the 24-unit wide wall: beyond its end sideways or beyond it along the path.
  const glm::vec3 p = sim.controller().state().position;
  EXPECT_TRUE(std::fabs(p.x) > 12.0f || arcAngle(p) * kPlanetRadius > 4.0f) << p.x << " " << arcAngle(p);
}

// The ground rises by h (a spherical shell, so the step is h everywhere) beyond 3 units ahead.
PlanetDensity ledgeField(float h) {
  PlanetDensity d(64);
  const float a = 3.0f / kPlanetRadius;
  const glm::vec3 m(0.0f, std::cos(a), -std::sin(a)); // dot(p, m) > 0: beyond arc a along +Y
  fillField(d, [=](glm::vec3 p) {
    return std::min(sphereSdf(p), std::max(sphereSdf(p, kPlanetRadius + h), -glm::dot(p, m)));
  });
  return d;
}

float walkAndReportRadius(PlanetDensity&& d, float seconds, bool* everBlocked = nullptr) {
  Simulation sim = simOn(std::move(d), {0, 0, 1}, {0, 1, 0});
  Frame f;
  f.hold(GLFW_KEY_W);
  bool blocked = false;
  for (int i = 0; i < static_cast<int>(seconds * 60.0f); ++i) {
    sim.step(f.state);
    blocked = blocked || sim.controller().blockedLastStep();
  }
  if (everBlocked)
    *everBlocked = blocked;
  return glm::length(sim.controller().state().position);
}

TEST(GroundMotion, StepsUpLowLedgesButNotHighOnes) {
  bool blocked = true;
  const float low = walkAndReportRadius(ledgeField(0.4f), 3.0f, &blocked);
  EXPECT_NEAR(low, kPlanetRadius + 0.4f, 0.1f) << "a 0.4 ledge is stepped onto";
  EXPECT_FALSE(blocked);
  // The trilinear field (1-unit cells at grid 64) blurs a step over a cell: 1.5 reads as a wall.
  const float high = walkAndReportRadius(ledgeField(1.5f), 3.0f, &blocked);
  EXPECT_LT(high, kPlanetRadius + 0.3f) << "a 1.5 ledge is a wall";
  EXPECT_TRUE(blocked);
}

// A ramp of the given slope rising from 2 units ahead: a half-space tilted about the east axis.
PlanetDensity rampField(float slopeDeg) {
  PlanetDensity d(64);
  const glm::vec3 up(0, 0, 1), fwd(0, 1, 0);
  const glm::vec3 n = glm::normalize(up * std::cos(slopeDeg * kDeg) - fwd * std::sin(slopeDeg * kDeg));
  const glm::vec3 base = up * kPlanetRadius + fwd * 2.0f;
  fillField(d, [=](glm::vec3 p) {
    const float ramp = std::max(glm::dot(p - base, n), -(p.z - (kPlanetRadius - 3.0f)));
    return std::min(sphereSdf(p), std::max(ramp, -glm::dot(p - base, fwd) * 1.0f - 0.0f + 0.0f));
  });
  return d;
}

TEST(GroundMotion, ClimbsGentleSlopesAndSlidesAlongSteepOnes) {
  Simulation gentle = simOn(rampField(35.0f), {0, 0, 1}, {0, 1, 0});
  Simulation steep = simOn(rampField(62.0f), {0, 0, 1}, {0, 1, 0});
  Frame f;
  f.hold(GLFW_KEY_W);
  for (int i = 0; i < 4 * 60; ++i) {
    gentle.step(f.state);
    steep.step(f.state);
  }
  EXPECT_GT(glm::length(gentle.controller().state().position), kPlanetRadius + 2.0f)
      << "35 degrees is climbed";
  EXPECT_LT(glm::length(steep.controller().state().position), kPlanetRadius + 1.0f) << "62 degrees is not";
  EXPECT_TRUE(steep.controller().blockedLastStep());
}

TEST(GroundMotion, StandingOnTooSteepGroundSlidesDown) {
  Simulation sim = simOn(rampField(65.0f), {0, 0, 1}, {0, 1, 0});
  // Drop the astronaut onto the steep face, 2 units up it.
  ControllerState s = sim.controller().state();
  const glm::vec3 fwd(0, 1, 0);
  const float run = 2.0f / std::tan(65.0f * kDeg);
  s.position = glm::vec3(0.0f, 2.0f + run, kPlanetRadius + 2.0f);
  auto hit = sim.density().raycast(s.position + glm::vec3(0, 0, 1.0f), {0, 0, -1}, 3.0f);
  ASSERT_TRUE(hit.has_value());
  s.position = hit->position;
  s.up = glm::normalize(s.position);
  s.grounded = false; // lands on the face next step (ground normal from the landing)
  sim.controller().setState(s);
  const float r0 = glm::length(s.position);
  for (int i = 0; i < 3 * 60; ++i)
    sim.step(Frame{}.state);
  const ControllerState& e = sim.controller().state();
  EXPECT_LT(glm::length(e.position), r0 - 1.0f) << "slid down the face";
  EXPECT_TRUE(e.grounded);
  EXPECT_NEAR(e.slideSpeed, 0.0f, 1e-6f) << "and stopped on the flat";
  (void)fwd;
}

TEST(GroundMotion, SlopeDegrees) {
  EXPECT_NEAR(slopeDegrees({0, 0, 1}, {0, 0, 1}), 0.0f, 1e-3f);
  EXPECT_NEAR(slopeDegrees({0, 1, 1}, {0, 0, 1}), 45.0f, 1e-3f);
  EXPECT_EQ(slopeDegrees({0, 0, 0}, {0, 0, 1}), 0.0f);
}

} // namespace
} // namespace terranaut::game
