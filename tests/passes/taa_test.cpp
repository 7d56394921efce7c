// TAA tests on the fixed lighting scene with jitter on: first frame = current, static convergence
// (flicker reduction), no ghost behind a moving edge (and a ghost with the clip off, as the control),
// off-screen history rejected, zero GL errors.
#include "lighting_scene.h"

#include "passes/taa.h"

#include <gtest/gtest.h>

#include <cmath>

namespace terranaut::testing {
namespace {

namespace rg = render_graph;

// The lighting scene with the TAA feature, reading back its input, its output, the albedo (object
// masks) and the motion of each frame.
struct TaaScene {
  explicit TaaScene(passes::TaaSettings settings = {}, bool jitter = true)
      : scene(kSceneSize, options(settings, jitter)), taa(*scene.renderer.taa()) {
    const std::size_t n = static_cast<std::size_t>(kSceneSize.x) * kSceneSize.y * 4;
    cur.resize(n), out.resize(n), albedo.resize(n), motion.resize(n);
    scene.renderer.setReadback([this](rg::RenderGraph& g, const passes::FrameResources& f) {
      struct Data {
        rg::TextureHandle t[4];
      };
      const rg::TextureHandle src[4] = {f.hdrScene, f.hdr, f.gbuffer.albedo, f.gbuffer.motion};
      float* dst[4] = {cur.data(), out.data(), albedo.data(), motion.data()};
      g.addPass<Data>(
          "TaaTest.readback",
          [&](rg::PassBuilder& b, Data& d) {
            for (int i = 0; i < 4; ++i)
              d.t[i] = b.read(src[i], rg::Usage::HostRead);
            b.sideEffect();
          },
          [dst0 = dst[0], dst1 = dst[1], dst2 = dst[2], dst3 = dst[3],
           bytes = cur.size() * sizeof(float)](const Data& d, rg::PassResources& res) {
            float* targets[4] = {dst0, dst1, dst2, dst3};
            for (int i = 0; i < 4; ++i)
              glGetTextureImage(res.texture(d.t[i]), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(bytes),
                                targets[i]);
          });
    });
  }
  static passes::RendererOptions options(passes::TaaSettings settings, bool jitter) {
    passes::RendererOptions o = LightingScene::makeOptions();
    o.jitter = jitter;
    o.features.taa = true;
    o.taa = settings;
    return o;
  }
  void frame() {
    prevCur = cur;
    prevOut = out;
    scene.render();
  }
  int pixels() const { return kSceneSize.x * kSceneSize.y; }
  static float absDiff(const std::vector<float>& a, const std::vector<float>& b, int i) {
    return std::abs(a[i * 4] - b[i * 4]) + std::abs(a[i * 4 + 1] - b[i * 4 + 1]) +
           std::abs(a[i * 4 + 2] - b[i * 4 + 2]);
  }
  double meanAbsDiff(const std::vector<float>& a, const std::vector<float>& b) const {
    double s = 0.0;
    for (int i = 0; i < pixels(); ++i)
      s += absDiff(a, b, i);
    return s / pixels();
  }
  bool redSphere(int i) const { return albedo[i * 4] > 0.7f && albedo[i * 4 + 1] < 0.45f; }

