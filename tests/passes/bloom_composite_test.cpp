// The composite's bloom fold (glsl/post/bloom_mix.glsl in glsl/composite/composite.comp.glsl) against
// the unmerged path it replaced, Bloom.mix writing a bloomed HDR that the plain composite tonemaps:
// the same image at the render size and, within a small upsampling difference, at a lower render
// scale; and the bloom is really there (the comparison could see it missing or misweighted).
#include "common/gl_test_context.h"
#include "gl/debug_output.h"
#include "gl/readback.h"
#include "passes/bloom.h"
#include "passes/composite_pass.h"
#include "passes/exposure_reference.h"
#include "render_graph/gl_backend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

namespace terranaut::testing {
namespace {
namespace rg = render_graph;

enum class Path { Fold, Unmerged, NoBloom };

// A scene-like HDR: a sky-to-ground gradient with noise and a few bright highlights.
std::vector<float> sceneHdr(glm::ivec2 size) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> noise(0.8f, 1.2f);
  std::vector<float> img(static_cast<std::size_t>(size.x) * size.y * 4, 1.0f);
  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x) {
      float* px = &img[(static_cast<std::size_t>(y) * size.x + x) * 4];
      const float t = static_cast<float>(y) / static_cast<float>(size.y);
      const bool highlight = (x * 7 / size.x) % 2 == 1 && std::abs(y - size.y / 3) < 3;
      for (int c = 0; c < 3; ++c)
        px[c] = highlight ? 60.0f : (0.05f + 0.6f * t * (1.0f + 0.3f * static_cast<float>(c))) * noise(rng);
    }
  return img;
}

std::vector<std::uint8_t> composite(glm::ivec2 renderSize, glm::ivec2 outSize, Path path) {
  gl::Texture hdr({GL_TEXTURE_2D, GL_RGBA16F, renderSize.x, renderSize.y, 1, 1}, "test.hdr");
  hdr.upload(0, GL_RGBA, GL_FLOAT, sceneHdr(renderSize).data());
  gl::Texture out({GL_TEXTURE_2D, GL_RGBA8, outSize.x, outSize.y, 1, 1}, "test.output");
  passes::ExposureState state;
  state.exposure = 1.5f;
  gl::Buffer exposure(gl::BufferDesc{sizeof(state), GL_DYNAMIC_STORAGE_BIT, &state, "test.exposure"});
  rg::GlBackend backend(false);
  rg::GraphRuntime runtime(backend, rg::RuntimeOptions{rg::TimingMode::Off});
  passes::Bloom bloom(shaderLoader(), passes::BloomSettings{0.04f, 3, true}); // the low preset's chain
  passes::CompositePass pass(shaderLoader());
  rg::RenderGraph graph(runtime);
  passes::FrameResources f;
  f.hdr = graph.importTexture("hdr", hdr.desc(), hdr.id());
  f.exposure.exposure = graph.importBuffer("exposure", {sizeof(state)}, exposure.id());
  if (path != Path::NoBloom) {
    const passes::BloomData b = bloom.add(graph, f.hdr);
    if (path == Path::Fold)
      f.bloom = b;
    else
      f.hdr = bloom.mix(graph, f.hdr, b);
  }
  graph.present(
      pass.add(graph, passes::DebugView::Final, f, graph.importTexture("output", out.desc(), out.id()), {}));
  graph.execute();
  return gl::readTextureRgba8TopFirst(out.id(), outSize.x, outSize.y);
}

struct Diff {
  int max = 0;
  double mean = 0.0;
};
Diff diff(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  Diff d;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const int e = std::abs(int(a[i]) - int(b[i]));
    d.max = std::max(d.max, e);
    d.mean += e;
  }
  d.mean /= static_cast<double>(a.size());
  return d;
}

TEST(BloomComposite, FoldMatchesTheMixPassAtTheRenderSize) {
  REQUIRE_GL();
  const glm::ivec2 size{256, 144};
  const std::vector<std::uint8_t> fold = composite(size, size, Path::Fold);
  const Diff d = diff(fold, composite(size, size, Path::Unmerged));
  EXPECT_LE(d.max, 1) << "only the mixed HDR's half-float rounding may differ";
  EXPECT_LT(d.mean, 0.05);
  // The control: without the bloom the image is visibly different, so the comparison sees the bloom.
  const Diff none = diff(fold, composite(size, size, Path::NoBloom));
  EXPECT_GE(none.max, 6);
  EXPECT_GT(none.mean, 10.0 * d.mean + 0.1);
  EXPECT_NO_GL_ERRORS();
}

TEST(BloomComposite, FoldMatchesTheMixPassAtTheLowRenderScale) {
  REQUIRE_GL();
  // 0.7 of the output, as the low preset: the fold samples the chain at the output pixel instead of
  // bilinearly upsampling a render-size mix of it, a difference well under the bloom's own size.
  const glm::ivec2 out{256, 144}, render{179, 101};
  const std::vector<std::uint8_t> fold = composite(render, out, Path::Fold);
  const Diff d = diff(fold, composite(render, out, Path::Unmerged));
  const Diff none = diff(fold, composite(render, out, Path::NoBloom));
  // Measured: max 3 codes (at the highlights' edges, where the chain's slope is steepest), mean 0.025;
  // without the bloom the mean difference is 2.8.
  EXPECT_LE(d.max, 3);
  EXPECT_LT(d.mean, 0.1);
  EXPECT_GT(none.mean, 10.0 * d.mean + 0.1);
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::testing
