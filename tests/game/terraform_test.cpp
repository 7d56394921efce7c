// Terraform brush: add/carve change what the aim ray sees, radius limits, button gating.
#include "game/game_state.h"
#include "game/terraform.h"
#include "game_test_util.h"

#include <gtest/gtest.h>

namespace terranaut::game {
namespace {

using namespace testutil;
using platform::MouseButton;

TEST(Brush, CarveDeepensAndAddRaisesTheAimPoint) {
  const glm::vec3 origin(0, 0, 30), dir(0, 0, -1);
  {
    PlanetDensity d = sphereDensity();
    Brush brush;
    BrushHit h0 = brush.update(d, origin, dir, false, false, kFixedDt);
    ASSERT_TRUE(h0.valid);
    EXPECT_NEAR(h0.distance, 10.0f, 0.05f);
    EXPECT_FALSE(h0.edited);
    for (int i = 0; i < 60; ++i)
      brush.update(d, origin, dir, false, true, kFixedDt);
    BrushHit h1 = brush.update(d, origin, dir, false, false, kFixedDt);
    EXPECT_GT(h1.distance, h0.distance + 1.0f); // one second of carving digs a visible hole
    EXPECT_EQ(h1.mode, BrushMode::Carve);
    EXPECT_EQ(brush.editCount(), 60);
  }
  {
    PlanetDensity d = sphereDensity();
    Brush brush;
    float d0 = brush.update(d, origin, dir, false, false, kFixedDt).distance;
    for (int i = 0; i < 60; ++i)
      brush.update(d, origin, dir, true, false, kFixedDt);
    BrushHit h1 = brush.update(d, origin, dir, false, false, kFixedDt);
    EXPECT_LT(h1.distance, d0 - 1.0f); // one second of adding raises a visible bump
    EXPECT_EQ(h1.mode, BrushMode::Add);
  }
  {
    PlanetDensity d = sphereDensity();
    Brush brush;
    BrushHit miss = brush.update(d, origin, glm::vec3(0, 0, 1), true, false, kFixedDt);
    EXPECT_FALSE(miss.valid);
    EXPECT_FALSE(miss.edited);
  }
}

TEST(Brush, RadiusRespectsLimitsThroughTheKeys) {
  SimOptions o;
  Simulation sim(o, sphereDensity());
  EXPECT_EQ(sim.brush().radius(), kBrushDefaultRadius);
  Frame grow;
  grow.press(GLFW_KEY_RIGHT_BRACKET);
  sim.step(grow.state);
  EXPECT_FLOAT_EQ(sim.brush().radius(), kBrushDefaultRadius + kBrushRadiusStep);
  for (int i = 0; i < 40; ++i) {
    sim.step(grow.state);
    ASSERT_LE(sim.brush().radius(), kBrushMaxRadius);
  }
  EXPECT_EQ(sim.brush().radius(), kBrushMaxRadius);
  Frame shrink;
  shrink.press(GLFW_KEY_LEFT_BRACKET);
  for (int i = 0; i < 40; ++i) {
    sim.step(shrink.state);
    ASSERT_GE(sim.brush().radius(), kBrushMinRadius);
  }
  EXPECT_EQ(sim.brush().radius(), kBrushMinRadius);
  // Held without a new press edge: no change.
  Frame held;
  held.hold(GLFW_KEY_RIGHT_BRACKET);
  sim.step(held.state);
  EXPECT_EQ(sim.brush().radius(), kBrushMinRadius);
}

TEST(Brush, CarveScriptMakesAHoleTheCameraRaySees) {
  SimOptions o;
  o.scriptDriven = true;
  Simulation sim(o, sphereDensity());
  sim.controller().placeAt(sim.density(), {0, 0, 1}, {0, 1, 0});
  sim.camera().reset(sim.controller().state().up, sim.controller().state().heading);
  // Aim ~3 units ahead of the feet with a 2-unit brush, so the hole never reaches the astronaut.
  sim.camera().setYawPitch(0.0f, 0.5f);
  Frame shrink;
  shrink.press(GLFW_KEY_LEFT_BRACKET);
  sim.step(shrink.state);
  sim.step(shrink.state);
  ASSERT_EQ(sim.brush().radius(), 2.0f);
  ASSERT_TRUE(sim.brushHit().valid);
  const float d0 = sim.brushHit().distance;
  const std::vector<float> before = sim.density().data();
  for (int i = 0; i < 60; ++i) {
    Frame f;
    f.button(MouseButton::Right);
    sim.step(f.state);
  }
  sim.step(Frame{}.state);
  ASSERT_TRUE(sim.brushHit().valid);
  EXPECT_GT(sim.brushHit().distance, d0 + 1.0f);
  EXPECT_NE(sim.density().data(), before);
  EXPECT_TRUE(sim.density().isDirty());
  EXPECT_NEAR(glm::length(sim.controller().state().position), planet::kPlanetRadius, 0.05f);
}

TEST(Brush, ButtonsDoNothingWhileTheCursorIsFreeInAWindow) {
  SimOptions o; // window mode: not script driven
  Simulation sim(o, sphereDensity());
  sim.density().clearDirty();
  const std::vector<float> before = sim.density().data();
  for (int i = 0; i < 30; ++i) {
    Frame f;
    f.button(MouseButton::Left).mouse({50.0f, 0.0f});
    sim.step(f.state);
  }
  EXPECT_EQ(sim.density().data(), before);
  EXPECT_EQ(sim.camera().yaw(), 0.0f);
  Frame captured;
  captured.button(MouseButton::Left).mouse({50.0f, 0.0f}).captured();
  sim.step(captured.state);
  EXPECT_NE(sim.density().data(), before);
  EXPECT_NE(sim.camera().yaw(), 0.0f);
}

} // namespace
} // namespace terranaut::game
