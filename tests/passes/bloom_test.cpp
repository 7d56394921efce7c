// Bloom tests on synthetic HDR images through a bare graph: a bright block spreads symmetrically and
// falls off with distance, the chain conserves energy, the default intensity is a small lerp; and
// the chain from 1/4 res (quality low) against a CPU 4x4 box; and the TAA -> bloom chain runs before the
// composite (which mixes it in) in the Renderer with zero GL errors.
#include "lighting_scene.h"

#include "passes/bloom.h"
#include "passes/taa.h"
#include "sky_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace terranaut::testing {
namespace {

namespace rg = render_graph;
constexpr int kN = 256;

float& at(std::vector<float>& img, int x, int y, int c = 0) {
  return img[(static_cast<std::size_t>(y) * kN + x) * 4 + c];
}
float at(const std::vector<float>& img, int x, int y) {
  return img[(static_cast<std::size_t>(y) * kN + x) * 4];
}

// Runs Bloom over an RGBA float image (kN x kN), returns the new HDR.
std::vector<float> runBloom(const std::vector<float>& in, passes::BloomSettings settings) {
  gl::Texture hdr({GL_TEXTURE_2D, GL_RGBA16F, kN, kN, 1, 1}, "test.hdr");
  hdr.upload(0, GL_RGBA, GL_FLOAT, in.data());
  rg::GlBackend backend(false);
  rg::GraphRuntime runtime(backend, rg::RuntimeOptions{rg::TimingMode::Off});
  passes::Bloom bloom(shaderLoader(), settings);
  rg::RenderGraph graph(runtime);
  const rg::TextureHandle src = graph.importTexture("hdr", hdr.desc(), hdr.id());
  const rg::TextureHandle bloomed = bloom.mix(graph, src, bloom.add(graph, src));
  std::vector<float> out(in.size(), -1.0f);
  struct Data {
    rg::TextureHandle t;
  };
  graph.addPass<Data>(
      "readback",
      [&](rg::PassBuilder& b, Data& d) {
        d.t = b.read(bloomed, rg::Usage::HostRead);
        b.sideEffect();
      },
      [dst = out.data(), bytes = out.size() * sizeof(float)](const Data& d, rg::PassResources& res) {
        glGetTextureImage(res.texture(d.t), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(bytes), dst);
      });
  graph.execute();
  return out;
}

double meanRgb(const std::vector<float>& img) {
  double s = 0.0;
  for (std::size_t i = 0; i < img.size(); i += 4)
    s += img[i] + img[i + 1] + img[i + 2];
  return s / (img.size() / 4 * 3);
}

std::vector<float> brightBlock() {
  // 2x2 texels around the image centre: the chain's grids are all mirror-symmetric about it, which a
  // single texel is not (it sits half a texel off every coarser grid).
  std::vector<float> img(kN * kN * 4, 0.0f);
  for (int y = kN / 2 - 1; y <= kN / 2; ++y)
    for (int x = kN / 2 - 1; x <= kN / 2; ++x)
      for (int c = 0; c < 3; ++c)
        at(img, x, y, c) = 500.0f;
  return img;
}

TEST(Bloom, BrightBlockSpreadsSymmetricallyAndFallsOff) {
  REQUIRE_GL();
  passes::BloomSettings s;
  s.intensity = 1.0f;
  std::vector<float> out = runBloom(brightBlock(), s);
  const float peak = at(out, kN / 2, kN / 2);
  ASSERT_GT(peak, 0.0f);
  float worst = 0.0f;
  for (int y = 0; y < kN; ++y)
    for (int x = 0; x < kN; ++x) {
      const float v = at(out, x, y);
      worst = std::max({worst, std::abs(v - at(out, kN - 1 - x, y)), std::abs(v - at(out, x, kN - 1 - y)),
                        std::abs(v - at(out, y, x))});
    }
  EXPECT_LT(worst, 1e-3f * peak) << "mirror / transpose asymmetry";
  // Spread: energy reaches far beyond the block, decreasing outward along the axis.
  float prev = at(out, kN / 2, kN / 2);
  for (int d = 2; d <= 64; d *= 2) {
    const float v = at(out, kN / 2 + d, kN / 2);
    EXPECT_GT(v, 0.0f) << "distance " << d;
    EXPECT_LT(v, prev) << "distance " << d;
    prev = v;
  }
  EXPECT_NO_GL_ERRORS();
}

TEST(Bloom, ChainConservesEnergy) {
  REQUIRE_GL();
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 2.0f);
  std::vector<float> img(kN * kN * 4, 1.0f);
  for (std::size_t i = 0; i < img.size(); ++i)
    if (i % 4 != 3)
      img[i] = u(rng);
  passes::BloomSettings s;
  s.intensity = 1.0f;
  s.karis = false;
  const double in = meanRgb(img);
  EXPECT_NEAR(meanRgb(runBloom(img, s)) / in, 1.0, 0.01);
  // The Karis average trades a little energy for firefly suppression: bounded, and a loss.
  s.karis = true;
  const double karis = meanRgb(runBloom(img, s)) / in;
  EXPECT_LT(karis, 1.0);
  EXPECT_GT(karis, 0.95); // values in [0, 2]: 1/(1+luma) weights stay within a factor of 3
  // A lone bright block keeps its energy without Karis too (mean over the whole image).
  s.karis = false;
  EXPECT_NEAR(meanRgb(runBloom(brightBlock(), s)) / meanRgb(brightBlock()), 1.0, 0.01);
  EXPECT_NO_GL_ERRORS();
}

