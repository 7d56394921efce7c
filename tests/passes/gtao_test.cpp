// GTAO tests: analytic G-buffers (plane, floor/wall crease, sky) rendered on the CPU and fed to the
// pass through a bare graph; plus the AO debug-view golden on the fixed lighting scene.
#include "lighting_scene.h"
#include "sky_test_util.h"

#include "common/golden.h"
#include "passes/gtao.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace terranaut::testing {
namespace {

namespace rg = render_graph;
constexpr int kW = 160, kH = 96;

glm::vec2 octEncode(glm::vec3 n) { // mirror of glsl/lib/octahedral.glsl
  n /= std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
  if (n.z >= 0.0f)
    return {n.x, n.y};
  return {(1.0f - std::abs(n.y)) * (n.x >= 0.0f ? 1.0f : -1.0f),
          (1.0f - std::abs(n.x)) * (n.y >= 0.0f ? 1.0f : -1.0f)};
}

struct Hit {
  glm::vec3 pos, normal;
  int surface; // 0 floor, 1 wall
};
// Floor y = 0 everywhere; optional wall z = wallZ (facing +z) up to wallTop.
std::optional<Hit> trace(glm::vec3 o, glm::vec3 d, std::optional<float> wallZ, float wallTop) {
  std::optional<Hit> best;
  float bestT = 1e30f;
  if (d.y < 0.0f) {
    const float t = -o.y / d.y;
    const glm::vec3 p = o + d * t;
    if (!wallZ || p.z > *wallZ)
      best = Hit{p, {0, 1, 0}, 0}, bestT = t;
  }
  if (wallZ && d.z < 0.0f) {
    const float t = (*wallZ - o.z) / d.z;
    const glm::vec3 p = o + d * t;
    if (t < bestT && p.y >= 0.0f && p.y <= wallTop)
      best = Hit{p, {0, 0, 1}, 1};
  }
  return best;
}

struct AoResult {
  std::vector<float> ao;
  std::vector<std::optional<Hit>> hits;
};

// Renders the analytic scene's depth + normal, runs Gtao through a graph, reads the AO back.
AoResult runGtao(glm::vec3 cam, glm::vec3 target, std::optional<float> wallZ, float wallTop,
                 passes::GtaoSettings settings = {}) {
  const passes::ViewUniforms v =
      makeView(cam, glm::normalize(target - cam), {0, 1, 0}, {0, 1, 0}, kW, kH, 20.0f, glm::radians(60.0f));
  AoResult r;
  std::vector<float> depth(kW * kH, 0.0f);
  std::vector<glm::vec2> normal(kW * kH, glm::vec2(0.0f));
  const glm::mat4 inv = glm::inverse(v.viewProj);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const glm::vec2 ndc = (glm::vec2(x, y) + 0.5f) / glm::vec2(kW, kH) * 2.0f - 1.0f;
      const glm::vec4 n = inv * glm::vec4(ndc, 1.0f, 1.0f);
      const std::optional<Hit> h = trace(cam, glm::normalize(glm::vec3(n) / n.w - cam), wallZ, wallTop);
      r.hits.push_back(h);
      if (!h)
        continue;
      const glm::vec4 c = v.viewProj * glm::vec4(h->pos, 1.0f);
      depth[y * kW + x] = c.z / c.w;
      normal[y * kW + x] = octEncode(h->normal);
    }
  gl::Texture depthTex({GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, kW, kH, 1, 1}, "test.depth");
  depthTex.upload(0, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  gl::Texture normalTex({GL_TEXTURE_2D, GL_RG16F, kW, kH, 1, 1}, "test.normal");
  normalTex.upload(0, GL_RG, GL_FLOAT, normal.data());
  gl::Buffer ubo(gl::BufferDesc{sizeof(v), GL_DYNAMIC_STORAGE_BIT, &v, "test.view"});
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo.id());

  rg::GlBackend backend(false);
  rg::GraphRuntime runtime(backend, rg::RuntimeOptions{rg::TimingMode::Off});
  passes::Gtao gtao(shaderLoader(), settings);
  rg::RenderGraph graph(runtime);
  passes::GBufferData g;
  g.depth = graph.importTexture("depth", depthTex.desc(), depthTex.id());
  g.normal = graph.importTexture("normal", normalTex.desc(), normalTex.id());
  const passes::AoData ao = gtao.add(graph, g, passes::FrameInputs{});
  struct Data {
    rg::TextureHandle ao;
  };
  r.ao.assign(kW * kH, -1.0f);
  graph.addPass<Data>(
      "readback",
      [&](rg::PassBuilder& b, Data& d) {
        d.ao = b.read(ao.ao, rg::Usage::HostRead);
        b.sideEffect();
      },
      [out = r.ao.data()](const Data& d, rg::PassResources& res) {
        glGetTextureImage(res.texture(d.ao), 0, GL_RED, GL_FLOAT, kW * kH * sizeof(float), out);
      });
  graph.execute();
  return r;
}

