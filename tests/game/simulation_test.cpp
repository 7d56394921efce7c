// Simulation on a generated planet: spawn, exposure and regenerate keys, dump-state fields, determinism.
#include "game/framing.h"
#include "game/game_state.h"
#include "game_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

namespace terranaut::game {
namespace {

using namespace testutil;
using platform::MouseButton;

TEST(Simulation, SpawnOnGeneratedPlanetIsSunwardDryHighGround) {
  for (std::uint64_t seed : {1ull, 2ull, 3ull}) {
    SimOptions o;
    o.seed = seed;
    Simulation sim(o);
    const ControllerState& s = sim.controller().state();
    EXPECT_GT(glm::dot(s.up, kSpawnSunReference), 0.0f) << "seed " << seed;
    EXPECT_TRUE(s.grounded);
    EXPECT_FALSE(sim.density().raycast(s.position + s.up * 0.25f, s.up, 60.0f).has_value())
        << "under something";
    EXPECT_LT(sim.density().sampleDensity(s.position - s.up * 0.5f), 0.0f) << "not standing on solid";
    EXPECT_GT(sim.density().sampleDensity(s.position + s.up * kHeadHeight), 0.0f);
    // A hilltop: higher than most of the sunward ground the scan saw.
    std::vector<float> radii;
    for (int i = 0; i < kSpawnDirections; ++i) {
      glm::vec3 d = fibonacciDirection(i, kSpawnDirections);
      if (glm::dot(d, kSpawnSunReference) <= 0.0f)
        continue;
      if (auto h = sim.density().raycast(d * 60.0f, -d, 60.0f))
        radii.push_back(glm::length(h->position));
    }
    std::sort(radii.begin(), radii.end());
    ASSERT_FALSE(radii.empty());
    EXPECT_GT(glm::length(s.position), radii[radii.size() * 3 / 4]) << "seed " << seed;
  }
}

// Issue 16: the first view's crosshair lands on open ground ahead, and the default radius-3 add gizmo
// there is clear of the astronaut (at pitch 0.5 it enclosed the figure on every seed).
TEST(Simulation, SpawnAimIsAheadWithTheGizmoClearOfTheAstronaut) {
  float minGap = 1e9f;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SimOptions o;
    o.seed = seed;
    o.scriptDriven = true;
    Simulation sim(o);
    for (int f = 0; f < 30; ++f) // half a second idle: the camera settles
      sim.step(platform::InputState{});
    const ControllerState& s = sim.controller().state();
    const BrushHit& hit = sim.brushHit();
    ASSERT_TRUE(hit.valid) << "seed " << seed;
    const float gap = distanceToProxy(hit.position, astronautProxy(s.position, s.up)) - sim.brush().radius();
    EXPECT_GE(gap, kSpawnGizmoMargin - 0.05f) << "seed " << seed;
    EXPECT_GT(glm::dot(hit.position - s.position, s.heading), 0.0f) << "seed " << seed << ": not ahead";
    EXPECT_LE(glm::length(hit.position - s.position), kSpawnAimMaxDistance + 0.5f) << "seed " << seed;
    minGap = std::min(minGap, gap);
  }
  std::printf("spawn gizmo clearance, min over seeds 1-20: %.2f\n", minGap);
}

TEST(Simulation, ExposureToggleAndNoExpFlag) {
  SimOptions o;
  Simulation a(o, sphereDensity());
  EXPECT_EQ(a.exposureMode(), ExposureMode::Auto);
  Frame e;
  e.press(GLFW_KEY_E);
  a.step(e.state);
  EXPECT_EQ(a.exposureMode(), ExposureMode::Fixed);
  a.step(e.state);
  EXPECT_EQ(a.exposureMode(), ExposureMode::Auto);
  o.noExposure = true;
  Simulation b(o, sphereDensity());
  EXPECT_EQ(b.exposureMode(), ExposureMode::Fixed);
}

TEST(Simulation, RegenerateUsesNextSeedAndRespawns) {
  SimOptions o;
  o.seed = 5;
  Simulation sim(o);
  const std::vector<float> before = sim.density().data();
  Frame r;
  r.press(GLFW_KEY_R);
  sim.step(r.state);
  EXPECT_EQ(sim.seed(), 6u);
  EXPECT_EQ(sim.density().seed(), 6u);
  EXPECT_NE(sim.density().data(), before);
  planet::PlanetDensity fresh(o.grid);
  fresh.generate(6);
  EXPECT_EQ(sim.density().data(), fresh.data());
  SpawnPoint sp = findSpawn(fresh);
  EXPECT_GT(glm::dot(sim.controller().state().up, sp.up), 0.999f);
  EXPECT_TRUE(sim.controller().state().grounded);
}

TEST(Simulation, DumpStateHasEveryField) {
  SimOptions o;
  o.scriptDriven = true;
  Simulation sim(o, sphereDensity());
  Frame f;
  f.hold(GLFW_KEY_W).mouse({10.0f, -5.0f});
  for (int i = 0; i < 10; ++i)
    sim.step(f.state);
  nlohmann::json j;
  writeDumpState(sim, j);
  const ControllerState& s = sim.controller().state();
  EXPECT_EQ(j["astronaut"]["position"][2].get<float>(), s.position.z);
  EXPECT_EQ(j["astronaut"]["up"][1].get<float>(), s.up.y);
  EXPECT_EQ(j["astronaut"]["heading"][0].get<float>(), s.heading.x);
  EXPECT_EQ(j["astronaut"]["velocity"].size(), 3u);
  EXPECT_EQ(j["astronaut"]["grounded"].get<bool>(), s.grounded);
  EXPECT_TRUE(j["astronaut"].contains("latitude_deg"));
  EXPECT_TRUE(j["astronaut"].contains("longitude_deg"));
  EXPECT_EQ(j["camera"]["position"][0].get<float>(), sim.camera().position().x);
  EXPECT_EQ(j["camera"]["forward"].size(), 3u);
  EXPECT_EQ(j["camera"]["yaw"].get<float>(), sim.camera().yaw());
  EXPECT_EQ(j["camera"]["pitch"].get<float>(), sim.camera().pitch());
  EXPECT_EQ(j["camera"]["distance"].get<float>(), sim.camera().distance());
  EXPECT_EQ(j["brush"]["radius"].get<float>(), kBrushDefaultRadius);
  EXPECT_EQ(j["sun"]["direction"][1].get<float>(), sim.sunDirection().y);
  EXPECT_EQ(j["ibl_bake_count"].get<int>(), sim.bakeGate().bakeCount());
  EXPECT_EQ(j["exposure"]["mode"].get<std::string>(), "auto");
  EXPECT_EQ(j["frame"].get<int>(), 10);
}

TEST(Simulation, LatitudeLongitude) {
  glm::vec2 np = latitudeLongitudeDegrees({0, 1, 0});
  EXPECT_NEAR(np.x, 90.0f, 1e-3f);
  glm::vec2 e = latitudeLongitudeDegrees({1, 0, 0});
  EXPECT_NEAR(e.x, 0.0f, 1e-4f);
  EXPECT_NEAR(e.y, 90.0f, 1e-3f);
  glm::vec2 s = latitudeLongitudeDegrees(glm::normalize(glm::vec3(0, -1, 1)));
  EXPECT_NEAR(s.x, -45.0f, 1e-3f);
  EXPECT_NEAR(s.y, 0.0f, 1e-3f);
}

// A script exercising every control; returns the final dump plus the raw density bytes.
void runScript(std::uint64_t seed, nlohmann::json& dump, std::vector<float>& field,
               std::vector<float>& trace) {
  SimOptions o;
  o.seed = seed;
  o.scriptDriven = true;
  Simulation sim(o);
  for (int i = 0; i < 900; ++i) {
    Frame f;
    if (i % 300 < 220)
      f.hold(GLFW_KEY_W);
    if (i % 150 < 40)
      f.hold(GLFW_KEY_LEFT_SHIFT);
    if (i % 250 > 200)
      f.hold(GLFW_KEY_A);
    if (i % 120 == 7)
      f.press(GLFW_KEY_SPACE);
    if (i % 60 < 10)
      f.mouse({13.0f, (i % 120 < 60) ? 4.0f : -4.0f});
    if (i % 200 == 50)
      f.wheel(1.0f);
    if (i == 100)
      f.press(GLFW_KEY_RIGHT_BRACKET);
    if (i == 333)
      f.press(GLFW_KEY_E);
    if (i == 500)
      f.press(GLFW_KEY_R);
    if (i % 180 > 150)
      f.button(i % 360 > 180 ? MouseButton::Left : MouseButton::Right);
    sim.step(f.state);
    const ControllerState& s = sim.controller().state();
    for (float v : {s.position.x, s.position.y, s.position.z, s.heading.x, s.heading.y, s.heading.z,
                    sim.camera().position().x, sim.camera().position().y, sim.camera().position().z})
      trace.push_back(v);
  }
  writeDumpState(sim, dump);
  field = sim.density().data();
}

TEST(Simulation, IdenticalRunsAreBitIdentical) {
  nlohmann::json a, b;
  std::vector<float> fa, fb, ta, tb;
  runScript(11, a, fa, ta);
  runScript(11, b, fb, tb);
  EXPECT_EQ(a.dump(), b.dump());
  ASSERT_EQ(fa.size(), fb.size());
  EXPECT_EQ(std::memcmp(fa.data(), fb.data(), fa.size() * sizeof(float)), 0);
  ASSERT_EQ(ta.size(), tb.size());
  EXPECT_EQ(std::memcmp(ta.data(), tb.data(), ta.size() * sizeof(float)), 0);
  // The script really did things: the planet was regenerated and edited, the astronaut moved.
  EXPECT_EQ(a["seed"].get<int>(), 12);
  planet::PlanetDensity regenerated(64);
  regenerated.generate(12);
  EXPECT_NE(fa, regenerated.data());
  EXPECT_EQ(a["exposure"]["mode"].get<std::string>(), "fixed");
  EXPECT_GT(a["ibl_bake_count"].get<int>(), 1);
}

} // namespace
} // namespace terranaut::game
