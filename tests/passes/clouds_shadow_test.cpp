// Cloud shadows: the sun-view frame and the Beer shadow texel on the CPU, the shadow map on the GPU
// (shadow and clear sky, moving with the wind), the deferred lighting darkening the lit ground
// under it through the renderer, and the rebuild gate (CloudShadowGate) on the CPU and in the frame.
#include "common/gl_test_context.h"
#include "gl/debug_output.h"
#include "lighting_scene.h"
#include "passes/atmosphere.h"
#include "passes/cloud_shadow_gate.h"
#include "passes/clouds.h"
#include "passes/clouds_shell.h"
#include "passes/render_data.h"
#include "planet/world_layout.h"
#include "sky_test_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace terranaut::passes {
namespace {

namespace rg = render_graph;
constexpr float kRadius = planet::kPlanetRadius;

TEST(CloudShadow, FrameIsOrthonormalAlongTheSunAndCoversThePlanet) {
  for (glm::vec3 sun :
       {glm::vec3(0, 1, 0), glm::vec3(0.3f, -0.2f, 0.9f), glm::vec3(1, 0, 0), glm::vec3(-0.5f, 0.5f, 0.7f)}) {
    const CloudShadowFrame f =
        cloudShadowFrame(sun, planet::kCloudBaseRadius, planet::kCloudTopRadius + 1.0f);
    EXPECT_NEAR(glm::length(f.u), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::length(f.v), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(f.u, f.v), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(f.u, f.s), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(f.v, f.s), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(f.s, glm::normalize(sun)), 1.0f, 1e-5f);
    // Everything below the cloud base projects inside the square.
    for (glm::vec3 p : {f.u, -f.v, glm::normalize(f.u + f.v)}) {
      const glm::vec3 q = p * (planet::kCloudBaseRadius - 1e-3f);
      const float u = glm::dot(q, f.u) / (2.0f * f.extent) + 0.5f,
                  v = glm::dot(q, f.v) / (2.0f * f.extent) + 0.5f;
      EXPECT_GE(std::min(u, v), 0.0f);
      EXPECT_LE(std::max(u, v), 1.0f);
    }
  }
}

TEST(CloudShadow, BeerTexelShadowsBelowTheCloudFullyAndInsideItPartly) {
  const CloudShadowFrame f = cloudShadowFrame({0, 1, 0}, 40.0f, 43.0f);
  const CloudShadowTexel t{39.0f, 0.5f, 1.0f}; // cloud from height 39 down to 37 (1.0 / 0.5)
  EXPECT_FLOAT_EQ(cloudShadowTransmittance(t, f, {0, 41, 0}), 1.0f);                  // above the cloud
  EXPECT_NEAR(cloudShadowTransmittance(t, f, {0, 38, 0}), std::exp(-0.5f), 1e-6f);    // halfway in
  EXPECT_NEAR(cloudShadowTransmittance(t, f, {0, 21, 0}), std::exp(-1.0f), 1e-6f);    // the ground
  EXPECT_FLOAT_EQ(cloudShadowTransmittance(CloudShadowTexel{}, f, {0, 21, 0}), 1.0f); // clear sky
}

struct ShadowMap {
  std::vector<float> texels; // RGBA: front, mean extinction, optical depth, cloud
  int n;
};
ShadowMap renderShadowMap(PlanetClouds& clouds, float time, glm::vec3 sun, int n) {
  gl::Texture map({GL_TEXTURE_2D, GL_RGBA16F, n, n}, "test.cloudShadow");
  clouds.updateUniforms(time, kRadius, sun);
  clouds.dispatchShadowMap(map.id(), n);
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
  return {testing::readRgba32f(map.id(), n, n), n};
}

TEST(CloudShadow, MapHoldsShadowAndClearSkyAndMovesWithTheWind) {
  REQUIRE_GL();
  Atmosphere atm(testing::shaderLoader());
  PlanetClouds clouds(testing::shaderLoader(), atm);
  const glm::vec3 sun = glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f));
  const int n = 64;
  const ShadowMap a = renderShadowMap(clouds, 10.0f, sun, n);
  int disk = 0, shadowed = 0, clear = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const glm::vec2 uv = (glm::vec2(x, y) + 0.5f) / float(n) * 2.0f - 1.0f;
      if (glm::length(uv) * clouds.shadowFrame(sun, kRadius).extent > kRadius)
        continue; // off the planet
      ++disk;
      const float* t = &a.texels[(static_cast<size_t>(y) * n + x) * 4];
      ASSERT_TRUE(std::isfinite(t[0]) && std::isfinite(t[1]) && std::isfinite(t[2]));
      ASSERT_GE(t[2], 0.0f);
      if (t[2] > 0.3f)
        ++shadowed;
      if (t[2] == 0.0f)
        ++clear;
    }
  EXPECT_GT(shadowed, disk / 20) << "no cloud shadow over the planet";
  EXPECT_GT(clear, disk / 20) << "no clear sky over the planet";
  EXPECT_EQ(renderShadowMap(clouds, 10.0f, sun, n).texels, a.texels); // deterministic
  const ShadowMap later = renderShadowMap(clouds, 40.0f, sun, n);
  double moved = 0.0;
  for (size_t i = 2; i < a.texels.size(); i += 4)
    moved += std::abs(a.texels[i] - later.texels[i]);
  EXPECT_GT(moved / (n * n), 0.02) << "30 s of wind should move the shadows";
  EXPECT_NO_GL_ERRORS();
}