TEST(Bloom, DefaultIntensityIsASmallLerp) {
  REQUIRE_GL();
  passes::BloomSettings full;
  full.intensity = 1.0f;
  const std::vector<float> img = brightBlock();
  const std::vector<float> bloom = runBloom(img, full);
  const std::vector<float> mixed = runBloom(img, passes::BloomSettings{});
  const float k = passes::BloomSettings{}.intensity;
  for (int x : {kN / 2, kN / 2 + 3, kN / 2 + 20}) {
    const float want = (1.0f - k) * at(img, x, kN / 2) + k * at(bloom, x, kN / 2);
    EXPECT_NEAR(at(mixed, x, kN / 2), want, 2e-3f * std::max(1.0f, want)) << x;
  }
  EXPECT_NO_GL_ERRORS();
}

// The low preset's chain from 1/4 res: the first level (maxLevels 1: the chain is that level) against
// a CPU Karis-weighted 4x4 box (glsl/post/bloom_down.comp.glsl BOX4), and the whole chain still
// conserves energy and spreads a bright block.
TEST(Bloom, QuarterStartFirstLevelIsAKarisWeighted4x4Box) {
  REQUIRE_GL();
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 3.0f);
  std::vector<float> img(kN * kN * 4, 1.0f);
  for (std::size_t i = 0; i < img.size(); ++i)
    if (i % 4 != 3)
      img[i] = u(rng);
  gl::Texture hdr({GL_TEXTURE_2D, GL_RGBA16F, kN, kN, 1, 1}, "test.hdr");
  hdr.upload(0, GL_RGBA, GL_FLOAT, img.data());
  // The reference reads the fp16 values the GPU sees.
  const std::vector<float> src = readRgba32f(hdr.id(), kN, kN);
  rg::GlBackend backend(false);
  rg::GraphRuntime runtime(backend, rg::RuntimeOptions{rg::TimingMode::Off});
  passes::BloomSettings s;
  s.quarterStart = true;
  s.maxLevels = 1;
  passes::Bloom bloom(shaderLoader(), s);
  constexpr int kQ = kN / 4;
  std::vector<float> chain(kQ * kQ * 4, -1.0f);
  {
    rg::RenderGraph graph(runtime);
    const passes::BloomData b = bloom.add(graph, graph.importTexture("hdr", hdr.desc(), hdr.id()));
    ASSERT_EQ(graph.desc(b.chain).width, kQ);
    struct Data {
      rg::TextureHandle t;
    };
    graph.addPass<Data>(
        "readback",
        [&](rg::PassBuilder& pb, Data& d) {
          d.t = pb.read(b.chain, rg::Usage::HostRead);
          pb.sideEffect();
        },
        [&chain](const Data& d, rg::PassResources& res) {
          glGetTextureImage(res.texture(d.t), 0, GL_RGBA, GL_FLOAT,
                            static_cast<GLsizei>(chain.size() * sizeof(float)), chain.data());
        });
    graph.execute();
  }
  auto px = [&](int x, int y, int c) { return src[(static_cast<std::size_t>(y) * kN + x) * 4 + c]; };
  for (int qy = 0; qy < kQ; ++qy)
    for (int qx = 0; qx < kQ; ++qx) {
      glm::vec3 sum(0.0f);
      float wsum = 0.0f;
      for (int quad = 0; quad < 4; ++quad) {
        const int x0 = 4 * qx + 2 * (quad & 1), y0 = 4 * qy + 2 * (quad >> 1);
        glm::vec3 box(0.0f);
        for (int c = 0; c < 3; ++c)
          box[c] = 0.25f * (px(x0, y0, c) + px(x0 + 1, y0, c) + px(x0, y0 + 1, c) + px(x0 + 1, y0 + 1, c));
        const float w = 1.0f / (1.0f + glm::dot(box, glm::vec3(0.2126f, 0.7152f, 0.0722f)));
        sum += box * w;
        wsum += w;
      }
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(chain[(static_cast<std::size_t>(qy) * kQ + qx) * 4 + c], sum[c] / wsum, 4e-3f)
            << qx << "," << qy << " channel " << c;
    }
  // The full chain from 1/4: energy kept without Karis, and a bright block still spreads and falls off.
  s.maxLevels = 3;
  s.karis = false;
  s.intensity = 1.0f;
  EXPECT_NEAR(meanRgb(runBloom(img, s)) / meanRgb(img), 1.0, 0.01);
  const std::vector<float> out = runBloom(brightBlock(), s);
  float prev = at(out, kN / 2, kN / 2);
  for (int d = 4; d <= 32; d *= 2) {
    const float v = at(out, kN / 2 + d, kN / 2);
    EXPECT_GT(v, 0.0f) << "distance " << d;
    EXPECT_LT(v, prev) << "distance " << d;
    prev = v;
  }
  EXPECT_NO_GL_ERRORS();
}

