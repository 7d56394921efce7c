// Player-pinned sun: constant tilt off the local zenith everywhere, azimuth independent of turning,
// and the IBL bake count over a scripted walk equals an independent recount of the 0.02 rad gate.
#include "game/game_state.h"
#include "game/sun.h"
#include "game_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace terranaut::game {
namespace {

using namespace testutil;

double angleD(glm::dvec3 a, glm::dvec3 b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

TEST(Sun, TiltIsConstantEverywhereIncludingWorldXPoles) {
  std::vector<glm::vec3> ups;
  for (int i = 0; i < 2000; ++i)
    ups.push_back(fibonacciDirection(i, 2000));
  for (float s : {1.0f, -1.0f})
    for (float e : {0.0f, 1e-5f, 1e-4f, 1e-3f, 2e-3f, 1e-2f}) {
      ups.push_back(glm::normalize(glm::vec3(s, e, 0.0f)));
      ups.push_back(glm::normalize(glm::vec3(s, 0.0f, e)));
      ups.push_back(glm::normalize(glm::vec3(s, -e, e)));
    }
  for (glm::vec3 up : ups) {
    glm::vec3 t = towardSun(up);
    ASSERT_TRUE(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z))
        << up.x << " " << up.y << " " << up.z;
    EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f);
    EXPECT_NEAR(angleD(t, up), 0.8, 0.01) << up.x << " " << up.y << " " << up.z;
    EXPECT_EQ(sunLightDirection(up), -t);
  }
  // Southern hemisphere: still overhead locally although below the world horizon.
  glm::vec3 south(0.0f, -1.0f, 0.0f);
  EXPECT_LT(towardSun(south).y, -0.69f); // cos(kSunTilt) = 0.697
  EXPECT_GT(glm::dot(towardSun(south), south), 0.69f);
}

TEST(Sun, TurningInPlaceDoesNotMoveTheSun) {
  SimOptions o;
  o.scriptDriven = true;
  Simulation sim(o, sphereDensity());
  glm::vec3 before = sim.towardSunDir();
  sim.step(Frame{}.state);
  before = sim.towardSunDir();
  int bakes = sim.bakeGate().bakeCount();
  for (int i = 0; i < 60; ++i) {
    Frame f;
    f.mouse({20.0f, 3.0f}); // 3 rad of yaw in total
    sim.step(f.state);
  }
  EXPECT_GT(std::fabs(sim.camera().yaw()), 0.5f);
  EXPECT_EQ(sim.towardSunDir(), before);
  EXPECT_EQ(sim.bakeGate().bakeCount(), bakes);
}

TEST(IblBakeGate, FirstCallBakesThenOnlyPastTheAngle) {
  IblBakeGate gate;
  glm::vec3 a(0, 1, 0);
  EXPECT_TRUE(gate.update(a));
  EXPECT_FALSE(gate.update(a));
  EXPECT_FALSE(gate.update(glm::vec3(std::sin(0.015f), std::cos(0.015f), 0.0f)));
  EXPECT_TRUE(gate.update(glm::vec3(std::sin(0.025f), std::cos(0.025f), 0.0f)));
  // Measured from the last bake, not the last call: creeping in small steps still re-bakes.
  EXPECT_FALSE(gate.update(glm::vec3(std::sin(0.04f), std::cos(0.04f), 0.0f)));
  EXPECT_TRUE(gate.update(glm::vec3(std::sin(0.05f), std::cos(0.05f), 0.0f)));
  EXPECT_EQ(gate.bakeCount(), 3);
}

TEST(IblBakeGate, ScriptedWalkBakeCountMatchesIndependentRecount) {
  SimOptions o;
  o.scriptDriven = true;
  Simulation sim(o, sphereDensity());
  std::vector<glm::vec3> ups;
  std::vector<bool> baked;
  for (int i = 0; i < 1500; ++i) {
    Frame f;
    if (i % 400 < 300)
      f.hold(GLFW_KEY_W);
    if (i % 200 < 50)
      f.hold(GLFW_KEY_LEFT_SHIFT);
    if (i % 500 > 420)
      f.hold(GLFW_KEY_D);
    if (i % 90 < 20)
      f.mouse({25.0f, 0.0f});
    sim.step(f.state);
    ups.push_back(sim.controller().state().up);
    baked.push_back(sim.bakeThisFrame());
  }
  // Recount in double from the recorded ups with the spec's formula written out again.
  int count = 0;
  glm::dvec3 last(0.0);
  int mismatches = 0;
  for (size_t i = 0; i < ups.size(); ++i) {
    glm::dvec3 up = glm::normalize(glm::dvec3(ups[i]));
    glm::dvec3 tx = glm::dvec3(1, 0, 0) - up.x * up;
    if (glm::length(tx) < 1e-3)
      tx = glm::dvec3(0, 0, 1) - up.z * up;
    glm::dvec3 ts =
        glm::normalize(up * std::cos(double{kSunTilt}) + glm::normalize(tx) * std::sin(double{kSunTilt}));
    bool bake = count == 0 || angleD(ts, last) > 0.02;
    if (bake) {
      last = ts;
      ++count;
    }
    if (bake != baked[i])
      ++mismatches;
  }
  EXPECT_EQ(sim.bakeGate().bakeCount(), count);
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(count, 20);                               // the walk really moved the sun
  EXPECT_LT(count, static_cast<int>(ups.size()) / 4); // and the gate kept bakes off most frames
}

} // namespace
} // namespace terranaut::game
