// Issue 19: the orbit camera and the cloud shell (src/planet/world_layout.h). Over scripted views on
// several seeds (spawn, walking, looking up, zoomed out looking down, on the highest peak, on an island
// and jumping from it) no frame puts the camera inside the cloud shell; the generated relief stays
// under kTerrainTopAltitude; a target above the ceiling (a tower) leaves the camera alone.
#include "game/game_state.h"
#include "planet/world_layout.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

namespace terranaut::game {
namespace {

using planet::PlanetDensity;

struct Tally {
  int frames = 0, inShell = 0;
  float maxRadius = 0.0f;
};

// One session: `input(frame)` gives that step's input; counts frames with the camera at or above the
// cloud base.
void run(Simulation& sim, int frames, const std::function<platform::InputState(int)>& input, Tally& t) {
  for (int f = 0; f < frames; ++f) {
    sim.step(input(f));
    const float r = glm::length(sim.camera().position());
    ++t.frames;
    t.inShell += r >= planet::kCloudBaseRadius ? 1 : 0;
    t.maxRadius = std::max(t.maxRadius, r);
  }
}

platform::InputState idle(int) {
  return {};
}
platform::InputState lookDownZoomedOut(int f) {
  platform::InputState in;
  if (f == 0)
    in.wheel = -12.0f, in.mouseDelta = {0.0f, 600.0f};
  return in;
}
platform::InputState lookUp(int f) {
  platform::InputState in;
  if (f == 0)
    in.mouseDelta = {0.0f, -600.0f};
  return in;
}
platform::InputState walkAndRun(int f) {
  platform::InputState in;
  in.keysDown[GLFW_KEY_W] = true;
  in.keysDown[GLFW_KEY_LEFT_SHIFT] = f > 60;
  if (f == 0)
    in.wheel = -12.0f; // zoomed all the way out
  if (f % 90 == 45)
    in.mouseDelta = {150.0f, 60.0f};
  return in;
}
platform::InputState jumpZoomedOut(int f) {
  platform::InputState in = lookDownZoomedOut(f);
  in.keysDown[GLFW_KEY_W] = f > 20;
  if (f % 40 == 10)
    in.keysDown[GLFW_KEY_SPACE] = true, in.keysPressed[GLFW_KEY_SPACE] = true;
  return in;
}

// The first surface hit from outside along dir (what PlanetController::placeAt stands on).
float groundRadius(const PlanetDensity& d, glm::vec3 dir) {
  const auto hit = d.raycast(dir * 60.0f, -dir, 60.0f);
  return hit ? glm::length(hit->position) : 0.0f;
}
glm::vec3 fibonacci(int i, int n) {
  const float z = 1.0f - (static_cast<float>(i) + 0.5f) * 2.0f / static_cast<float>(n);
  const float phi = 2.39996323f * static_cast<float>(i);
  const float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
  return {s * std::cos(phi), z, s * std::sin(phi)};
}
// Highest ground overall, and the highest island top (ground in the island shell with air below it).
void findPeakAndIsland(const PlanetDensity& d, glm::vec3& peak, glm::vec3& island, float& peakR) {
  float bestIsland = 0.0f;
  peakR = 0.0f;
  island = glm::vec3(0.0f);
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 dir = fibonacci(i, 2000);
    const float r = groundRadius(d, dir);
    if (r > peakR)
      peakR = r, peak = dir;
    const float shellInner = planet::kPlanetRadius + planet::kIslandShellInnerAltitude;
    if (r > shellInner && r > bestIsland && d.sampleDensity(dir * (shellInner - 0.5f)) > 0.0f) {
      bestIsland = r;
      island = dir;
    }
  }
}

TEST(CloudsCamera, NoScriptedViewPutsTheCameraInsideTheCloudShell) {
  Tally total;
  int islands = 0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    SimOptions o;
    o.seed = seed;
    o.scriptDriven = true;
    Simulation sim(o);
    Tally t;
    run(sim, 30, idle, t); // spawn (the tallest sunward dry land: a peak)
    run(sim, 60, lookDownZoomedOut, t);
    sim.respawn();
    run(sim, 60, lookUp, t);
    sim.respawn();
    run(sim, 300, walkAndRun, t);
    glm::vec3 peak, island;
    float peakR;
    findPeakAndIsland(sim.density(), peak, island, peakR);
    const glm::vec3 heading(1.0f, 0.0f, 0.0f);
    sim.controller().placeAt(sim.density(), peak, heading);
    sim.camera().reset(glm::normalize(peak), heading);
    run(sim, 120, jumpZoomedOut, t);
    if (glm::length(island) > 0.0f) {
      ++islands;
      sim.controller().placeAt(sim.density(), island, heading);
      sim.camera().reset(glm::normalize(island), heading);
      run(sim, 150, jumpZoomedOut, t); // zoomed out, looking down, hopping off the island
    }
    std::printf("[ seed %llu ] frames %d, camera inside the cloud shell %d, highest camera radius %.2f "
                "(cloud base %.1f, ceiling %.1f)\n",
                static_cast<unsigned long long>(seed), t.frames, t.inShell, t.maxRadius,
                planet::kCloudBaseRadius, planet::kCameraCeilingRadius);
    total.frames += t.frames, total.inShell += t.inShell,
        total.maxRadius = std::max(total.maxRadius, t.maxRadius);
  }
  EXPECT_GT(islands, 0) << "no island found: the island view proves nothing";
  EXPECT_EQ(total.inShell, 0) << "of " << total.frames << " frames";
  EXPECT_LE(total.maxRadius, planet::kCameraCeilingRadius + 1e-3f);
}

TEST(CloudsCamera, GeneratedReliefStaysUnderTheLayoutsTerrainTop) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    PlanetDensity d(64);
    d.generate(seed);
    glm::vec3 peak, island;
    float peakR;
    findPeakAndIsland(d, peak, island, peakR);
    EXPECT_LT(peakR, planet::kPlanetRadius + planet::kTerrainTopAltitude) << "seed " << seed;
    EXPECT_GT(peakR, planet::kPlanetRadius + 3.0f) << "seed " << seed; // the search found relief
  }
}

TEST(CloudsCamera, CeilingPullsTheCameraInAlongItsRayAndIgnoresATargetAboveIt) {
  // distanceToRadius: from r = 30 straight out to the 36 sphere is 6; sideways, Pythagoras.
  EXPECT_NEAR(planet::distanceToRadius({0, 30, 0}, {0, 1, 0}, 36.0f), 6.0f, 1e-4f);
  EXPECT_NEAR(planet::distanceToRadius({0, 30, 0}, {1, 0, 0}, 36.0f), std::sqrt(36.0f * 36.0f - 900.0f),
              1e-3f);
  EXPECT_TRUE(std::isinf(planet::distanceToRadius({0, 40, 0}, {0, 1, 0}, 36.0f)));
}

} // namespace
} // namespace terranaut::game
