// TileClassify (src/passes/tile_classify.h): the GPU kernel's sky and geometry tile lists equal the CPU
// reference as sets (atomic appends come in any order) on all-sky, all-geometry, mixed and odd-sized
// depth images; and the frame with the Sky and DeferredLighting passes dispatched over the lists (and
// Clouds.composite over Clouds.tiles' list, tests/passes/overlay_tiles_test.cpp) is byte-equal to the
// whole-target dispatches at the low and high presets' set-ups.
#include "lighting_scene.h"
#include "tile_list_readback.h"

#include "app/image_diff.h"
#include "common/test_paths.h"
#include "passes/quality.h"
#include "passes/tile_classify.h"
#include "planet/world_layout.h"
#include "render_graph/gl_backend.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace terranaut::testing {
namespace {

using namespace terranaut::passes;
namespace rg = terranaut::render_graph;

// Classifies a depth image on the GPU (GL_DEPTH_COMPONENT32F, as the G-buffer's) and reads both lists back.
TileClasses classifyOnGpu(const std::vector<float>& depth, int w, int h) {
  gl::Texture tex({GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, w, h, 1, 1}, "test.depth");
  tex.upload(0, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  TileClassifyPass pass(shaderLoader());
  std::vector<std::uint32_t> sky, geometry;
  rg::ImmediateGraph graph;
  graph.run([&](rg::RenderGraph& g) {
    const TileListData lists = pass.add(g, g.importTexture("depth", tex.desc(), tex.id()));
    addTileListReadback(g, "readback.sky", lists.sky, {w, h}, sky);
    addTileListReadback(g, "readback.geometry", lists.geometry, {w, h}, geometry);
  });
  return {checkedTileList(sky), checkedTileList(geometry)};
}

struct DepthCase {
  const char* name;
  int w, h;
  int pattern; // 0 all sky, 1 all geometry, 2 a disc of geometry with scattered sky texels, 3 one texel each
};

std::vector<float> makeDepth(const DepthCase& c) {
  std::vector<float> d(static_cast<std::size_t>(c.w) * c.h, 0.0f);
  std::mt19937 rng(1234);
  for (int y = 0; y < c.h; ++y)
    for (int x = 0; x < c.w; ++x) {
      float& v = d[static_cast<std::size_t>(y) * c.w + x];
      const float r = std::hypot(x - 0.4f * c.w, y - 0.6f * c.h);
      switch (c.pattern) {
      case 1:
        v = 0.25f;
        break;
      case 2:
        v = r < 0.35f * std::min(c.w, c.h) ? 0.5f : 0.0f;
        if (rng() % 97 == 0) // lone sky texels inside, lone geometry texels outside: mixed tiles
          v = v == 0.0f ? 1e-6f : 0.0f;
        break;
      case 3:
        v = (x == c.w - 1 && y == c.h - 1) ? 0.75f : 0.0f; // only the last (partial) tile has geometry
        break;
      default:
        break;
      }
    }
  return d;
}

class TileClassifyGpu : public ::testing::TestWithParam<DepthCase> {};

TEST_P(TileClassifyGpu, ListsEqualTheCpuReferenceAsSets) {
  REQUIRE_GL();
  const DepthCase c = GetParam();
  const std::vector<float> depth = makeDepth(c);
  const TileClasses want = classifyTilesReference(depth, c.w, c.h);
  const TileClasses got = classifyOnGpu(depth, c.w, c.h);
  EXPECT_EQ(got.sky, want.sky) << "GPU " << show(got.sky) << "\nCPU " << show(want.sky);
  EXPECT_EQ(got.geometry, want.geometry) << "GPU " << show(got.geometry) << "\nCPU " << show(want.geometry);
  const glm::ivec2 grid = tileGrid({c.w, c.h});
  const std::size_t all = static_cast<std::size_t>(grid.x) * grid.y;
  switch (c.pattern) { // the reference itself, on the cases whose answer is known
  case 0:
    EXPECT_EQ(want.sky.size(), all);
    EXPECT_TRUE(want.geometry.empty());
    break;
  case 1:
    EXPECT_TRUE(want.sky.empty());
    EXPECT_EQ(want.geometry.size(), all);
    break;
  case 2:
    EXPECT_GT(want.sky.size() + want.geometry.size(), all); // some tiles are mixed
    EXPECT_LT(want.geometry.size(), all);
    break;
  case 3:
    EXPECT_EQ(want.sky.size(), all);
    EXPECT_EQ(want.geometry, std::vector<glm::ivec2>{grid - 1});
    break;
  default:
    break;
  }
  EXPECT_NO_GL_ERRORS();
}

INSTANTIATE_TEST_SUITE_P(Depths, TileClassifyGpu,
                         ::testing::Values(DepthCase{"AllSky", 64, 48, 0},
                                           DepthCase{"AllGeometry", 64, 48, 1},
                                           DepthCase{"Mixed", 101, 67, 2}, DepthCase{"MixedSmall", 9, 17, 2},
                                           DepthCase{"LastTexelOnly", 37, 23, 3}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(TileClassifyReference, RejectsAMismatchedSize) {
  EXPECT_THROW(classifyTilesReference(std::vector<float>(10), 3, 3), std::invalid_argument);
}

// The lighting scene at a preset's set-up (TAA off: frames compare exactly), tile lists on or off.
RendererOptions presetOptions(Quality quality, bool tiles) {
  const QualitySettings q = qualitySettings(quality);
  RendererOptions o = LightingScene::makeOptions();
  o.features = {.sky = true, .gtao = q.gtao, .clouds = true, .taa = false, .bloom = true};
  o.cascades.count = q.shadowCascades;
  if (q.shadowWorldFit)
    o.cascades.worldRadius = 20.0f + planet::kShadowBoundAltitude;
  o.shadowPcfSide = q.shadowPcfSide;
  o.atmosphereHeight = planet::kAtmosphereHeight;
  o.atmosphereEarthKm = planet::kAtmosphereEarthKm;
  o.atmosphereQuality = q.atmosphere;
  o.skyQuality = q.sky;
  o.gtao = q.gtaoSettings;
  o.clouds.quality = q.clouds;
  o.bloom = q.bloom;
  o.renderScale = q.renderScale;
  o.tileClassify = tiles;
  return o;
}

class TileClassifyFrame : public ::testing::TestWithParam<Quality> {};

TEST_P(TileClassifyFrame, IsByteEqualToTheWholeTargetDispatches) {
  REQUIRE_GL();
  LightingScene tiled(kSceneSize, presetOptions(GetParam(), true));
  LightingScene whole(kSceneSize, presetOptions(GetParam(), false));
  for (int frame = 0; frame < 2; ++frame) { // the first frame bakes the IBL; the second is a steady one
    const app::Image a = tiled.render(), b = whole.render();
    const auto dir = outputDir() / "tile_classify";
    std::filesystem::create_directories(dir);
    const std::string name = std::string(qualityName(GetParam())) + "." + std::to_string(frame);
    app::writePng(dir / (name + ".tiled.png"), a);
    app::writePng(dir / (name + ".whole.png"), b);
    const auto m = app::compareImages(a, b, {0, false});
    ASSERT_TRUE(m);
    EXPECT_EQ(m->maxAbs, 0) << m->pixelsOver << " pixels differ (" << name << ")";
  }
  const auto passes = tiled.renderer.lastExecutionOrder();
  const auto at = [&](const char* n) { return std::find(passes.begin(), passes.end(), n) - passes.begin(); };
  EXPECT_LT(at("TileClassify"), at("Sky"));
  EXPECT_LT(at("Sky"), at("DeferredLighting"));
  EXPECT_LT(at("DeferredLighting"), static_cast<std::ptrdiff_t>(passes.size()));
  EXPECT_LT(at("Clouds.march"), at("Clouds.tiles")); // the cloud composite over its own list
  EXPECT_LT(at("Clouds.tiles"), at("Clouds.composite"));
  EXPECT_LT(at("Clouds.composite"), static_cast<std::ptrdiff_t>(passes.size()));
  const auto wholePasses = whole.renderer.lastExecutionOrder();
  EXPECT_EQ(std::find(wholePasses.begin(), wholePasses.end(), "TileClassify"), wholePasses.end());
  EXPECT_EQ(std::find(wholePasses.begin(), wholePasses.end(), "Clouds.tiles"), wholePasses.end());
  EXPECT_NO_GL_ERRORS();
}

INSTANTIATE_TEST_SUITE_P(Presets, TileClassifyFrame, ::testing::Values(Quality::Low, Quality::High),
                         [](const auto& info) { return std::string(qualityName(info.param)); });

} // namespace
} // namespace terranaut::testing
