// Atmosphere tests: LUT sanity against the CPU twin, sky goldens in planet mode, and the planet-mode
// invariance (same local view + local sun anywhere on the sphere gives the same sky).
#include "common/gl_test_context.h"
#include "common/golden.h"
#include "common/test_paths.h"
#include "gl/debug_output.h"
#include "passes/atmosphere.h"
#include "render_graph/gl_backend.h"
#include "sky_test_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace terranaut::passes {
namespace {

using testing::localFrame;
using testing::toWorld;
constexpr float kRadius = 20.0f;
constexpr int kW = 161, kH = 97; // odd, so the centre pixel looks straight at the sun

// Renders the sky for one view through the render graph into a background-only (depth 0) target.
std::vector<float> renderSky(Atmosphere& atm, const ViewUniforms& v, int w = kW, int h = kH) {
  gl::Buffer ubo({.size = sizeof(ViewUniforms), .data = &v, .label = "test.view"});
  gl::Texture hdr({GL_TEXTURE_2D, GL_RGBA16F, w, h}, "test.hdr");
  gl::Texture depth({GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, w, h}, "test.depth");
  const float zero = 0.0f, magenta[4] = {1, 0, 1, 1};
  glClearTexImage(depth.id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, &zero);
  glClearTexImage(hdr.id(), 0, GL_RGBA, GL_FLOAT, magenta);
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo.id());
  render_graph::GlBackend backend(false);
  render_graph::GraphRuntime runtime(backend, {.timing = render_graph::TimingMode::Off});
  {
    render_graph::RenderGraph g(runtime);
    auto hdrH = g.importTexture("hdr", hdr.desc(), hdr.id());
    auto depthH = g.importTexture("depth", depth.desc(), depth.id());
    atm.addSkyPass(g, hdrH, depthH);
    g.execute();
  }
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
  return testing::readRgba32f(hdr.id(), w, h);
}

TEST(SkyAtmosphere, TransmittanceLutMatchesCpuAndDecreasesTowardHorizon) {
  REQUIRE_GL();
  Atmosphere atm(testing::shaderLoader());
  atm.setPlanet(kRadius, 12.0f);
  atm.updateLutsIfDirty();
  const int w = Atmosphere::kTransmittanceW, h = Atmosphere::kTransmittanceH;
  auto px = testing::readRgba32f(atm.transmittanceLut(), w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        const float t = px[(static_cast<size_t>(y) * w + x) * 4 + c];
        ASSERT_GT(t, 0.0f) << x << "," << y;
        ASSERT_LE(t, 1.0f + 1e-3f) << x << "," << y;
        // x runs from the zenith (mu = 1) to the horizon: every step is a longer path.
        if (x > 0) {
          ASSERT_LE(t, px[(static_cast<size_t>(y) * w + x - 1) * 4 + c] + 2e-3f) << x << "," << y;
        }
      }
  // Ground row: zenith transmittance is high, horizon much lower, blue attenuated most. The horizon
  // optical depth is only ~5x the zenith's here (a 20-unit planet curves away fast), not Earth's ~35x.
  const float* zen = &px[0];
  const float* hor = &px[static_cast<size_t>(w - 1) * 4];
  EXPECT_GT(zen[0], 0.8f);
  EXPECT_LT(hor[2], 0.5f * zen[2]);
  EXPECT_LT(zen[2], zen[0]);

  // CPU twin at a few (r, mu) texels, inverting the same parameterisation.
  const AtmosphereSettings& s = atm.settings();
  const float rb = s.bottomRadius, rt = rb + s.atmosphereHeight, H = std::sqrt(rt * rt - rb * rb);
  for (auto [x, y] : {std::pair{0, 0}, {64, 10}, {128, 32}, {200, 50}, {250, 63}}) {
    const float u = ((x + 0.5f) / w - 0.5f / w) * (w / (w - 1.0f));
    const float v = ((y + 0.5f) / h - 0.5f / h) * (h / (h - 1.0f));
    const float rho = H * v, r = std::sqrt(rho * rho + rb * rb);
    const float dMin = rt - r, dMax = rho + H, d = dMin + u * (dMax - dMin);
    const float mu = d == 0.0f ? 1.0f : std::clamp((H * H - rho * rho - d * d) / (2.0f * r * d), -1.0f, 1.0f);
    const glm::vec3 cpu = transmittanceToTop(s, {0, r, 0}, {std::sqrt(1 - mu * mu), mu, 0}, 256);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(px[(static_cast<size_t>(y) * w + x) * 4 + c], cpu[c], 0.01f + 0.02f * cpu[c])
          << "texel " << x << "," << y << " channel " << c;
  }
  EXPECT_NO_GL_ERRORS();
}

