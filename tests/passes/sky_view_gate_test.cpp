// Sky-view LUT gate (Atmosphere::setSkyViewInputs): its thresholds against what the LUT stores, and
// the rebuild decision through the sky pass's graph.
//
// The LUT's radiance at the on-foot camera heights falls by ~0.45% per 0.01 units of height (about
// 1 / the Rayleigh scale height, 2.4 units), nearly uniformly over the LUT, and moves with the sun
// zenith angle by 0.6-1.5% per 0.01 rad. A step of ~2% in sky luminance is about one 8-bit sRGB code at
// mid-tones after the tonemap, the edge of visibility: the gate's 0.05 units and 0.02 rad sit there, so
// a looser gate would show steps. These tests pin both sides.
#include "common/gl_test_context.h"
#include "gl/debug_output.h"
#include "passes/atmosphere.h"
#include "passes/quality.h"
#include "render_graph/gl_backend.h"
#include "sky_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace terranaut::passes {
namespace {

constexpr float kRadius = 20.0f;

glm::vec3 sunAt(float zenith) {
  return {std::sin(zenith), std::cos(zenith), 0.0f};
}

std::vector<float> buildLut(Atmosphere& atm, float height, float sunZenith) {
  gl::Texture t({GL_TEXTURE_2D, GL_RGBA16F, Atmosphere::kSkyViewW, Atmosphere::kSkyViewH}, "test.skyView");
  atm.dispatchSkyView(t.id(), glm::vec3(0.0f, kRadius + height, 0.0f), sunAt(sunZenith));
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
  return testing::readRgba32f(t.id(), Atmosphere::kSkyViewW, Atmosphere::kSkyViewH);
}

// 99th percentile of the relative luminance change over the sky half of the LUT (above the horizon).
double p99Change(const std::vector<float>& a, const std::vector<float>& b) {
  std::vector<double> d;
  for (size_t i = 0; i < a.size() / 2; i += 4) { // rows [0, H/2): the sky above the horizon
    const double la = 0.2126 * a[i] + 0.7152 * a[i + 1] + 0.0722 * a[i + 2];
    const double lb = 0.2126 * b[i] + 0.7152 * b[i + 1] + 0.0722 * b[i + 2];
    d.push_back(std::abs(la - lb) / std::max(la, 1e-6));
  }
  std::sort(d.begin(), d.end());
  return d[d.size() * 99 / 100];
}

TEST(SkyViewGate, ThresholdsKeepTheLutChangeAtAboutOneCodeStep) {
  REQUIRE_GL();
  Atmosphere atm(testing::shaderLoader(), qualitySettings(Quality::Low).atmosphere);
  atm.setPlanet(kRadius, 12.0f);
  atm.updateLutsIfDirty();
  for (float zenith : {0.3f, 0.8f}) {
    for (float height : {1.5f, 3.0f, 5.0f}) { // the on-foot camera's range
      SCOPED_TRACE(::testing::Message() << "sun zenith " << zenith << ", height " << height);
      const auto base = buildLut(atm, height, zenith);
      const double atGateH = p99Change(base, buildLut(atm, height + Atmosphere::kSkyViewGateHeight, zenith));
      const double atGateZ = p99Change(base, buildLut(atm, height, zenith + Atmosphere::kSkyViewGateAngle));
      EXPECT_LT(atGateH, 0.03);
      EXPECT_LT(atGateZ, 0.03);
      // Three times looser would be several code steps: visible.
      EXPECT_GT(p99Change(base, buildLut(atm, height + 3.0f * Atmosphere::kSkyViewGateHeight, zenith)), 0.05);
      EXPECT_GT(p99Change(base, buildLut(atm, height, zenith + 3.0f * Atmosphere::kSkyViewGateAngle)), 0.02);
    }
  }
  EXPECT_NO_GL_ERRORS();
}

// One sky frame through the graph with this camera and sun; the gate decides on the SkyViewLut pass.
void skyFrame(Atmosphere& atm, glm::vec3 pos, glm::vec3 sun) {
  constexpr int w = 32, h = 18;
  const passes::ViewUniforms v =
      testing::makeView(pos, glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f), sun, w, h, kRadius);
  gl::Buffer ubo({.size = sizeof(v), .data = &v, .label = "test.view"});
  gl::Texture hdr({GL_TEXTURE_2D, GL_RGBA16F, w, h}, "test.hdr");
  gl::Texture depth({GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, w, h}, "test.depth");
  const float zero = 0.0f;
  glClearTexImage(depth.id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, &zero);
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo.id());
  render_graph::GlBackend backend(false);
  render_graph::GraphRuntime runtime(backend, {.timing = render_graph::TimingMode::Off});
  atm.setSkyViewInputs(pos, sun);
  render_graph::RenderGraph g(runtime);
  atm.addSkyPass(g, g.importTexture("hdr", hdr.desc(), hdr.id()),
                 g.importTexture("depth", depth.desc(), depth.id()));
  g.execute();
  glFinish();
}

// Builds on the first frame, then only when the height or the sun zenith angle moved past the gate
// since the last build (small steps add up), or the atmosphere changed; the azimuth alone never.
TEST(SkyViewGate, RebuildsOnlyWhenHeightOrSunZenithMovedPastTheGate) {
  REQUIRE_GL();
  Atmosphere atm(testing::shaderLoader(), qualitySettings(Quality::Low).atmosphere);
  atm.setPlanet(kRadius, 12.0f);
  const float h0 = kRadius + 2.0f, z0 = 0.6f;
  const float dh = Atmosphere::kSkyViewGateHeight, dz = Atmosphere::kSkyViewGateAngle;
  skyFrame(atm, {0, h0, 0}, sunAt(z0));
  EXPECT_EQ(atm.skyViewBuilds(), 1);
  skyFrame(atm, {0, h0, 0}, sunAt(z0));
  EXPECT_EQ(atm.skyViewBuilds(), 1) << "unchanged inputs rebuilt the LUT";
  skyFrame(atm, {0, h0 + 0.6f * dh, 0}, sunAt(z0 + 0.6f * dz));
  EXPECT_EQ(atm.skyViewBuilds(), 1);
  const glm::vec3 s = sunAt(z0); // the same zenith angle at another azimuth
  skyFrame(atm, {0, h0, 0}, glm::vec3(s.x * std::cos(1.0f), s.y, s.x * std::sin(1.0f)));
  EXPECT_EQ(atm.skyViewBuilds(), 1);
  skyFrame(atm, {0, h0 + 1.2f * dh, 0}, sunAt(z0)); // 0.6 + 0.6: measured from the build
  EXPECT_EQ(atm.skyViewBuilds(), 2);
  skyFrame(atm, {0, h0 + 1.2f * dh, 0}, sunAt(z0 + 1.2f * dz));
  EXPECT_EQ(atm.skyViewBuilds(), 3);
  skyFrame(atm, {0, h0 + 1.2f * dh, 0}, sunAt(z0 + 1.2f * dz));
  EXPECT_EQ(atm.skyViewBuilds(), 3);
  atm.setSettings(atm.settings());
  skyFrame(atm, {0, h0 + 1.2f * dh, 0}, sunAt(z0 + 1.2f * dz));
  EXPECT_EQ(atm.skyViewBuilds(), 4);
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::passes
