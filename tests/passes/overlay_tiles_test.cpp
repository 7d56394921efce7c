// Clouds.tiles (OverlayTileClassifyPass, src/passes/tile_classify.h): the GPU list of the tiles the
// cloud overlay may cover equals the CPU reference as a set, on sparse overlays at strides 1, 2 and 4
// with partial edge tiles and texels on the tiles' footprint edges; and the reference itself gives
// the known answers (nothing for a zero overlay, both neighbours for a texel on a quarter-res edge).
// The frame with the composite dispatched over the list is byte-equal to the whole-target dispatch:
// TileClassifyFrame (tests/passes/tile_classify_test.cpp).
#include "tile_list_readback.h"

#include "common/gl_test_context.h"
#include "common/test_paths.h"
#include "gl/buffer.h"
#include "gl/debug_output.h"
#include "gl/texture.h"
#include "passes/cloud_layout.h"
#include "passes/tile_classify.h"
#include "render_graph/gl_backend.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace terranaut::testing {
namespace {

using namespace terranaut::passes;
namespace rg = terranaut::render_graph;

// Classifies an RGBA16F overlay (as Clouds.march's) at this stride on the GPU and reads the list back.
std::vector<glm::ivec2> classifyOnGpu(const std::vector<glm::vec4>& overlay, glm::ivec2 osize,
                                      glm::ivec2 size, int stride) {
  gl::Texture tex({GL_TEXTURE_2D, GL_RGBA16F, osize.x, osize.y, 1, 1}, "test.overlay");
  tex.upload(0, GL_RGBA, GL_FLOAT, overlay.data());
  CloudUniforms u{};
  u.steps = {1, 1, stride, 1};
  gl::Buffer params(gl::BufferDesc{sizeof(u), 0, &u, "test.cloudParams"});
  OverlayTileClassifyPass pass(shaderLoader());
  std::vector<std::uint32_t> words;
  rg::ImmediateGraph graph;
  graph.run([&](rg::RenderGraph& g) {
    const rg::BufferHandle list = pass.add(g, g.importTexture("overlay", tex.desc(), tex.id()),
                                           g.importBuffer("params", {sizeof(u)}, params.id()), size);
    addTileListReadback(g, "readback", list, size, words);
  });
  return checkedTileList(words);
}

struct OverlayCase {
  const char* name;
  int w, h, stride;
  int every; // one texel in `every` is not zero (0: none)
};

// Sparse texels, each non-zero in one channel only (alpha alone or one colour alone: both count).
std::vector<glm::vec4> makeOverlay(glm::ivec2 osize, int every) {
  std::vector<glm::vec4> o(static_cast<std::size_t>(osize.x) * osize.y, glm::vec4(0.0f));
  std::mt19937 rng(99);
  for (glm::vec4& v : o)
    if (every > 0 && rng() % every == 0)
      v[static_cast<int>(rng() % 4)] = 0.25f;
  return o;
}

class OverlayTilesGpu : public ::testing::TestWithParam<OverlayCase> {};

TEST_P(OverlayTilesGpu, ListEqualsTheCpuReferenceAsASet) {
  REQUIRE_GL();
  const OverlayCase c = GetParam();
  const glm::ivec2 size(c.w, c.h), osize = (size + c.stride - 1) / c.stride;
  const std::vector<glm::vec4> overlay = makeOverlay(osize, c.every);
  const std::vector<glm::ivec2> want = classifyOverlayTilesReference(overlay, osize, size, c.stride);
  const std::vector<glm::ivec2> got = classifyOnGpu(overlay, osize, size, c.stride);
  EXPECT_EQ(got, want) << "GPU " << show(got) << "\nCPU " << show(want);
  const glm::ivec2 grid = tileGrid(size);
  if (c.every == 0)
    EXPECT_TRUE(want.empty());
  else // sparse enough that some tiles have no cloud, dense enough that some have
    EXPECT_TRUE(!want.empty() && want.size() < static_cast<std::size_t>(grid.x) * grid.y) << show(want);
  EXPECT_NO_GL_ERRORS();
}

INSTANTIATE_TEST_SUITE_P(Overlays, OverlayTilesGpu,
                         ::testing::Values(OverlayCase{"Empty", 64, 48, 4, 0},
                                           OverlayCase{"Quarter", 203, 117, 4, 23},
                                           OverlayCase{"QuarterSparse", 160, 90, 4, 60},
                                           OverlayCase{"Half", 101, 67, 2, 90},
                                           OverlayCase{"Full", 37, 29, 1, 150}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(OverlayTilesReference, ATexelOnAQuarterResTileEdgeMarksBothNeighbours) {
  // 24x16 pixels at stride 4: 6x4 texels. Texel (2, 0) is read by pixels x 5..11 (bilinear weight > 0):
  // tile 0 (x 0..7, through its last pixels' right neighbour) and tile 1 (x 8..15), tile row 0 only.
  std::vector<glm::vec4> overlay(6 * 4, glm::vec4(0.0f));
  overlay[2] = glm::vec4(0.0f, 0.0f, 0.0f, 0.5f);
  EXPECT_EQ(classifyOverlayTilesReference(overlay, {6, 4}, {24, 16}, 4),
            (std::vector<glm::ivec2>{{0, 0}, {1, 0}}));
  // Texel (4, 0) is read by pixels 13..19 only: tile 1 and tile 2.
  overlay[2] = glm::vec4(0.0f);
  overlay[4] = glm::vec4(0.1f, 0.0f, 0.0f, 0.0f);
  EXPECT_EQ(classifyOverlayTilesReference(overlay, {6, 4}, {24, 16}, 4),
            (std::vector<glm::ivec2>{{1, 0}, {2, 0}}));
  EXPECT_TRUE(classifyOverlayTilesReference(std::vector<glm::vec4>(24), {6, 4}, {24, 16}, 4).empty());
  EXPECT_THROW(classifyOverlayTilesReference(std::vector<glm::vec4>(10), {6, 4}, {24, 16}, 4),
               std::invalid_argument);
}

} // namespace
} // namespace terranaut::testing
