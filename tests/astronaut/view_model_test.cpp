// The --view-model scene end to end: goldens of the generated astronaut in every clip and of two
// Khronos samples, motion vectors on the moving model, the skinning pass in the frame graph, and the
// error (not a fallback figure) for a file that does not load.
#include "app/view_model_scene.h"
#include "astronaut/gpu/astronaut_renderer.h"
#include "common/gl_test_context.h"
#include "common/golden.h"
#include "common/test_paths.h"
#include "gl/debug_output.h"
#include "gl/readback.h"
#include "passes/render_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

namespace terranaut::testing {
namespace {

constexpr glm::ivec2 kSize{256, 256};

struct ViewModelFixture {
  explicit ViewModelFixture(const std::string& file, const std::string& clip = {},
                            std::optional<float> time = {}, app::DebugView view = app::DebugView::Final) {
    options.viewModel = file.empty() || file[0] == '/' ? file : (sourceDir() / file).string();
    options.clip = clip;
    options.time = time;
    options.view = view;
    scene = std::make_unique<app::ViewModelScene>(
        app::SceneContext{options, shaderLoader(), glEnv()->caps, glEnv()->backend, kSize, false});
  }
  app::Image render() {
    scene->render(kSize);
    app::Image img(kSize.x, kSize.y);
    img.rgba = gl::readTextureRgba8TopFirst(scene->outputTexture(), kSize.x, kSize.y);
    return img;
  }
  app::Options options;
  std::unique_ptr<app::ViewModelScene> scene;
};

struct GoldenCase {
  const char* name;
  const char* file;
  const char* clip;
  float time;
};
void PrintTo(const GoldenCase& c, std::ostream* os) {
  *os << c.name;
}

class ViewModelGolden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(ViewModelGolden, MatchesGolden) {
  REQUIRE_GL();
  const GoldenCase& c = GetParam();
  ViewModelFixture f(c.file, c.clip, c.time);
  const app::Image img = f.render();
  EXPECT_TRUE(matchesGolden(std::string("astronaut_") + c.name, img, {}, rendererTag()));
  EXPECT_NO_GL_ERRORS();
}

INSTANTIATE_TEST_SUITE_P(Clips, ViewModelGolden,
                         ::testing::Values(GoldenCase{"idle", "assets/astronaut.glb", "Idle", 0.8f},
                                           GoldenCase{"walk", "assets/astronaut.glb", "Walk", 0.25f},
                                           GoldenCase{"run", "assets/astronaut.glb", "Run", 0.2f},
                                           GoldenCase{"jump", "assets/astronaut.glb", "Jump", 0.45f},
                                           GoldenCase{"fox_walk", "tests/data/gltf/Fox.gltf", "Walk", 0.3f},
                                           GoldenCase{"rigged_figure", "tests/data/gltf/RiggedFigure.gltf",
                                                      "", 0.6f}),
                         [](const auto& info) { return std::string(info.param.name); });

// Reads the G-buffer's motion and albedo of every frame (a read-only pass after the frame).
struct GBufferProbe {
  std::vector<float> motion; // rg per pixel
  std::vector<std::uint8_t> albedo;
  void attach(passes::Renderer& r) {
    r.setReadback([this](render_graph::RenderGraph& graph, const passes::FrameResources& frame) {
      struct Data {
        render_graph::TextureHandle motion, albedo;
      };
      const passes::GBufferData g = frame.gbuffer;
      graph.addPass<Data>(
          "Test.readGBuffer",
          [&](render_graph::PassBuilder& b, Data& d) {
            d.motion = b.read(g.motion, render_graph::Usage::HostRead);
            d.albedo = b.read(g.albedo, render_graph::Usage::HostRead);
            b.sideEffect();
          },
          [this](const Data& d, render_graph::PassResources& res) {
            motion.resize(std::size_t(kSize.x) * kSize.y * 2);
            albedo.resize(std::size_t(kSize.x) * kSize.y * 4);
            glGetTextureImage(res.texture(d.motion), 0, GL_RG, GL_FLOAT,
                              GLsizei(motion.size() * sizeof(float)), motion.data());
            glGetTextureImage(res.texture(d.albedo), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(albedo.size()),
                              albedo.data());
          });
    });
  }
  // Pixels with |motion| above `eps` (UV units).
  int movingPixels(float eps) const {
    int n = 0;
    for (std::size_t i = 0; i + 1 < motion.size(); i += 2)
      if (std::hypot(motion[i], motion[i + 1]) > eps)
        ++n;
    return n;
  }
};

TEST(ViewModel, MotionVectorsOnTheAnimatedModelOnly) {
  REQUIRE_GL();
  ViewModelFixture f("assets/astronaut.glb", "Run"); // no --time: animates with the fixed step
  GBufferProbe probe;
  probe.attach(f.scene->renderer());
  platform::InputState input;
  f.render();
  EXPECT_EQ(probe.movingPixels(1e-5f), 0) << "first frame has no history";
  f.scene->step(input, 1.0 / 30.0);
  f.render();
  const int moving = probe.movingPixels(1e-4f);
  EXPECT_GT(moving, 200) << "the running figure's limbs move between frames";
  // Static camera and ground: no moving pixel is on the ground (albedo exactly the disc's grey 0.42).
  int movingGround = 0;
  for (std::size_t p = 0; p < probe.albedo.size() / 4; ++p) {
    const std::uint8_t* a = &probe.albedo[p * 4];
    const bool ground = a[0] == 107 && a[1] == 107 && a[2] == 107;
    if (ground && std::hypot(probe.motion[p * 2], probe.motion[p * 2 + 1]) > 1e-5f)
      ++movingGround;
  }
  EXPECT_EQ(movingGround, 0);
  // Freezing time: the same pose twice gives zero motion everywhere.
  ViewModelFixture frozen("assets/astronaut.glb", "Run", 0.3f);
  GBufferProbe still;
  still.attach(frozen.scene->renderer());
  frozen.render();
  frozen.render();
  EXPECT_GT(std::count_if(still.albedo.begin(), still.albedo.end(), [](std::uint8_t v) { return v > 0; }),
            1000);
  EXPECT_EQ(still.movingPixels(1e-5f), 0);
  EXPECT_NO_GL_ERRORS();
}

TEST(ViewModel, SkinningPassRunsBeforeShadowsAndGBuffer) {
  REQUIRE_GL();
  ViewModelFixture f("tests/data/gltf/Fox.gltf", "Walk", 0.3f);
  f.render();
  const std::vector<std::string> order = f.scene->renderer().lastExecutionOrder();
  const auto at = [&](const char* name) {
    return std::find(order.begin(), order.end(), name) - order.begin();
  };
  ASSERT_LT(at("Astronaut.skin"), std::ptrdiff_t(order.size()));
  EXPECT_LT(at("Astronaut.skin"), at("Shadow.cascade0"));
  EXPECT_LT(at("Astronaut.skin"), at("GBuffer"));
  EXPECT_NO_GL_ERRORS();
}

TEST(ViewModel, UnloadableFileIsAnErrorNamingTheFile) {
  REQUIRE_GL();
  const std::string missing = (outputDir() / "does_not_exist.glb").string();
  try {
    ViewModelFixture f(missing);
    FAIL() << "a view-model scene was built from a file that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does_not_exist.glb"), std::string::npos) << e.what();
  }
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::testing
