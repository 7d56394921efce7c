// TileClassifyPass: the list reset, the classify dispatch, the indirect dispatch helper and the CPU
// reference of glsl/tiles/classify.comp.glsl.
#include "passes/tile_classify.h"

#include "passes/slots.h"

#include <algorithm>
#include <stdexcept>

namespace terranaut::passes {

namespace {
bool rowMajorLess(glm::ivec2 a, glm::ivec2 b) {
  return a.y != b.y ? a.y < b.y : a.x < b.x;
}
constexpr TileListHeader kEmptyList{}; // {0, 1, 1, 0}: the atomics count groupsX up from 0
} // namespace

glm::ivec2 tileGrid(glm::ivec2 size) {
  return (glm::max(size, glm::ivec2(0)) + (kTileSize - 1)) / kTileSize;
}

std::size_t tileListBytes(glm::ivec2 size) {
  const glm::ivec2 t = tileGrid(size);
  return sizeof(TileListHeader) + sizeof(std::uint32_t) * static_cast<std::size_t>(t.x) * t.y;
}

TileClasses classifyTilesReference(const std::vector<float>& depth, int width, int height) {
  if (static_cast<std::size_t>(width) * static_cast<std::size_t>(height) != depth.size())
    throw std::invalid_argument("classifyTilesReference: depth size does not match width x height");
  TileClasses out;
  const glm::ivec2 grid = tileGrid({width, height});
  for (int ty = 0; ty < grid.y; ++ty)
    for (int tx = 0; tx < grid.x; ++tx) {
      bool sky = false, geometry = false;
      for (int y = ty * kTileSize; y < std::min((ty + 1) * kTileSize, height); ++y)
        for (int x = tx * kTileSize; x < std::min((tx + 1) * kTileSize, width); ++x) {
          const float d = depth[static_cast<std::size_t>(y) * width + x];
          sky = sky || d == 0.0f;
          geometry = geometry || !(d <= 0.0f);
        }
      if (sky)
        out.sky.emplace_back(tx, ty);
      if (geometry)
        out.geometry.emplace_back(tx, ty);
    }
  return out; // row-major loops: already sorted
}

std::vector<glm::ivec2> decodeTileList(const std::vector<std::uint32_t>& words) {
  constexpr std::size_t kHeaderWords = sizeof(TileListHeader) / sizeof(std::uint32_t);
  if (words.size() < kHeaderWords || words[0] > words.size() - kHeaderWords)
    throw std::invalid_argument("decodeTileList: the count exceeds the list");
  std::vector<glm::ivec2> tiles;
  for (std::uint32_t i = 0; i < words[0]; ++i) {
    const std::uint32_t t = words[kHeaderWords + i];
    tiles.emplace_back(static_cast<int>(t & 0xffffu), static_cast<int>(t >> 16));
  }
  std::sort(tiles.begin(), tiles.end(), rowMajorLess);
  return tiles;
}

rg::BufferHandle readTileList(rg::PassBuilder& b, rg::BufferHandle list) {
  b.read(list, rg::Usage::IndirectArgs);
  return b.read(list, rg::Usage::SsboRead);
}

void dispatchOverTiles(gl::ScopedBindings& bind, const gl::Program& program, GLuint list) {
  program.use(); // resolves a pending link before the dispatch
  bind.storageBuffer(slots::kTileListBuffer, list);
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, list);
  glDispatchComputeIndirect(0);
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
}

TileClassifyPass::TileClassifyPass(const gl::ShaderLoader& loader)
    : program_(gl::Program::compute(loader, "tiles/classify.comp.glsl")) {}

TileListData TileClassifyPass::add(rg::RenderGraph& graph, rg::TextureHandle depth) const {
  struct Data {
    rg::TextureHandle depth;
    rg::BufferHandle sky, geometry;
  };
  const rg::TextureDesc& dd = graph.desc(depth);
  const glm::ivec2 size(dd.width, dd.height);
  const rg::BufferDesc list{tileListBytes(size)};
  const Data& d = graph.addPass<Data>(
      "TileClassify",
      [&](rg::PassBuilder& b, Data& data) {
        data.depth = b.read(depth, rg::Usage::Sampled);
        // The commands are reset by a buffer update, then counted up by atomics in the same pass.
        data.sky =
            b.write(b.write(b.create("tiles.sky", list), rg::Usage::TransferWrite), rg::Usage::SsboWrite);
        data.geometry = b.write(b.write(b.create("tiles.geometry", list), rg::Usage::TransferWrite),
                                rg::Usage::SsboWrite);
      },
      [this, size](const Data& data, rg::PassResources& res) {
        const GLuint sky = res.buffer(data.sky), geometry = res.buffer(data.geometry);
        for (GLuint buf : {sky, geometry})
          glClearNamedBufferSubData(buf, GL_RGBA32UI, 0, sizeof(TileListHeader), GL_RGBA_INTEGER,
                                    GL_UNSIGNED_INT, &kEmptyList);
        program_.use();
        gl::ScopedBindings bind;
        bind.texture(slots::kDepth, res.texture(data.depth))
            .storageBuffer(slots::kTileSkyBuffer, sky)
            .storageBuffer(slots::kTileGeometryBuffer, geometry);
        const glm::ivec2 grid = tileGrid(size);
        program_.dispatchCovering(grid.x, grid.y); // one invocation per tile
      });
  return {d.sky, d.geometry};
}

} // namespace terranaut::passes
