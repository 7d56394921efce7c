// Bloom's pyramid in the graph: one pass per mip level, each declaring the level it samples and the
// level it stores, so the graph puts exactly a texture-fetch barrier between levels and nothing else
// (bloom.cpp issues none). Dropping a per-mip read from bloom.cpp leaves that pass without its barrier
// and fails this test.
#include "common/gl_test_context.h"
#include "gl/debug_output.h"
#include "passes/bloom.h"
#include "render_graph/barriers.h"
#include "render_graph/gl_backend.h"

#include <gtest/gtest.h>

#include <string>

namespace terranaut::testing {
namespace {
namespace rg = render_graph;

TEST(BloomBarriers, EveryLevelPassGetsTheFetchBarrierOfTheLevelBefore) {
  REQUIRE_GL();
  constexpr int kN = 256; // 5 levels: 128 .. 8
  gl::Texture hdr({GL_TEXTURE_2D, GL_RGBA16F, kN, kN, 1, 1}, "test.hdr");
  rg::GlBackend backend(false);
  rg::GraphRuntime runtime(backend, rg::RuntimeOptions{rg::TimingMode::Off});
  passes::Bloom bloom(shaderLoader());
  ASSERT_EQ(passes::Bloom::levelCount({kN, kN}, bloom.settings().maxLevels), 5);
  rg::RenderGraph graph(runtime);
  const rg::TextureHandle in = graph.importTexture("hdr", hdr.desc(), hdr.id());
  graph.present(bloom.mix(graph, in, bloom.add(graph, in))); // the mix as the debug views run it
  graph.compile();
  const std::vector<std::string> want = {"Bloom.downsample",
                                         "Bloom.downsample.mip1",
                                         "Bloom.downsample.mip2",
                                         "Bloom.downsample.mip3",
                                         "Bloom.downsample.mip4",
                                         "Bloom.upsample.mip3",
                                         "Bloom.upsample.mip2",
                                         "Bloom.upsample.mip1",
                                         "Bloom.upsample",
                                         "Bloom.mix",
                                         "Present"};
  EXPECT_EQ(graph.executionOrder(), want);
  EXPECT_EQ(graph.barriersBefore("Bloom.downsample"), 0u); // the imported HDR has no store outstanding
  for (std::size_t i = 1; i + 1 < want.size(); ++i)
    EXPECT_EQ(graph.barriersBefore(want[i]), GLbitfield(GL_TEXTURE_FETCH_BARRIER_BIT))
        << want[i] << ": " << rg::barrierBitsToString(graph.barriersBefore(want[i]));
  graph.execute();
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::testing