  LightingScene scene;
  passes::Taa& taa;
  std::vector<float> cur, out, albedo, motion, prevCur, prevOut;
};

TEST(Taa, FirstFrameAndResetOutputTheCurrentFrame) {
  REQUIRE_GL();
  TaaScene t;
  t.frame();
  EXPECT_EQ(t.meanAbsDiff(t.out, t.cur), 0.0);
  t.frame();
  EXPECT_GT(t.meanAbsDiff(t.out, t.cur), 0.0) << "with history and jitter the output is a blend";
  t.taa.reset(); // camera cut
  t.scene.inputs.camera.position += glm::vec3(2.0f, 0.0f, 0.0f);
  t.frame();
  EXPECT_EQ(t.meanAbsDiff(t.out, t.cur), 0.0);
  t.frame();
  ASSERT_GT(t.meanAbsDiff(t.out, t.cur), 0.0);
  t.scene.renderer.resize(kSceneSize / 2); // a resize drops the history too
  t.scene.render();
  double diff = 0.0;
  for (int i = 0; i < t.pixels() / 4; ++i)
    diff += TaaScene::absDiff(t.out, t.cur, i);
  EXPECT_EQ(diff, 0.0);
  EXPECT_NO_GL_ERRORS();
}

void convergesAndDampsJitterFlicker(passes::TaaSettings settings) {
  TaaScene t(settings);
  double inputFlicker = 0.0, outputFlicker = 0.0;
  constexpr int kFrames = 48, kMeasured = 16;
  for (int f = 0; f < kFrames; ++f) {
    t.frame();
    if (f >= kFrames - kMeasured) {
      inputFlicker += t.meanAbsDiff(t.cur, t.prevCur) / kMeasured;
      outputFlicker += t.meanAbsDiff(t.out, t.prevOut) / kMeasured;
    }
  }
  ASSERT_GT(inputFlicker, 1e-3) << "jitter must make the raw frames differ";
  EXPECT_LT(outputFlicker, 0.25 * inputFlicker);
  EXPECT_NO_GL_ERRORS();
}

TEST(Taa, StaticSceneConvergesAndDampsJitterFlicker) {
  REQUIRE_GL();
  convergesAndDampsJitterFlicker({});
}

// The low preset's variant (5-tap cross clip box, bilinear history) still damps the jitter.
TEST(Taa, CrossNeighbourhoodConvergesAndDampsJitterFlicker) {
  REQUIRE_GL();
  passes::TaaSettings s;
  s.crossNeighbourhood = true;
  convergesAndDampsJitterFlicker(s);
}

TEST(Taa, StaticSceneWithoutJitterConvergesToTheFrame) {
  REQUIRE_GL();
  TaaScene t({}, false);
  for (int f = 0; f < 8; ++f)
    t.frame();
  EXPECT_LT(t.meanAbsDiff(t.out, t.prevOut), 1e-4);
  EXPECT_LT(t.meanAbsDiff(t.out, t.cur), 1e-3);
  EXPECT_NO_GL_ERRORS();
}

// The red sphere slides right; the test drawer reports zero motion for it (it assumes static
// geometry), so history there is stale and only the neighbourhood clip can remove it.
double ghostRatio(bool clip, bool cross = false) {
  passes::TaaSettings s;
  s.clip = clip;
  s.crossNeighbourhood = cross;
  TaaScene t(s);
  std::vector<bool> prevMask(t.pixels(), false);
  double ghost = 0.0, contrast = 0.0;
  int n = 0;
  for (int f = 0; f < 12; ++f) {
    t.scene.spheres.spheres()[1].center.x += 0.3f;
    t.frame();
    std::vector<bool> mask(t.pixels());
    for (int i = 0; i < t.pixels(); ++i)
      mask[i] = t.redSphere(i);
    if (f >= 6) {
      const int w = kSceneSize.x, h = kSceneSize.y;
      for (int y = 2; y < h - 2; ++y)
        for (int x = 2; x < w - 2; ++x) {
          const int i = y * w + x;
          if (!prevMask[i] || mask[i])
            continue;
          bool nearEdge = false; // the clip box of pixels next to the new edge contains the sphere
          for (int dy = -2; dy <= 2; ++dy)
            for (int dx = -2; dx <= 2; ++dx)
              nearEdge = nearEdge || mask[i + dy * w + dx];
          if (nearEdge)
            continue;
          ghost += TaaScene::absDiff(t.out, t.cur, i);
          contrast += TaaScene::absDiff(t.prevCur, t.cur, i);
          ++n;
        }
    }
    prevMask = mask;
  }
  EXPECT_GT(n, 100) << "the sphere must uncover background every frame";
  EXPECT_GT(contrast / std::max(n, 1), 0.05) << "sphere and background must differ";
  EXPECT_NO_GL_ERRORS();
  return ghost / std::max(contrast, 1e-9);
}

TEST(Taa, MovingEdgeDoesNotGhostBeyondTheClamp) {
  REQUIRE_GL();
  EXPECT_LT(ghostRatio(true), 0.1);
}

TEST(Taa, CrossNeighbourhoodEdgeDoesNotGhostBeyondTheClamp) { // the low preset's clip box
  REQUIRE_GL();
  EXPECT_LT(ghostRatio(true, true), 0.1);
}

TEST(Taa, WithoutTheClipTheSameEdgeGhosts) { // the control: the metric above can fail
  REQUIRE_GL();
  EXPECT_GT(ghostRatio(false), 0.5);
}

TEST(Taa, OffScreenHistoryIsRejected) {
  REQUIRE_GL();
  TaaScene t;
  for (int f = 0; f < 4; ++f)
    t.frame();
  t.scene.inputs.camera.position += glm::vec3(1.0f, 0.0f, 0.0f); // content slides in from one side
  t.frame();
  int offScreen = 0, onScreenBlended = 0;
  for (int y = 0; y < kSceneSize.y; ++y)
    for (int x = 0; x < kSceneSize.x; ++x) {
      const int i = y * kSceneSize.x + x;
      if (t.albedo[i * 4 + 3] < 0.5f)
        continue; // sky carries no motion
      const float prevU = (static_cast<float>(x) + 0.5f) / static_cast<float>(kSceneSize.x) - t.motion[i * 4];
      const bool blended = TaaScene::absDiff(t.out, t.cur, i) > 0.0f;
      if (prevU > 1.03f || prevU < -0.03f) {
        ++offScreen;
        EXPECT_FALSE(blended) << "pixel " << x << "," << y << " reused off-screen history";
      } else if (prevU > 0.1f && prevU < 0.9f && blended) {
        ++onScreenBlended;
      }
    }
  EXPECT_GT(offScreen, 50);
  EXPECT_GT(onScreenBlended, 1000);
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::testing
