// TileClassify: sorts the render target's 8x8 tiles by the G-buffer depth (reverse-Z: 0 = sky) into a
// sky list and a geometry list (a mixed tile is in both), each a DispatchIndirectCommand {n, 1, 1}
// and n packed tile coordinates (glsl/tiles/tile_list.glsl). The Sky pass dispatches over the sky
// list and DeferredLighting over the geometry list, so neither pays for the other's pixels: llvmpipe
// runs every branch for every lane, and only work that is not dispatched is saved. The lists are
// graph buffers: the readers declare them IndirectArgs + SsboRead and the graph derives the barriers.
// classifyTilesReference is the CPU reference (tests/passes/tile_classify_test.cpp).
#pragma once
#include "gl/bindings.h"
#include "gl/program.h"
#include "passes/render_data.h"
#include "render_graph/render_graph.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace terranaut::passes {

inline constexpr int kTileSize = 8; // TILE_SIZE, glsl/tiles/tile_list.glsl (the readers' local size)

// std430 mirror of a list's header (glsl/tiles/tile_list.glsl): GL's DispatchIndirectCommand and a pad
// word; the packed tiles follow at byte 16.
struct TileListHeader {
  std::uint32_t groupsX = 0, groupsY = 1, groupsZ = 1, unused = 0;
};
static_assert(sizeof(TileListHeader) == 16 && offsetof(TileListHeader, groupsX) == 0 &&
              offsetof(TileListHeader, groupsZ) == 8);

// This frame's two lists (TileClassifyPass::add).
struct TileListData {
  rg::BufferHandle sky, geometry;
};

// Tiles per axis covering size (the last row/column partial when size is not a multiple of 8).
glm::ivec2 tileGrid(glm::ivec2 size);
std::size_t tileListBytes(glm::ivec2 size); // header + one uint per tile

// CPU reference: the tiles of a row-major depth image (depth[y * width + x]) holding a sky pixel
// (depth == 0) or a geometry pixel (not depth <= 0), each list sorted by (y, x).
struct TileClasses {
  std::vector<glm::ivec2> sky, geometry;
};
TileClasses classifyTilesReference(const std::vector<float>& depth, int width, int height);
// A read-back list (header + tiles) as tile coordinates, sorted by (y, x) (the GPU's order varies).
std::vector<glm::ivec2> decodeTileList(const std::vector<std::uint32_t>& words);

// Declares a read of a list by a pass that dispatches over it (IndirectArgs) and reads its tiles (SsboRead).
rg::BufferHandle readTileList(rg::PassBuilder& b, rg::BufferHandle list);
// With the reading program in use: binds the list at TILE_LIST_BUFFER and as the dispatch-indirect
// buffer (unbound again after) and dispatches one workgroup per listed tile.
void dispatchOverTiles(gl::ScopedBindings& bind, const gl::Program& program, GLuint list);

class TileClassifyPass {
public:
  explicit TileClassifyPass(const gl::ShaderLoader& loader);
  // "TileClassify": resets both lists' commands to {0, 1, 1} and classifies depth's tiles.
  TileListData add(rg::RenderGraph& graph, rg::TextureHandle depth) const;

private:
  gl::Program program_;
};

} // namespace terranaut::passes
