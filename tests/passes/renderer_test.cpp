// Renderer end-to-end on the fixed scene: pass list, goldens per debug view, cascade coverage,
// horizon-fade regression, brush gizmo, zero GL errors.
#include "lighting_scene.h"

#include "common/golden.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace terranaut::testing {
namespace {

using passes::DebugView;

// Geometry mask from the albedo view (every test material has a non-black albedo, sky is black).
std::vector<bool> geometryMask(LightingScene& s) {
  const app::Image a = s.render(DebugView::Albedo);
  std::vector<bool> m(a.pixelCount());
  for (std::size_t i = 0; i < m.size(); ++i)
    m[i] = a.rgba[i * 4] + a.rgba[i * 4 + 1] + a.rgba[i * 4 + 2] > 0;
  return m;
}

TEST(Renderer, FramePassOrder) {
  REQUIRE_GL();
  LightingScene s;
  s.inputs.brush.visible = true;
  s.inputs.brush.center = glm::vec3(0.0f, 20.0f, 2.0f);
  s.render();
  const std::vector<std::string> want = {"Shadow.cascade0",    "Shadow.cascade1", "Shadow.cascade2",
                                         "Shadow.cascade3",    "GBuffer",         "DeferredLighting",
                                         "Exposure.histogram", "Exposure.adapt",  "BrushGizmo",
                                         "Composite",          "Present"};
  EXPECT_EQ(s.renderer.lastExecutionOrder(), want);
  std::ostringstream dot;
  s.renderer.dumpGraph(dot);
  EXPECT_NE(dot.str().find("DeferredLighting"), std::string::npos);
  EXPECT_NO_GL_ERRORS();
}

struct ViewCase {
  DebugView view;
  const char* name;
};
void PrintTo(const ViewCase& c, std::ostream* os) {
  *os << c.name;
}

class DebugViewGolden : public ::testing::TestWithParam<ViewCase> {};

TEST_P(DebugViewGolden, MatchesGolden) {
  REQUIRE_GL();
  LightingScene s;
  // A previous frame from a slightly different camera, so the motion view has something to show.
  const glm::vec3 pos = s.inputs.camera.position;
  s.inputs.camera.position += glm::vec3(0.4f, 0.1f, 0.0f);
  s.render();
  s.inputs.camera.position = pos;
  const app::Image img = s.render(GetParam().view);
  EXPECT_TRUE(matchesGolden(std::string("lighting_") + GetParam().name, img, {}, rendererTag()));
  EXPECT_NO_GL_ERRORS();
}

INSTANTIATE_TEST_SUITE_P(
    Views, DebugViewGolden,
    ::testing::Values(ViewCase{DebugView::Final, "final"}, ViewCase{DebugView::Albedo, "albedo"},
                      ViewCase{DebugView::Normal, "normal"}, ViewCase{DebugView::Depth, "depth"},
                      ViewCase{DebugView::Shadow, "shadow"}, ViewCase{DebugView::Cascades, "cascades"},
                      ViewCase{DebugView::Sky, "sky"}, ViewCase{DebugView::Lit, "lit"},
                      ViewCase{DebugView::Ao, "ao"}, ViewCase{DebugView::Motion, "motion"}),
    [](const auto& info) { return std::string(info.param.name); });

// Counts geometry pixels the cascades view paints magenta (no cascade) and those it paints at all.
std::pair<int, int> uncoveredGeometry(LightingScene& s) {
  const std::vector<bool> mask = geometryMask(s);
  const app::Image c = s.render(DebugView::Cascades);
  int uncovered = 0, geometry = 0;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i])
      continue;
    ++geometry;
    const std::uint8_t* p = &c.rgba[i * 4];
    if (p[0] == 255 && p[1] == 0 && p[2] == 255)
      ++uncovered;
  }
  return {uncovered, geometry};
}

TEST(Renderer, EveryGeometryPixelIsInsideACascade) {
  REQUIRE_GL();
  LightingScene s;
  const auto [uncovered, geometry] = uncoveredGeometry(s);
  EXPECT_GT(geometry, kSceneSize.x * kSceneSize.y / 4);
  EXPECT_EQ(uncovered, 0);
  EXPECT_NO_GL_ERRORS();
}

