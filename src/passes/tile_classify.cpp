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

// A list the pass resets (a buffer update) and then counts up by atomics.
rg::BufferHandle createTileList(rg::PassBuilder& b, const char* name, glm::ivec2 size) {
  return b.write(b.write(b.create(name, rg::BufferDesc{tileListBytes(size)}), rg::Usage::TransferWrite),
                 rg::Usage::SsboWrite);
}
void resetTileList(GLuint list) {
  glClearNamedBufferSubData(list, GL_RGBA32UI, 0, sizeof(TileListHeader), GL_RGBA_INTEGER, GL_UNSIGNED_INT,
                            &kEmptyList);
}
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

std::vector<glm::ivec2> classifyOverlayTilesReference(const std::vector<glm::vec4>& overlay, glm::ivec2 osize,
                                                      glm::ivec2 size, int stride) {
  if (static_cast<std::size_t>(std::max(osize.x, 0)) * static_cast<std::size_t>(std::max(osize.y, 0)) !=
          overlay.size() ||
      overlay.empty())
    throw std::invalid_argument("classifyOverlayTilesReference: overlay size does not match osize");
  const auto nonZero = [&](glm::ivec2 t) {
    const glm::vec4 v = overlay[static_cast<std::size_t>(t.y) * osize.x + t.x];
    return !(v.x == 0.0f && v.y == 0.0f && v.z == 0.0f && v.w == 0.0f);
  };
  // The texels cloudOverlayAt (clouds/overlay_sample.glsl) reads for pixel p, as it computes them.
  const auto pixelReadsCloud = [&](glm::ivec2 p) {
    if (stride <= 1)
      return nonZero(glm::min(p, osize - 1));
    const glm::ivec2 base = p / stride;
    const glm::vec2 f = glm::vec2(p - base * stride) / static_cast<float>(stride);
    for (int i = 0; i < 4; ++i) {
      const glm::ivec2 o(i & 1, i >> 1);
      const float bil = (o.x == 1 ? f.x : 1.0f - f.x) * (o.y == 1 ? f.y : 1.0f - f.y);
      if (bil > 0.0f && nonZero(glm::min(base + o, osize - 1)))
        return true;
    }
    return false;
  };
  std::vector<glm::ivec2> out;
  const glm::ivec2 grid = tileGrid(size);
  for (int ty = 0; ty < grid.y; ++ty)
    for (int tx = 0; tx < grid.x; ++tx) {
      bool cloud = false;
      for (int y = ty * kTileSize; y < std::min((ty + 1) * kTileSize, size.y) && !cloud; ++y)
        for (int x = tx * kTileSize; x < std::min((tx + 1) * kTileSize, size.x) && !cloud; ++x)
          cloud = pixelReadsCloud({x, y});
      if (cloud)
        out.emplace_back(tx, ty);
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
  const Data& d = graph.addPass<Data>(
      "TileClassify",
      [&](rg::PassBuilder& b, Data& data) {
        data.depth = b.read(depth, rg::Usage::Sampled);
        data.sky = createTileList(b, "tiles.sky", size);
        data.geometry = createTileList(b, "tiles.geometry", size);
      },
      [this, size](const Data& data, rg::PassResources& res) {
        const GLuint sky = res.buffer(data.sky), geometry = res.buffer(data.geometry);
        for (GLuint buf : {sky, geometry})
          resetTileList(buf);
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

OverlayTileClassifyPass::OverlayTileClassifyPass(const gl::ShaderLoader& loader)
    : program_(gl::Program::compute(loader, "tiles/classify_overlay.comp.glsl")) {}

rg::BufferHandle OverlayTileClassifyPass::add(rg::RenderGraph& graph, rg::TextureHandle overlay,
                                              rg::BufferHandle params, glm::ivec2 size) const {
  struct Data {
    rg::TextureHandle overlay;
    rg::BufferHandle params, cloud;
  };
  const Data& d = graph.addPass<Data>(
      "Clouds.tiles",
      [&](rg::PassBuilder& b, Data& data) {
        data.overlay = b.read(overlay, rg::Usage::Sampled);
        data.params = b.read(params, rg::Usage::Uniform);
        data.cloud = createTileList(b, "tiles.cloud", size);
      },
      [this, size](const Data& data, rg::PassResources& res) {
        const GLuint cloud = res.buffer(data.cloud);
        resetTileList(cloud);
        program_.use();
        glProgramUniform2i(program_.id(), program_.uniform("uSize"), size.x, size.y);
        gl::ScopedBindings bind;
        bind.texture(slots::kCloudOverlay, res.texture(data.overlay))
            .uniformBuffer(slots::kCloudBlock, res.buffer(data.params))
            .storageBuffer(slots::kTileCloudBuffer, cloud);
        const glm::ivec2 grid = tileGrid(size);
        program_.dispatchCovering(grid.x, grid.y); // one invocation per tile
      });
  return d.cloud;
}

} // namespace terranaut::passes