TEST(Gtao, FlatPlaneIsUnoccluded) {
  REQUIRE_GL();
  const AoResult r = runGtao({0, 2, 4}, {0, 0, 1}, std::nullopt, 0.0f);
  double sum = 0.0;
  float lo = 1.0f;
  int n = 0;
  for (int i = 0; i < kW * kH; ++i) {
    ASSERT_TRUE(r.hits[i].has_value()) << "the camera must see only floor";
    sum += r.ao[i];
    lo = std::min(lo, r.ao[i]);
    ++n;
  }
  EXPECT_GT(sum / n, 0.97);
  EXPECT_GT(lo, 0.9f); // grazing far pixels sit lowest (~0.95): few directions for a peaked integrand
  EXPECT_NO_GL_ERRORS();
}

// The presets' game-scale settings (5-unit radius, power 2.2, issue 16) must not grey open ground:
// the darkening they add belongs to creases and feet only (tests/game/first_view_test.cpp).
TEST(Gtao, FlatPlaneStaysOpenAtThePresetSettings) {
  REQUIRE_GL();
  for (int q : {1, 2, 3}) {
    const AoResult r = runGtao({0, 2, 4}, {0, 0, 1}, std::nullopt, 0.0f, passes::GtaoSettings::forQuality(q));
    double sum = 0.0;
    for (int i = 0; i < kW * kH; ++i)
      sum += r.ao[i];
    EXPECT_GT(sum / (kW * kH), 0.95) << "quality " << q;
  }
  EXPECT_NO_GL_ERRORS();
}

TEST(Gtao, CreaseIsOccludedNearTheCornerOnly) {
  REQUIRE_GL();
  constexpr float kWallZ = -2.0f;
  const AoResult r = runGtao({0.3f, 2.2f, 3.0f}, {0, 0.6f, kWallZ}, kWallZ, 2.0f);
  double nearSum = 0.0, farSum = 0.0;
  int nearN = 0, farN = 0, sky = 0;
  for (int i = 0; i < kW * kH; ++i) {
    if (!r.hits[i]) {
      EXPECT_EQ(r.ao[i], 1.0f) << "sky pixel " << i;
      ++sky;
      continue;
    }
    const glm::vec3 p = r.hits[i]->pos;
    const float toCrease = r.hits[i]->surface == 0 ? p.z - kWallZ : p.y; // distance to the corner line
    if (toCrease < 0.25f)
      nearSum += r.ao[i], ++nearN;
    // Beyond the radius of the crease and of the wall's top edge (the floor sees no wall there).
    else if (toCrease > 2.0f && r.hits[i]->surface == 0)
      farSum += r.ao[i], ++farN;
  }
  ASSERT_GT(nearN, 50);
  ASSERT_GT(farN, 50);
  ASSERT_GT(sky, 50) << "the view must include sky above the wall";
  const double nearAo = nearSum / nearN, farAo = farSum / farN;
  EXPECT_LT(nearAo, 0.8) << "far " << farAo;
  EXPECT_GT(farAo, 0.95);
  EXPECT_NO_GL_ERRORS();
}

TEST(Gtao, LargerRadiusDarkensTheCreaseMore) {
  REQUIRE_GL();
  constexpr float kWallZ = -2.0f;
  auto meanNear = [&](float radius) {
    passes::GtaoSettings s;
    s.radius = radius;
    const AoResult r = runGtao({0.3f, 2.2f, 3.0f}, {0, 0.6f, kWallZ}, kWallZ, 2.0f, s);
    double sum = 0.0;
    int n = 0;
    for (int i = 0; i < kW * kH; ++i)
      if (r.hits[i] && r.hits[i]->surface == 0 && r.hits[i]->pos.z - kWallZ < 0.6f)
        sum += r.ao[i], ++n;
    return sum / std::max(n, 1);
  };
  EXPECT_LT(meanNear(1.5f), meanNear(0.3f) - 0.05);
  EXPECT_NO_GL_ERRORS();
}

TEST(Gtao, AoDebugViewGolden) {
  REQUIRE_GL();
  passes::RendererOptions o = LightingScene::makeOptions();
  o.features.gtao = true;
  LightingScene s(kSceneSize, o);
  const app::Image img = s.render(passes::DebugView::Ao);
  const auto order = s.renderer.lastExecutionOrder();
  EXPECT_NE(std::find(order.begin(), order.end(), "GTAO.upsample"), order.end());
  EXPECT_TRUE(matchesGolden("gtao_ao_view", img, {}, rendererTag()));
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::testing
