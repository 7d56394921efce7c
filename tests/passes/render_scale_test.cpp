// RendererOptions::renderScale: every pass runs at the scaled size, the composite (and the debug
// views) fill the full output, the image still shows the same scene, and no GL errors.
#include "lighting_scene.h"

#include "app/image_diff.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace terranaut::testing {
namespace {

using passes::DebugView;

passes::RendererOptions scaled(float s) {
  passes::RendererOptions o = LightingScene::makeOptions();
  o.renderScale = s;
  return o;
}

double meanAbsDiff(const app::Image& a, const app::Image& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i)
    sum += std::abs(int(a.rgba[i]) - int(b.rgba[i]));
  return sum / static_cast<double>(a.rgba.size());
}

TEST(RenderScale, PassesRunSmallerAndTheOutputIsFullSize) {
  REQUIRE_GL();
  LightingScene full;
  LightingScene half(kSceneSize, scaled(0.5f));
  EXPECT_EQ(half.renderer.size(), kSceneSize);
  EXPECT_EQ(half.renderer.renderSize(), kSceneSize / 2);
  EXPECT_EQ(full.renderer.renderSize(), kSceneSize);
  const app::Image a = full.render();
  const app::Image b = half.render();
  EXPECT_EQ(half.renderer.viewUniforms().viewport.x, static_cast<float>(kSceneSize.x / 2));
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  // Every output pixel was written (the composite covers the output, not the render size): the
  // scene has no black pixels, so a zero pixel would be one the upsample never reached.
  std::size_t black = 0;
  for (std::size_t i = 0; i < b.rgba.size(); i += 4)
    black += b.rgba[i] == 0 && b.rgba[i + 1] == 0 && b.rgba[i + 2] == 0;
  EXPECT_EQ(black, 0u);
  // The same scene, softer: small mean difference, high structural similarity.
  EXPECT_LT(meanAbsDiff(a, b), 6.0);
  const auto s = app::ssim(a, b);
  ASSERT_TRUE(s.has_value());
  EXPECT_GT(*s, 0.85);
  // A bug that drew the small image into one corner would fail both.
  EXPECT_NO_GL_ERRORS();
}

TEST(RenderScale, ScaleOneIsTheUnscaledImageAndDebugViewsFillTheOutput) {
  REQUIRE_GL();
  LightingScene full;
  LightingScene same(kSceneSize, scaled(1.0f));
  EXPECT_EQ(full.render().rgba, same.render().rgba);
  LightingScene half(kSceneSize, scaled(0.5f));
  const app::Image depthFull = full.render(DebugView::Depth);
  const app::Image depthHalf = half.render(DebugView::Depth);
  EXPECT_LT(meanAbsDiff(depthFull, depthHalf), 6.0);
  EXPECT_NO_GL_ERRORS();
}

TEST(RenderScale, OutOfRangeScaleIsRefused) {
  REQUIRE_GL();
  EXPECT_THROW(LightingScene(kSceneSize, scaled(0.0f)), std::invalid_argument);
  EXPECT_THROW(LightingScene(kSceneSize, scaled(1.5f)), std::invalid_argument);
}

} // namespace
} // namespace terranaut::testing
