// The GPU skinning matrix palette: every mesh instance of a Model (skinned or rigid) becomes a run of
// matrices in one array, and every vertex gets the base of its run, so one compute dispatch poses the
// whole model exactly as the CPU reference skinModel() does. Plain data, no GL.
#pragma once
#include <cstdint>
#include <vector>

#include "astronaut/animation.h"
#include "astronaut/model.h"

namespace terranaut::astronaut::gpu {

struct PaletteSlot {
  enum class Kind : std::uint8_t { Identity, Skin, NodeGlobal } kind = Kind::Identity;
  int index = -1;         // skin index (Skin) or node index (NodeGlobal)
  std::uint32_t base = 0; // first palette entry
};

// Vertex joint indices stay relative to the run: palette[base + joints[i]].
struct PaletteLayout {
  std::vector<PaletteSlot> slots;
  std::uint32_t size = 0;                // palette entries
  std::vector<std::uint32_t> vertexBase; // one per Model vertex
  std::vector<glm::uvec4> joints;        // per vertex; rigid vertices: (0,0,0,0)
  std::vector<glm::vec4> weights;        // per vertex; rigid vertices: (1,0,0,0)
};

// Mirrors skinModel(): a mesh takes its first node's pose, skinned primitives go through that node's
// skin, other primitives through the node's global matrix, meshes no node uses keep the bind pose.
PaletteLayout makePaletteLayout(const Model& model);

// Fills `out` (layout.size entries) for `pose`. `globals` is scratch.
void buildPalette(const Model& model, const PaletteLayout& layout, const Pose& pose,
                  std::vector<glm::mat4>& out, std::vector<glm::mat4>& globals);

} // namespace terranaut::astronaut::gpu