TEST(Renderer, CascadeCoverageCheckDetectsShortShadowDistance) {
  REQUIRE_GL();
  passes::RendererOptions o = LightingScene::makeOptions();
  o.cascades.shadowDistance = 8.0f; // the far ground is beyond the last cascade
  LightingScene s(kSceneSize, o);
  const auto [uncovered, geometry] = uncoveredGeometry(s);
  EXPECT_GT(uncovered, geometry / 10);
  EXPECT_NO_GL_ERRORS();
}

// Spec §8: on the southern hemisphere a player-pinned sun is below world y = 0; the world-Y horizon
// fade must blacken the image unless disableHorizonFade bypasses it.
TEST(Renderer, HorizonFadeRegression) {
  REQUIRE_GL();
  LightingScene s;
  s.spheres.spheres().resize(1); // just the planet
  s.inputs.camera.position = glm::vec3(0.0f, -27.0f, 6.0f);
  s.inputs.camera.forward = glm::normalize(glm::vec3(0.0f, -20.0f, 0.0f) - s.inputs.camera.position);
  s.inputs.camera.up = glm::vec3(0.0f, -1.0f, 0.0f);
  s.inputs.towardSun = glm::normalize(glm::vec3(0.3f, -0.9f, 0.3f)); // overhead locally, below world y=0
  const std::vector<bool> mask = geometryMask(s);
  auto litStats = [&](bool disable, int& maxChannel, double& mean) {
    s.inputs.disableHorizonFade = disable;
    const app::Image img = s.render(DebugView::Lit);
    maxChannel = 0;
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < mask.size(); ++i) {
      if (!mask[i])
        continue;
      for (int c = 0; c < 3; ++c)
        maxChannel = std::max<int>(maxChannel, img.rgba[i * 4 + c]);
      sum += img.rgba[i * 4] + img.rgba[i * 4 + 1] + img.rgba[i * 4 + 2];
      ++n;
    }
    mean = n ? sum / (3.0 * n) : 0.0;
  };
  int maxFaded = 0, maxBypassed = 0;
  double meanFaded = 0.0, meanBypassed = 0.0;
  litStats(false, maxFaded, meanFaded);
  litStats(true, maxBypassed, meanBypassed);
  EXPECT_EQ(maxFaded, 0) << "the fade should zero direct and IBL light";
  EXPECT_GT(meanBypassed, 60.0) << "with the flag the southern hemisphere is lit";
  EXPECT_NO_GL_ERRORS();
}

TEST(Renderer, BrushGizmoTintsAndIsDepthTested) {
  REQUIRE_GL();
  LightingScene s;
  const app::Image base = s.render();
  auto tint = [&](glm::vec3 centre, bool carve, int& changed, long& dr, long& dg) {
    s.inputs.brush = {true, centre, 2.0f, carve};
    const app::Image img = s.render();
    changed = 0;
    dr = dg = 0;
    for (std::size_t i = 0; i < img.pixelCount(); ++i) {
      const int r = img.rgba[i * 4] - base.rgba[i * 4], g = img.rgba[i * 4 + 1] - base.rgba[i * 4 + 1];
      if (std::abs(r) > 2 || std::abs(g) > 2)
        ++changed;
      dr += r;
      dg += g;
    }
  };
  int changed = 0;
  long dr = 0, dg = 0;
  tint(glm::vec3(-2.5f, 20.3f, 2.5f), false, changed, dr, dg);
  EXPECT_GT(changed, 200);
  EXPECT_GT(dg, dr) << "add brush is green";
  tint(glm::vec3(-2.5f, 20.3f, 2.5f), true, changed, dr, dg);
  EXPECT_GT(dr, dg) << "carve brush is red";
  tint(glm::vec3(0.0f, -21.0f, 0.0f), false, changed, dr, dg); // behind the planet
  EXPECT_EQ(changed, 0);
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::testing