TEST(SkyAtmosphere, MultiScatteringLutIsFiniteAndBrighterWithHigherSun) {
  REQUIRE_GL();
  Atmosphere atm(testing::shaderLoader());
  atm.setPlanet(kRadius, 12.0f);
  atm.updateLutsIfDirty();
  const int n = Atmosphere::kMultiScatSize;
  auto px = testing::readRgba32f(atm.multiScatLut(), n, n);
  for (float f : px)
    ASSERT_TRUE(std::isfinite(f) && f >= 0.0f);
  // Ground row (y = 0): sun at the zenith (x = n-1) gives more multiple scattering than at the nadir.
  EXPECT_GT(px[(n - 1) * 4 + 2], 10.0f * px[0 * 4 + 2] + 1e-6f);
  EXPECT_GT(px[(n - 1) * 4 + 2], 0.0f);
  EXPECT_NO_GL_ERRORS();
}

TEST(SkyAtmosphere, SunIlluminanceIsReddenedNearTheHorizon) {
  AtmosphereSettings s = earthLikeAtmosphere(kRadius, 12.0f);
  const glm::vec3 p(0, kRadius + 0.5f, 0);
  const glm::vec3 high = sunIlluminanceAt(s, {0, 1, 0}, p);
  const glm::vec3 low = sunIlluminanceAt(s, glm::normalize(glm::vec3(1, 0.05f, 0)), p);
  EXPECT_GT(high.b, 0.5f * s.sunIlluminance.b);
  EXPECT_LT(low.b / low.r, high.b / high.r);
  EXPECT_EQ(sunIlluminanceAt(s, {0, -1, 0}, p), glm::vec3(0.0f)); // below the horizon: planet shadow
}

struct SkyView {
  const char* name;
  glm::vec3 localForward;
};

TEST(SkyAtmosphere, GoldenPlanetModeViews) {
  REQUIRE_GL();
  Atmosphere atm(testing::shaderLoader());
  atm.setPlanet(kRadius, 12.0f);
  const glm::vec3 camPos = glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f)) * (kRadius + 1.5f);
  const auto f = localFrame(camPos);
  const glm::vec3 sunLocal = glm::normalize(glm::vec3(std::sin(0.45f), std::cos(0.45f), 0.0f));
  const glm::vec3 towardSun = toWorld(f, sunLocal);
  const SkyView views[] = {
      {"sky_horizon", glm::normalize(glm::vec3(0.0f, 0.05f, 1.0f))},
      {"sky_zenith", glm::normalize(glm::vec3(0.0f, 1.0f, 0.001f))},
      {"sky_sun", sunLocal},
      {"sky_low_sun", glm::normalize(glm::vec3(1.0f, 0.02f, 0.0f))},
  };
  for (const SkyView& sv : views) {
    glm::vec3 sun = towardSun;
    glm::vec3 fwd = toWorld(f, sv.localForward);
    if (std::string(sv.name) == "sky_low_sun")
      sun = toWorld(f, glm::normalize(glm::vec3(1.0f, 0.04f, 0.0f)));
    const glm::vec3 up = std::abs(glm::dot(fwd, f.up)) > 0.99f ? f.north : f.up;
    auto px = renderSky(atm, testing::makeView(camPos, fwd, up, sun, kW, kH, kRadius), kW, kH);
    for (float v : px)
      ASSERT_TRUE(std::isfinite(v)) << sv.name;
    EXPECT_TRUE(testing::matchesGolden(sv.name, testing::tonemapToImage(px, kW, kH, 1.5f), {},
                                       testing::rendererTag()));
  }
  EXPECT_NO_GL_ERRORS();
}

