// The merged Shading pass (src/passes/shading_pass.h; RendererOptions::mergedShading) against the separate
// Sky, DeferredLighting, BrushGizmo and Clouds.composite passes it replaces: the same image within the golden
// tolerance (below and above the cloud layer, with the brush, without clouds, every debug view), the same
// metered exposure, the pass order, and a gizmo that stays under the clouds.
#include "lighting_scene.h"

#include "app/image_diff.h"
#include "common/golden.h"
#include "common/test_paths.h"
#include "passes/quality.h"
#include "planet/world_layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace terranaut::testing {
namespace {

using passes::DebugView;
using passes::RendererOptions;

// The low preset's renderer set-up on the lighting scene (one planet-fitted cascade, 2x2 PCF, white
// AO, quarter-resolution clouds, the froxel aerial LUT) with the merged pass or the separate ones (what
// the preset runs). TAA off: frames compare exactly.
RendererOptions lowOptions(bool merged, float coverage = 0.6f) {
  const passes::QualitySettings q = passes::qualitySettings(passes::Quality::Low);
  RendererOptions o = LightingScene::makeOptions();
  o.features = {.sky = true, .gtao = false, .clouds = true, .taa = false, .bloom = true};
  o.cascades.count = q.shadowCascades;
  o.cascades.worldRadius = 20.0f + planet::kShadowBoundAltitude;
  o.shadowPcfSide = q.shadowPcfSide;
  o.atmosphereHeight = planet::kAtmosphereHeight;
  o.atmosphereEarthKm = planet::kAtmosphereEarthKm;
  o.atmosphereQuality = q.atmosphere;
  o.skyQuality = q.sky;
  o.clouds.quality = q.clouds;
  o.clouds.coverage = coverage;
  o.bloom = q.bloom;
  o.renderScale = q.renderScale;
  o.mergedShading = merged;
  return o;
}

struct Pair {
  LightingScene merged, separate;
  explicit Pair(float coverage = 0.6f)
      : merged(kSceneSize, lowOptions(true, coverage)), separate(kSceneSize, lowOptions(false, coverage)) {}
  template <class F> void set(F f) {
    f(merged.inputs);
    f(separate.inputs);
  }
};

::testing::AssertionResult sameWithinGoldenTolerance(const app::Image& a, const app::Image& b) {
  const GoldenTolerance tol;
  const auto m = app::compareImages(a, b, {tol.threshold, false});
  if (!m)
    return ::testing::AssertionFailure() << "sizes differ";
  if (m->fractionOver > tol.maxFraction)
    return ::testing::AssertionFailure() << m->pixelsOver << " pixels differ by more than " << tol.threshold
                                         << " (max " << m->maxAbs << ")";
  return ::testing::AssertionSuccess() << "max " << m->maxAbs;
}

void writePair(const std::string& name, const app::Image& merged, const app::Image& separate) {
  const auto dir = outputDir() / "shading";
  std::filesystem::create_directories(dir);
  app::writePng(dir / (name + ".merged.png"), merged);
  app::writePng(dir / (name + ".separate.png"), separate);
}

void aboveTheClouds(passes::FrameInputs& in) {
  in.camera.position = glm::vec3(2.0f, 20.0f + planet::kCloudTopAltitude + 6.0f, 14.0f);
  in.camera.forward = glm::normalize(glm::vec3(0.0f, 21.0f, 0.0f) - in.camera.position);
}

void brushOnTheGround(passes::FrameInputs& in) {
  in.brush.visible = true;
  in.brush.center = glm::vec3(-1.5f, 20.3f, 2.5f);
  in.brush.radius = 2.0f;
}

bool ran(const LightingScene& s, const std::string& pass) {
  const auto order = s.renderer.lastExecutionOrder();
  return std::find(order.begin(), order.end(), pass) != order.end();
}

TEST(Shading, OnePassReplacesSkyLightingGizmoAndCloudComposite) {
  REQUIRE_GL();
  Pair p;
  p.set(brushOnTheGround);
  p.merged.render();
  p.separate.render();
  const auto order = p.merged.renderer.lastExecutionOrder();
  for (const char* gone : {"Sky", "DeferredLighting", "BrushGizmo", "Clouds.composite"}) {
    EXPECT_FALSE(ran(p.merged, gone)) << gone;
    EXPECT_TRUE(ran(p.separate, gone)) << gone;
  }
  const auto march = std::find(order.begin(), order.end(), "Clouds.march");
  const auto shading = std::find(order.begin(), order.end(), "Shading");
  ASSERT_NE(shading, order.end());
  EXPECT_LT(march, shading) << "the clouds are marched before the pass that composites them";
  EXPECT_NO_GL_ERRORS();
}

struct ViewCase {
  const char* name;
  void (*setup)(passes::FrameInputs&);
};
void PrintTo(const ViewCase& c, std::ostream* os) {
  *os << c.name;
}

class ShadingMatches : public ::testing::TestWithParam<ViewCase> {};

TEST_P(ShadingMatches, TheSeparatePassesImage) {
  REQUIRE_GL();
  Pair p;
  p.set(GetParam().setup);
  p.merged.render();
  p.separate.render(); // a first frame each: the same IBL bake and LUT builds
  const app::Image merged = p.merged.render(), separate = p.separate.render();
  writePair(GetParam().name, merged, separate);
  EXPECT_TRUE(sameWithinGoldenTolerance(merged, separate));
  EXPECT_NO_GL_ERRORS();
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShadingMatches,
                         ::testing::Values(ViewCase{"below_clouds", [](passes::FrameInputs&) {}},
                                           ViewCase{"below_clouds_brush", brushOnTheGround},
                                           ViewCase{"above_clouds_brush",
                                                    [](passes::FrameInputs& in) {
                                                      aboveTheClouds(in);
                                                      brushOnTheGround(in);
                                                    }},
                                           ViewCase{
                                               "flatten_plane_no_clouds",
                                               [](passes::FrameInputs& in) {
                                                 brushOnTheGround(in);
                                                 in.brush.look = passes::BrushLook::Flatten;
                                                 in.brush.plane = true;
                                                 in.brush.planePoint = in.brush.center;
                                                 in.brush.planeNormal = glm::normalize(in.brush.center);
                                                 in.clouds =
                                                     false; // --noclouds: the merged pass reads no overlay
                                               }}),
                         [](const auto& info) { return std::string(info.param.name); });

// --view: every debug view reads the same frame handles in both paths.
TEST(Shading, DebugViewsMatchTheSeparatePasses) {
  REQUIRE_GL();
  Pair p;
  p.set(brushOnTheGround);
  for (DebugView v :
       {DebugView::Albedo, DebugView::Normal, DebugView::Depth, DebugView::Shadow, DebugView::Cascades,
        DebugView::Sky, DebugView::Lit, DebugView::Ao, DebugView::Motion}) {
    const app::Image merged = p.merged.render(v), separate = p.separate.render(v);
    EXPECT_TRUE(sameWithinGoldenTolerance(merged, separate)) << "view " << static_cast<int>(v);
  }
  EXPECT_NO_GL_ERRORS();
}

// The exposure meters the lit HDR before gizmo and clouds in both paths (the merged pass's second
// image): bright clouds in the meter would give a lower exposure.
TEST(Shading, ExposureMetersTheSameLitImage) {
  REQUIRE_GL();
  Pair p(0.85f);
  p.set([](passes::FrameInputs& in) {
    aboveTheClouds(in); // mostly cloud tops: metering them would move the exposure a lot
    in.autoExposure = true;
  });
  for (int i = 0; i < 6; ++i) {
    p.merged.render();
    p.separate.render();
  }
  const float merged = p.merged.renderer.readExposure().exposure;
  const float separate = p.separate.renderer.readExposure().exposure;
  EXPECT_NEAR(merged, separate, 0.01f * separate);
  EXPECT_NO_GL_ERRORS();
}

// Mean |difference| of brush-on and brush-off images over the pixels the brush changes without clouds.
double gizmoContrast(LightingScene& s, bool clouds) {
  s.inputs.clouds = false;
  s.inputs.brush.visible = false;
  const app::Image bare = s.render();
  s.inputs.brush.visible = true;
  const app::Image withBrush = s.render();
  s.inputs.clouds = clouds;
  s.inputs.brush.visible = false;
  const app::Image cloudyBare = s.render();
  s.inputs.brush.visible = true;
  const app::Image cloudyBrush = s.render();
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < bare.rgba.size(); i += 4) {
    int mask = 0, d = 0;
    for (int c = 0; c < 3; ++c) {
      mask += std::abs(int(withBrush.rgba[i + c]) - int(bare.rgba[i + c]));
      d += std::abs(int(cloudyBrush.rgba[i + c]) - int(cloudyBare.rgba[i + c]));
    }
    if (mask > 30) {
      sum += d;
      ++n;
    }
  }
  EXPECT_GT(n, 50) << "the brush is not on screen";
  return n ? sum / n : 0.0;
}

// Above an overcast layer the gizmo on the ground lies under the clouds: it shows much less than on a
// clear day, as with the separate passes, where it is drawn before the cloud composite.
TEST(Shading, GizmoStaysUnderTheClouds) {
  REQUIRE_GL();
  Pair p(0.95f);
  p.set([](passes::FrameInputs& in) {
    aboveTheClouds(in);
    brushOnTheGround(in);
  });
  const double clear = gizmoContrast(p.merged, false), overcast = gizmoContrast(p.merged, true);
  EXPECT_GT(clear, 20.0);
  EXPECT_LT(overcast, 0.5 * clear) << "the gizmo shows through the clouds";
  EXPECT_NEAR(gizmoContrast(p.separate, true), overcast, 0.1 * clear);
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::testing