// The lighting scene with the sky and a 70%-coverage cloud layer (both renderer tests below).
RendererOptions cloudySceneOptions() {
  RendererOptions o = testing::LightingScene::makeOptions();
  o.features.sky = true;
  o.features.clouds = true;
  o.clouds.coverage = 0.7f;
  return o;
}

// Through the renderer's frame (the clouds feature): the same clouds with and without their shadow
// map; the map darkens some of the sunlit ground and brightens nothing.
TEST(CloudShadow, DeferredLightingDarkensTheGroundUnderClouds) {
  REQUIRE_GL();
  testing::LightingScene s(testing::kSceneSize, cloudySceneOptions());
  PlanetClouds& clouds = *s.renderer.clouds();
  CloudSettings cs = clouds.settings();
  const int mapSize = cs.quality.shadowMapSize;
  ASSERT_GT(mapSize, 0);
  cs.quality.shadowMapSize = 0; // clouds, but no shadow map: the lighting gets the no-shadow fallback
  clouds.setSettings(cs);
  const app::Image before = s.render();
  {
    const auto order = s.renderer.lastExecutionOrder();
    ASSERT_EQ(std::find(order.begin(), order.end(), "Clouds.shadowMap"), order.end());
  }
  cs.quality.shadowMapSize = mapSize;
  clouds.setSettings(cs);
  --s.inputs.frame; // same jitter and cloud time
  const app::Image after = s.render();
  const auto order = s.renderer.lastExecutionOrder();
  ASSERT_NE(std::find(order.begin(), order.end(), "Clouds.shadowMap"), order.end());
  size_t darker = 0, brighter = 0;
  for (size_t i = 0; i < before.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c) {
      const int d = int(after.rgba[i + c]) - int(before.rgba[i + c]);
      if (d < -5)
        ++darker;
      if (d > 2)
        ++brighter;
    }
  EXPECT_GT(darker, before.rgba.size() / 4 / 50) << "no visible cloud shadow";
  EXPECT_EQ(brighter, 0u);
  EXPECT_NO_GL_ERRORS();
}

