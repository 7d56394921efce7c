// Planet-gravity controller: great-circle walk over both poles, overhang headroom, jump, spawn.
#include "game/game_state.h"
#include "game/planet_controller.h"
#include "game_test_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace terranaut::game {
namespace {

using namespace testutil;
using planet::kPlanetRadius;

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

TEST(PlanetController, GreatCircleWalkOverBothPolesIsSeamless) {
  Simulation sim = simOn(sphereDensity(), {0, 0, 1}, {0, 1, 0});
  const int steps =
      static_cast<int>(std::ceil(2.0 * 3.14159265 * kPlanetRadius / (kWalkSpeed * kFixedDt))) + 100;
  glm::vec3 prevUp = sim.controller().state().up;
  glm::vec3 prevHeading = sim.controller().state().heading;
  glm::vec3 prevCam = sim.camera().forward();
  float maxY = -1.0f, minY = 1.0f, minUpDot = 1.0f, minHeadingDot = 1.0f, minCamDot = 1.0f,
        maxGroundErr = 0.0f;
  double travelled = 0.0;
  for (int i = 0; i < steps; ++i) {
    Frame f;
    f.hold(GLFW_KEY_W);
    sim.step(f.state);
    const ControllerState& s = sim.controller().state();
    ASSERT_TRUE(s.grounded) << "step " << i;
    minUpDot = std::min(minUpDot, glm::dot(prevUp, s.up));
    minHeadingDot = std::min(minHeadingDot, glm::dot(prevHeading, s.heading));
    minCamDot = std::min(minCamDot, glm::dot(prevCam, sim.camera().forward()));
    maxGroundErr = std::max(maxGroundErr, std::fabs(glm::length(s.position) - kPlanetRadius));
    EXPECT_LT(std::fabs(s.position.x), 0.5f) << "left the great circle at step " << i;
    travelled += std::acos(std::min(1.0f, glm::dot(prevUp, s.up)));
    maxY = std::max(maxY, s.up.y);
    minY = std::min(minY, s.up.y);
    prevUp = s.up;
    prevHeading = s.heading;
    prevCam = sim.camera().forward();
  }
  EXPECT_GT(minUpDot, 0.999f);
  EXPECT_GT(minHeadingDot, 0.99f);
  EXPECT_GT(minCamDot, 0.99f); // the view stays steady across the poles
  EXPECT_LT(maxGroundErr, 0.05f);
  EXPECT_GT(maxY, 0.999f) << "never reached the north pole";
  EXPECT_LT(minY, -0.999f) << "never reached the south pole";
  EXPECT_GT(travelled, 2.0 * 3.14159265);
  // Walk speed is honoured along the surface (arc per step at radius 20).
  EXPECT_NEAR(travelled * kPlanetRadius / steps, kWalkSpeed * kFixedDt, 0.01 * kWalkSpeed * kFixedDt);
  // Orientation quaternion maps local +Y to up and +Z to heading.
  glm::quat q = sim.controller().orientation();
  EXPECT_GT(glm::dot(q * glm::vec3(0, 1, 0), sim.controller().state().up), 0.9999f);
  EXPECT_GT(glm::dot(q * glm::vec3(0, 0, 1), sim.controller().state().heading), 0.9999f);
}

TEST(PlanetController, RunIsFasterThanWalkAndGaitReportsIt) {
  Simulation sim = simOn(sphereDensity(), {0, 0, 1}, {0, 1, 0});
  Frame walk;
  walk.hold(GLFW_KEY_W);
  sim.step(walk.state);
  EXPECT_NEAR(sim.controller().gait().groundSpeed, kWalkSpeed, 1e-4f);
  EXPECT_FALSE(sim.controller().gait().running);
  Frame run;
  run.hold(GLFW_KEY_W).hold(GLFW_KEY_LEFT_SHIFT);
  float a0 = arcAngle(sim.controller().state().position);
  for (int i = 0; i < 60; ++i)
    sim.step(run.state);
  float a1 = arcAngle(sim.controller().state().position);
  EXPECT_NEAR((a1 - a0) * kPlanetRadius, kRunSpeed, 0.1f);
  EXPECT_TRUE(sim.controller().gait().running);
  EXPECT_NEAR(sim.controller().gait().groundSpeed, kRunSpeed, 1e-4f);
  sim.step(Frame{}.state);
  EXPECT_EQ(sim.controller().gait().groundSpeed, 0.0f);
}

// A 1.5 thick slab hanging over the walk path, centred 5 units north of the start (arc 3..7 on the
// ground), its bottom `clearance` above the ground.
Box overhangSlab(float clearance) {
  glm::vec3 dir(0.0f, std::sin(0.25f), std::cos(0.25f));
  return radialBox(dir, {0, 1, 0}, kPlanetRadius + clearance, kPlanetRadius + clearance + 1.5f, 2.0f, 3.0f);
}

PlanetDensity overhangDensity(float clearance) {
  PlanetDensity d(64);
  Box slab = overhangSlab(clearance);
  fillField(d, [slab](glm::vec3 p) { return std::min(sphereSdf(p), slab.sdf(p)); });
  return d;
}

TEST(PlanetController, OverhangWithClearanceIsWalkedUnder) {
  const float clearance = 2.8f;
  Simulation sim = simOn(overhangDensity(clearance), {0, 0, 1}, {0, 1, 0});
  int stepsUnder = 0;
  Frame f;
  f.hold(GLFW_KEY_W);
  for (int i = 0; i < 6 * 60; ++i) {
    sim.step(f.state);
    const ControllerState& s = sim.controller().state();
    float arc = arcAngle(s.position) * kPlanetRadius;
    ASSERT_TRUE(s.grounded) << "step " << i;
    ASSERT_LT(std::fabs(glm::length(s.position) - kPlanetRadius), 0.05f)
        << "snapped onto the slab at step " << i;
    if (arc > 5.0f - 1.8f && arc < 5.0f + 1.8f)
      ++stepsUnder;
  }
  EXPECT_GT(stepsUnder, 60);                                                     // really went under it
  EXPECT_GT(arcAngle(sim.controller().state().position) * kPlanetRadius, 10.0f); // and out the far side
}

TEST(PlanetController, TooLowOverhangBlocks) {
  // The slab's bottom is 1 unit up: the body never goes under it. Met head-on, the collide-and-slide
  // walks round it (ground_motion.h), so the astronaut passes beside the slab, never beneath.
  Simulation sim = simOn(overhangDensity(1.0f), {0, 0, 1}, {0, 1, 0});
  Box slab = overhangSlab(1.0f);
  Frame f;
  f.hold(GLFW_KEY_W);
  bool blocked = false;
  float maxArc = 0.0f;
  for (int i = 0; i < 6 * 60; ++i) {
    sim.step(f.state);
    const ControllerState& s = sim.controller().state();
    blocked = blocked || sim.controller().blockedLastStep();
    maxArc = std::max(maxArc, arcAngle(s.position) * kPlanetRadius);
    // The head stays out of the slab (beyond the trilinear blur of one cell).
    ASSERT_GT(slab.sdf(s.position + s.up * kHeadHeight), -0.25f) << "step " << i;
    // Never under it: within the slab's footprint the foot must be outside its sides.
    const float arc = arcAngle(s.position) * kPlanetRadius;
    if (arc > 3.2f && arc < 6.8f) {
      // (the slab side is blurred over one density cell, and the body brushes it)
      ASSERT_GT(std::fabs(s.position.x), 2.4f) << "under the slab at step " << i;
    }
    ASSERT_LT(std::fabs(glm::length(s.position) - kPlanetRadius), 0.05f);
  }
  EXPECT_TRUE(blocked);
  EXPECT_GT(maxArc, 2.5f); // it did walk up to the slab
}

TEST(PlanetController, JumpReturnsToTheGround) {
  Simulation sim = simOn(sphereDensity(), {0.3f, -0.2f, 1.0f}, {0, 1, 0});
  const float r0 = glm::length(sim.controller().state().position);
  Frame jump;
  jump.press(GLFW_KEY_SPACE);
  sim.step(jump.state);
  EXPECT_FALSE(sim.controller().state().grounded);
  EXPECT_TRUE(sim.controller().gait().jumping);
  float apex = 0.0f;
  int landedAt = -1;
  for (int i = 0; i < 120 && landedAt < 0; ++i) {
    sim.step(Frame{}.state);
    apex = std::max(apex, glm::length(sim.controller().state().position) - r0);
    if (sim.controller().state().grounded)
      landedAt = i;
  }
  ASSERT_GE(landedAt, 0) << "never landed";
  // Ballistic flight 2 v / g = 0.7 s = 42 steps, apex v^2 / 2g = 1.225.
  EXPECT_LE(landedAt, 50);
  EXPECT_GE(landedAt, 35);
  EXPECT_NEAR(apex, kJumpSpeed * kJumpSpeed / (2.0f * kGravity), 0.15f);
  EXPECT_NEAR(glm::length(sim.controller().state().position), r0, 0.05f);
  EXPECT_FALSE(sim.controller().gait().jumping);
}

TEST(PlanetController, SpawnPicksTallestSunwardDryLandUnderTheAltitudeCap) {
  const glm::vec3 ref = kSpawnSunReference;
  const glm::vec3 axis = glm::normalize(glm::cross(ref, glm::vec3(0, 1, 0)));
  const glm::vec3 hillDir = glm::normalize(rotateAbout(ref, axis, 0.3f));
  const glm::vec3 islandDir = glm::normalize(rotateAbout(ref, axis, -0.5f));
  const glm::vec3 peakDir = glm::normalize(rotateAbout(ref, axis, 0.9f));
  const glm::vec3 darkDir = -ref;
  Box island = radialBox(islandDir, axis, 27.0f, 29.0f, 4.0f, 4.0f);
  PlanetDensity d(64);
  fillField(d, [&](glm::vec3 p) {
    float f = sphereSdf(p);
    f = std::min(f,
                 glm::length(p - hillDir * (kPlanetRadius - 10.0f)) - 12.0f); // sunward hill, broad top at 22
    f = std::min(f, glm::length(p - peakDir * kPlanetRadius) - 6.0f);         // sunward peak above the cap
    f = std::min(f, glm::length(p - darkDir * kPlanetRadius) - 6.0f);         // taller hill on the dark side
    return std::min(f, island.sdf(p));
  });
  // The decoys are really seen by the scan, so rejecting them is what this test checks.
  bool sawIsland = false, sawDarkHill = false, sawPeak = false;
  for (int i = 0; i < kSpawnDirections; ++i) {
    glm::vec3 dir = fibonacciDirection(i, kSpawnDirections);
    auto hit = d.raycast(dir * 60.0f, -dir, 60.0f);
    if (!hit)
      continue;
    float r = glm::length(hit->position);
    if (r > 26.5f && glm::dot(dir, islandDir) > 0.9f)
      sawIsland = true;
    if (r > 24.5f && glm::dot(dir, darkDir) > 0.9f)
      sawDarkHill = true;
    if (r > 24.5f && glm::dot(dir, peakDir) > 0.9f && glm::dot(dir, ref) > 0.0f)
      sawPeak = true;
  }
  ASSERT_TRUE(sawIsland);
  ASSERT_TRUE(sawDarkHill);
  ASSERT_TRUE(sawPeak);

  SpawnPoint sp = findSpawn(d);
  ASSERT_TRUE(sp.found);
  EXPECT_GT(glm::dot(sp.up, ref), 0.0f);
  EXPECT_GT(glm::dot(sp.up, hillDir), std::cos(0.2f)); // on the sunward hill, not the peak
  EXPECT_GT(glm::length(sp.position), kPlanetRadius + 1.0f);
  EXPECT_LE(glm::length(sp.position), kPlanetRadius + kSpawnMaxAltitude);
  EXPECT_FALSE(d.raycast(sp.position + sp.up * 0.25f, sp.up, 60.0f).has_value()) << "sky not open";
}

} // namespace
} // namespace terranaut::game
