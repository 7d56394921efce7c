// Test helpers for the tile lists (src/passes/tile_classify.h) shared by tile_classify_test.cpp and
// overlay_tiles_test.cpp: a readback pass for one list, the decoded list with its dispatch header
// checked, and a printable form for failure messages.
#pragma once

#include "passes/tile_classify.h"
#include "render_graph/render_graph.h"

#include <glad/gl.h>
#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace terranaut::testing {

// Adds a pass `name` (unique in the graph) that copies `list` (tileListBytes(size) bytes) into `words`
// when the graph runs.
inline void addTileListReadback(render_graph::RenderGraph& g, const std::string& name,
                                render_graph::BufferHandle list, glm::ivec2 size,
                                std::vector<std::uint32_t>& words) {
  namespace rg = terranaut::render_graph;
  const std::size_t bytes = passes::tileListBytes(size);
  words.assign(bytes / 4, 0u);
  struct Read {
    rg::BufferHandle list;
  };
  g.addPass<Read>(
      name,
      [&](rg::PassBuilder& b, Read& d) {
        d.list = b.read(list, rg::Usage::HostRead);
        b.sideEffect();
      },
      [&words, bytes](const Read& d, rg::PassResources& res) {
        glGetNamedBufferSubData(res.buffer(d.list), 0, static_cast<GLsizeiptr>(bytes), words.data());
      });
}

// The tiles of a read-back list; its DispatchIndirectCommand must be {n, 1, 1}.
inline std::vector<glm::ivec2> checkedTileList(const std::vector<std::uint32_t>& words) {
  EXPECT_EQ(words[1], 1u);
  EXPECT_EQ(words[2], 1u);
  return passes::decodeTileList(words);
}

inline std::string show(const std::vector<glm::ivec2>& tiles) {
  std::string s;
  for (glm::ivec2 t : tiles)
    s += "(" + std::to_string(t.x) + "," + std::to_string(t.y) + ") ";
  return s;
}

} // namespace terranaut::testing