TEST(SkyAtmosphere, PlanetModeSameLocalViewGivesSameSky) {
  REQUIRE_GL();
  Atmosphere atm(testing::shaderLoader());
  atm.setPlanet(kRadius, 12.0f);
  AtmosphereSettings s = atm.settings();
  s.starBrightness = 0.0f; // stars are fixed in world direction on purpose; compare the atmosphere
  atm.setSettings(s);
  const glm::vec3 sunLocal = glm::normalize(glm::vec3(std::sin(0.45f), std::cos(0.45f), 0.0f));
  const glm::vec3 fwdLocal = glm::normalize(glm::vec3(0.3f, 0.25f, 1.0f));
  std::vector<std::vector<float>> images;
  // North pole, a southern-hemisphere point (world-Y horizon fade territory) and the equator.
  for (glm::vec3 dir :
       {glm::vec3(0, 1, 0), glm::normalize(glm::vec3(0.4f, -0.8f, 0.3f)), glm::vec3(0, 0, -1)}) {
    const glm::vec3 pos = dir * (kRadius + 1.5f);
    const auto f = localFrame(pos);
    images.push_back(renderSky(
        atm, testing::makeView(pos, toWorld(f, fwdLocal), f.up, toWorld(f, sunLocal), kW, kH, kRadius)));
  }
  double maxRel = 0.0, mean = 0.0;
  for (size_t i = 0; i < images[0].size(); ++i) {
    if (i % 4 == 3)
      continue;
    mean += images[0][i];
    for (size_t k = 1; k < images.size(); ++k)
      maxRel =
          std::max(maxRel, std::abs(double(images[k][i]) - images[0][i]) / (std::abs(images[0][i]) + 1e-2));
  }
  EXPECT_GT(mean, 0.0);    // the sky is not black
  EXPECT_LT(maxRel, 0.02); // and it is the same sky at every spot
  EXPECT_NO_GL_ERRORS();
}

TEST(SkyAtmosphere, AerialPerspectiveAddsInScatterAndAttenuatesWithDistance) {
  REQUIRE_GL();
  Atmosphere atm(testing::shaderLoader());
  atm.setPlanet(kRadius, 12.0f);
  const glm::vec3 pos(0.0f, kRadius + 1.5f, 0.0f);
  const glm::vec3 sun = glm::normalize(glm::vec3(0.4f, 0.9f, 0.0f));
  const ViewUniforms v = testing::makeView(pos, {0, 0, -1}, {0, 1, 0}, sun, 33, 17, kRadius);
  gl::Buffer ubo({.size = sizeof(ViewUniforms), .data = &v, .label = "test.view"});
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo.id());
  // Left half: a black surface 2 units away; right half: 8 units away (still inside the atmosphere:
  // a horizontal ray leaves it after ~23 units on this small planet). Depth from the projection.
  auto depthAt = [&](float dist) {
    glm::vec4 c = v.proj * glm::vec4(0, 0, -dist, 1);
    return c.z / c.w;
  };
  std::vector<float> depth(33 * 17), black(33 * 17 * 4, 0.0f);
  for (int y = 0; y < 17; ++y)
    for (int x = 0; x < 33; ++x)
      depth[y * 33 + x] = depthAt(x < 16 ? 2.0f : 8.0f);
  for (size_t i = 3; i < black.size(); i += 4)
    black[i] = 1.0f;
  gl::Texture hdr({GL_TEXTURE_2D, GL_RGBA16F, 33, 17}, "test.hdr");
  gl::Texture dtex({GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, 33, 17}, "test.depth");
  hdr.upload(0, GL_RGBA, GL_FLOAT, black.data());
  dtex.upload(0, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  atm.updateLutsIfDirty();
  atm.dispatchAerial(hdr.id(), dtex.id(), 33, 17);
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
  auto px = testing::readRgba32f(hdr.id(), 33, 17);
  const float* nearPx = &px[(8 * 33 + 4) * 4];
  const float* farPx = &px[(8 * 33 + 28) * 4];
  EXPECT_GT(nearPx[2], 0.0f);            // some in-scatter even close by
  EXPECT_GT(farPx[2], 2.0f * nearPx[2]); // 4x the path: well over twice the in-scatter
  EXPECT_GT(farPx[2], farPx[0]);         // and it is blue
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::passes