// The bound: the sun's rotation times the tangent ray from the ground to the shell top, plus the
// wind drift at the shell top; the gate fires only past maxShift, and always after invalidate().
TEST(CloudShadow, GateRebuildsOnlyWhenTheShadowsMovedPastTheTolerance) {
  CloudShadowGate gate;
  const float ground = 20.0f, top = 42.0f, mid = 40.0f, wind = 0.35f;
  gate.setGeometry(ground, top, wind, mid);
  const float reach = std::sqrt(top * top - ground * ground), windRate = wind * top / mid;
  const glm::vec3 sun = glm::normalize(glm::vec3(0.3f, 0.9f, 0.1f));
  const glm::vec3 axis = glm::normalize(glm::cross(sun, glm::vec3(1, 0, 0)));
  const auto rotated = [&](float angle) {
    return glm::normalize(sun * std::cos(angle) + glm::cross(axis, sun) * std::sin(angle));
  };
  EXPECT_NEAR(gate.shift({sun, 0.0f}, {rotated(0.01f), 0.0f}), reach * 0.01f, 1e-4f);
  EXPECT_NEAR(gate.shift({sun, 0.0f}, {sun, 2.0f}), windRate * 2.0f, 1e-5f);
  EXPECT_NEAR(gate.shift({sun, 3.0f}, {rotated(0.01f), 1.0f}), reach * 0.01f + windRate * 2.0f, 1e-4f);

  const float tol = 0.6f;
  EXPECT_TRUE(gate.update({sun, 0.0f}, tol));  // first use
  EXPECT_FALSE(gate.update({sun, 0.0f}, tol)); // nothing changed
  const float quietTime = 0.9f * tol / windRate, quietAngle = 0.9f * tol / reach;
  EXPECT_FALSE(gate.update({sun, quietTime}, tol));
  EXPECT_FALSE(gate.update({rotated(quietAngle), 0.0f}, tol));
  EXPECT_EQ(gate.builds(), 1);
  // Drift is measured from the last build, not from the last frame: small steps add up.
  float t = 0.0f;
  int frames = 0;
  while (!gate.update({sun, t += 1.0f / 60.0f}, tol))
    ++frames;
  EXPECT_NEAR(static_cast<float>(frames + 1) / 60.0f, tol / windRate, 1.0f / 60.0f);
  EXPECT_EQ(gate.built().time, t);
  EXPECT_TRUE(gate.update({rotated(1.1f * tol / reach), t}, tol));
  EXPECT_FALSE(gate.update({rotated(1.1f * tol / reach), t}, tol));
  gate.invalidate();
  EXPECT_TRUE(gate.update({rotated(1.1f * tol / reach), t}, tol));
  gate.setGeometry(ground, top + 1.0f, wind, mid); // another shell: the old map is wrong
  EXPECT_TRUE(gate.update({rotated(1.1f * tol / reach), t}, tol));
  gate.setGeometry(ground, top + 1.0f, wind, mid); // the same one again: nothing to do
  EXPECT_FALSE(gate.update({rotated(1.1f * tol / reach), t}, tol));
  EXPECT_EQ(gate.builds(), 5);
}

bool ranShadowMap(const Renderer& r) {
  const auto order = r.lastExecutionOrder();
  return std::find(order.begin(), order.end(), "Clouds.shadowMap") != order.end();
}

// Through the renderer: the map is built on the first frame and kept while sun and time stand
// still (the image is then the same as with a fresh build), kept across a small sun step, and
// rebuilt when the sun or the wind moved the shadows past half a texel, or the settings changed.
TEST(CloudShadow, RendererRebuildsTheMapOnlyWhenItsInputsMovedEnough) {
  REQUIRE_GL();
  testing::LightingScene s(testing::kSceneSize, cloudySceneOptions());
  s.inputs.taa = false; // frames compared exactly: no history
  PlanetClouds& clouds = *s.renderer.clouds();
  s.render();
  EXPECT_TRUE(ranShadowMap(s.renderer));
  EXPECT_EQ(clouds.shadowMapBuilds(), 1);
  --s.inputs.frame;
  const app::Image kept = s.render();
  EXPECT_FALSE(ranShadowMap(s.renderer));
  clouds.setSettings(clouds.settings()); // forces a build from the same inputs
  --s.inputs.frame;
  const app::Image rebuilt = s.render();
  EXPECT_TRUE(ranShadowMap(s.renderer));
  EXPECT_EQ(kept.rgba, rebuilt.rgba) << "the kept map differs from a fresh one with the same inputs";

  const int n = clouds.settings().quality.shadowMapSize;
  const CloudShadowFrame f = clouds.shadowFrame(s.inputs.towardSun, kRadius);
  const float halfTexel = f.extent / static_cast<float>(n);
  const float rTop = kRadius + clouds.settings().topAltitude;
  const float reach = std::sqrt(rTop * rTop - kRadius * kRadius);
  const glm::vec3 sun0 = s.inputs.towardSun;
  const auto turnSun = [&](float angle) {
    const glm::vec3 axis = glm::normalize(glm::cross(sun0, glm::vec3(0, 0, 1)));
    s.inputs.towardSun = glm::normalize(sun0 * std::cos(angle) + glm::cross(axis, sun0) * std::sin(angle));
  };
  turnSun(0.5f * halfTexel / reach);
  s.render();
  EXPECT_FALSE(ranShadowMap(s.renderer)) << "a sun step under the tolerance rebuilt the map";
  turnSun(1.5f * halfTexel / reach);
  s.render();
  EXPECT_TRUE(ranShadowMap(s.renderer));
  s.inputs.time += 3.0f * halfTexel / clouds.settings().windSpeed; // the wind alone
  s.render();
  EXPECT_TRUE(ranShadowMap(s.renderer));
  EXPECT_EQ(clouds.shadowMapBuilds(), 4);
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::passes