TEST(Bloom, TaaThenBloomRunBeforeTheComposite) {
  REQUIRE_GL();
  passes::RendererOptions o = LightingScene::makeOptions();
  o.jitter = true;
  o.features.taa = true;
  o.features.bloom = true;
  LightingScene s(kSceneSize, o);
  s.render();
  s.render();
  const std::vector<std::string> order = s.renderer.lastExecutionOrder();
  auto pos = [&](const char* name) { return std::find(order.begin(), order.end(), name) - order.begin(); };
  EXPECT_LT(pos("TAA"), pos("Bloom.downsample"));
  EXPECT_LT(pos("Bloom.downsample"), pos("Bloom.upsample"));
  EXPECT_LT(pos("Bloom.upsample"), pos("Composite")); // the composite mixes the chain in
  EXPECT_LT(pos("Composite"), static_cast<std::ptrdiff_t>(order.size()));
  EXPECT_EQ(pos("Bloom.mix"), static_cast<std::ptrdiff_t>(order.size())) << "no full-res bloomed HDR";
  // The debug views show the HDR with the bloom mixed in, as before the fold.
  s.render(passes::DebugView::Lit);
  const std::vector<std::string> debug = s.renderer.lastExecutionOrder();
  EXPECT_NE(std::find(debug.begin(), debug.end(), "Bloom.mix"), debug.end());
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::testing
