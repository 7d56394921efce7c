// Auto-exposure: the GPU histogram equals the CPU reference bin for bin (every pixel, or every Nth per
// axis), the GPU metering matches the CPU one, strided metering stays within a tolerance of the full
// one on a lit scene, and the renderer's exposure converges within the frame count tau predicts.
#include "lighting_scene.h"

#include "common/test_paths.h"

#include "passes/exposure_pass.h"
#include "passes/exposure_reference.h"
#include "render_graph/gl_backend.h"

#include <glm/gtc/packing.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

namespace terranaut::testing {
namespace {

using namespace terranaut::passes;

TEST(ExposureReference, BinRule) {
  EXPECT_EQ(luminanceBin(1.0f, 1.0f, 1.0f), (0 - kMinLog2Lum) * 16); // log2(1) = 0, first sub-bin
  EXPECT_EQ(luminanceBin(0.0f, 0.0f, 0.0f), 0);
  EXPECT_EQ(luminanceBin(-1.0f, -1.0f, -1.0f), 0);
  EXPECT_EQ(luminanceBin(1e-6f, 1e-6f, 1e-6f), 0);
  EXPECT_EQ(luminanceBin(1e6f, 1e6f, 1e6f), kHistogramBins - 1);
  EXPECT_EQ(luminanceBin(2.0f, 2.0f, 2.0f), luminanceBin(1.0f, 1.0f, 1.0f) + 16); // one octave = 16 bins
  EXPECT_NEAR(binLog2Luminance(luminanceBin(1.5f, 1.5f, 1.5f)), std::log2(1.5f), 1.0f / 16.0f);
}

TEST(ExposureReference, ConvergenceFrameCountMatchesIteration) {
  const float dt = 1.0f / 30.0f, tau = 1.1f;
  for (float start : {0.8f, 1.5f, 2.6f}) {
    const float target = 1.1f;
    const int n = framesToConverge(start, target, 0.02f, dt, tau);
    float e = start;
    for (int i = 0; i < n; ++i)
      e = adaptExposure(e, target, dt, tau);
    EXPECT_LE(std::abs(e - target), 0.02f + 1e-5f);
    if (n > 0) {
      float before = start;
      for (int i = 0; i < n - 1; ++i)
        before = adaptExposure(before, target, dt, tau);
      EXPECT_GT(std::abs(before - target), 0.02f - 1e-5f);
    }
  }
}

// Each histogram thread bins several texels and merges runs of equal bins (histogram.comp.glsl):
// random texels (runs of one) and flat 8x8 blocks (long runs, crossing thread strides) must both give
// the CPU histogram exactly. The size is not a multiple of the group's tile: edge groups are partial.
enum class HistogramImage { RandomTexels, FlatBlocks };

void expectGpuHistogramEqualsCpu(HistogramImage kind, int stride = 1) {
  constexpr int kW = 203, kH = 117;
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> logLum(-12.0f, 8.0f), tint(0.2f, 1.0f);
  std::vector<std::uint16_t> half(kW * kH * 4);
  std::vector<float> values(kW * kH * 4);
  std::vector<float> blockLum((kW / 8 + 1) * (kH / 8 + 1));
  for (float& l : blockLum)
    l = std::exp2(logLum(rng));
  for (int i = 0; i < kW * kH; ++i) {
    const int x = i % kW, y = i / kW;
    float l = (i % 37 == 0) ? 0.0f : std::exp2(logLum(rng));
    if (kind == HistogramImage::FlatBlocks)
      l = blockLum[(y / 8) * (kW / 8 + 1) + x / 8];
    for (int c = 0; c < 3; ++c) {
      half[i * 4 + c] = glm::packHalf1x16(kind == HistogramImage::FlatBlocks ? l : l * tint(rng));
      values[i * 4 + c] = glm::unpackHalf1x16(half[i * 4 + c]); // what the GPU will see
    }
    half[i * 4 + 3] = glm::packHalf1x16(1.0f);
    values[i * 4 + 3] = 1.0f;
  }
  gl::Texture hdr({GL_TEXTURE_2D, GL_RGBA16F, kW, kH, 1, 1}, "test.hdr");
  hdr.upload(0, GL_RGBA, GL_HALF_FLOAT, half.data());

  AutoExposurePass pass(shaderLoader());
  pass.reset(1.5f);
  render_graph::GlBackend backend(false);
  render_graph::GraphRuntime runtime(backend, {render_graph::TimingMode::Off});
  ExposureSettings settings;
  settings.dt = 1.0f / 60.0f;
  settings.metering.stride = stride;
  {
    render_graph::RenderGraph graph(runtime);
    const auto h = graph.importTexture("hdr", hdr.desc(), hdr.id());
    pass.add(graph, h, settings);
    graph.execute();
  }
  const std::vector<std::uint32_t> gpu = pass.readHistogram();
  const std::vector<std::uint32_t> cpu = luminanceHistogram(values, kW, kH, stride);
  ASSERT_EQ(gpu.size(), cpu.size());
  std::uint64_t total = 0;
  for (int b = 0; b < kHistogramBins; ++b) {
    EXPECT_EQ(gpu[b], cpu[b]) << "bin " << b;
    total += gpu[b];
  }
  EXPECT_EQ(total, static_cast<std::uint64_t>((kW + stride - 1) / stride) * ((kH + stride - 1) / stride));

  const ExposureState st = pass.readState();
  const float target = targetExposure(cpu, settings.metering, 1.5f);
  EXPECT_NEAR(st.target, target, 1e-4f);
  EXPECT_NEAR(st.exposure, adaptExposure(1.5f, target, settings.dt, settings.metering.tau), 1e-4f);
  EXPECT_EQ(st.frames, 1u);
  EXPECT_NO_GL_ERRORS();
}

TEST(AutoExposureGpu, HistogramEqualsCpuReferenceBinForBin) {
  REQUIRE_GL();
  expectGpuHistogramEqualsCpu(HistogramImage::RandomTexels);
}

TEST(AutoExposureGpu, HistogramWithLongRunsEqualsCpuReference) {
  REQUIRE_GL();
  expectGpuHistogramEqualsCpu(HistogramImage::FlatBlocks);
}

// The low preset's strided metering (every 2nd pixel per axis; odd sizes end on a metered pixel).
TEST(AutoExposureGpu, StridedHistogramEqualsCpuReference) {
  REQUIRE_GL();
  expectGpuHistogramEqualsCpu(HistogramImage::RandomTexels, 2);
  expectGpuHistogramEqualsCpu(HistogramImage::FlatBlocks, 3);
}

// Metering a quarter of the pixels (MeteringParams::stride 2, the low preset) moves the metered
// luminance of a lit scene with sky by a few hundredths of a stop at most; the full histogram's
// metering is the reference. The scene's HDR is read back and metered on the CPU, both ways.
TEST(AutoExposureGpu, StridedMeteringStaysWithinTolerance) {
  REQUIRE_GL();
  for (const glm::ivec2 size : {glm::ivec2(448, 252), glm::ivec2(179, 101)}) {
    passes::RendererOptions o = LightingScene::makeOptions();
    o.features.sky = true;
    o.atmosphereQuality.aerialLut = true; // as the low preset: hazed in the lighting, so the lit HDR
                                          // is the frame's last version of it (no in-place pass after)
    LightingScene s(size, o);
    std::vector<float> lit(static_cast<std::size_t>(size.x) * size.y * 4);
    s.renderer.setReadback([&lit](render_graph::RenderGraph& g, const passes::FrameResources& f) {
      struct Data {
        render_graph::TextureHandle t;
      };
      g.addPass<Data>(
          "ExposureTest.readback",
          [&](render_graph::PassBuilder& b, Data& d) {
            d.t = b.read(f.hdrLit, render_graph::Usage::HostRead);
            b.sideEffect();
          },
          [dst = lit.data(), bytes = lit.size() * sizeof(float)](const Data& d,
                                                                 render_graph::PassResources& res) {
            glGetTextureImage(res.texture(d.t), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(bytes), dst);
          });
    });
    s.render();
    const MeteringParams m;
    float full = 0.0f, strided = 0.0f;
    ASSERT_TRUE(meteredLog2Luminance(luminanceHistogram(lit, size.x, size.y, 1), m, full));
    ASSERT_TRUE(meteredLog2Luminance(luminanceHistogram(lit, size.x, size.y, 2), m, strided));
    EXPECT_NEAR(strided, full, 0.025f) << size.x << "x" << size.y; // stops
    // The GPU meters what the reference meters: the renderer's stride-1 state is the full histogram's.
    EXPECT_NEAR(s.renderer.readExposure().meteredLog2Lum, full, 1e-4f);
  }
  EXPECT_NO_GL_ERRORS();
}

// The per-thread texel count is written in GLSL (exposure_layout.glsl) and mirrored in C++ for the
// dispatch size: the two must agree, or part of the image goes unmetered.
TEST(ExposureReference, LayoutConstantsMatchTheGlslInclude) {
  std::ifstream f(sourceDir() / "glsl/exposure/exposure_layout.glsl");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string glsl = ss.str();
  auto constant = [&](const std::string& name) {
    std::smatch m;
    const bool found = std::regex_search(glsl, m, std::regex("const int " + name + R"(\s*=\s*(-?\d+);)"));
    EXPECT_TRUE(found) << name;
    return found ? std::stoi(m[1]) : 0;
  };
  EXPECT_EQ(constant("kHistogramBins"), kHistogramBins);
  EXPECT_EQ(constant("kMinLog2Lum"), kMinLog2Lum);
  EXPECT_EQ(constant("kHistogramTexelsPerThread"), kHistogramTexelsPerThread);
}

TEST(AutoExposureGpu, FixedExposureLocks) {
  REQUIRE_GL();
  LightingScene s({64, 36});
  s.inputs.autoExposure = false;
  s.inputs.fixedExposure = 1.5f;
  s.renderer.resetExposure(2.2f);
  s.render();
  EXPECT_FLOAT_EQ(s.renderer.readExposure().exposure, 1.5f);
  EXPECT_NO_GL_ERRORS();
}

// After a scene change (sun 4x brighter) the exposure reaches the new metered target within
// framesToConverge(start, target, 0.02, dt, tau) frames, and not much earlier (it adapts, not snaps).
TEST(AutoExposureGpu, ConvergesWithinTauPredictedFrames) {
  REQUIRE_GL();
  LightingScene s({96, 54});
  s.inputs.autoExposure = true;
  s.inputs.dt = 1.0f / 30.0f;
  const float tau = s.renderer.options().metering.tau;
  for (int i = 0; i < 160; ++i)
    s.render(); // settle on scene A
  const ExposureState a = s.renderer.readExposure();
  EXPECT_NEAR(a.exposure, a.target, 0.02f);

  s.inputs.sunIntensity *= 4.0f; // the scene change
  s.render();
  const ExposureState first = s.renderer.readExposure();
  const float target = first.target;
  ASSERT_GT(std::abs(a.exposure - target), 0.2f) << "the scene change must move the target";
  const int n = framesToConverge(a.exposure, target, 0.02f, s.inputs.dt, tau);
  ASSERT_GT(n, 4);
  std::vector<float> exposures{first.exposure};
  for (int i = 1; i < n; ++i) {
    s.render();
    exposures.push_back(s.renderer.readExposure().exposure);
    EXPECT_NEAR(s.renderer.readExposure().target, target, 1e-3f) << "static scene, constant target";
  }
  EXPECT_LE(std::abs(exposures.back() - target), 0.02f) << "after " << n << " frames";
  EXPECT_GT(std::abs(exposures[static_cast<std::size_t>(n / 2)] - target), 0.02f) << "adapts gradually";
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::testing
