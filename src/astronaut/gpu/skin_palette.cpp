// Palette layout and per-frame palette fill for GPU skinning (see skin_palette.h).
#include "astronaut/gpu/skin_palette.h"

namespace terranaut::astronaut::gpu {

PaletteLayout makePaletteLayout(const Model& model) {
  PaletteLayout L;
  const std::size_t vertexCount = model.positions.size();
  L.vertexBase.assign(vertexCount, 0);
  L.joints.assign(vertexCount, glm::uvec4(0));
  L.weights.assign(vertexCount, glm::vec4(1.0f, 0.0f, 0.0f, 0.0f));
  L.slots.push_back({PaletteSlot::Kind::Identity, -1, 0});
  L.size = 1;

  std::vector<int> skinSlot(model.skins.size(), -1);
  std::vector<char> meshDone(model.meshes.size(), 0);
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const Node& node = model.nodes[n];
    if (node.mesh < 0 || std::size_t(node.mesh) >= model.meshes.size() || meshDone[std::size_t(node.mesh)])
      continue;
    meshDone[std::size_t(node.mesh)] = 1;
    int rigidSlot = -1;
    for (const Primitive& p : model.meshes[std::size_t(node.mesh)].primitives) {
      const bool skinned = node.skin >= 0 && std::size_t(node.skin) < model.skins.size() && p.skinned;
      std::uint32_t base;
      if (skinned) {
        int& s = skinSlot[std::size_t(node.skin)];
        if (s < 0) {
          s = int(L.slots.size());
          L.slots.push_back({PaletteSlot::Kind::Skin, node.skin, L.size});
          L.size += std::uint32_t(model.skins[std::size_t(node.skin)].joints.size());
        }
        base = L.slots[std::size_t(s)].base;
      } else {
        if (rigidSlot < 0) {
          rigidSlot = int(L.slots.size());
          L.slots.push_back({PaletteSlot::Kind::NodeGlobal, int(n), L.size});
          L.size += 1;
        }
        base = L.slots[std::size_t(rigidSlot)].base;
      }
      for (std::size_t v = p.firstVertex; v < std::size_t(p.firstVertex) + p.vertexCount && v < vertexCount;
           ++v) {
        L.vertexBase[v] = base;
        if (skinned) {
          // The CPU reference ignores joints past the skin; zero their weight so no run bleeds into the next.
          const std::size_t jointCount = model.skins[std::size_t(node.skin)].joints.size();
          L.joints[v] = model.joints[v];
          L.weights[v] = model.weights[v];
          for (int i = 0; i < 4; ++i)
            if (L.joints[v][i] >= jointCount)
              L.weights[v][i] = 0.0f, L.joints[v][i] = 0;
        }
      }
    }
  }
  return L;
}

void buildPalette(const Model& model, const PaletteLayout& layout, const Pose& pose,
                  std::vector<glm::mat4>& out, std::vector<glm::mat4>& globals) {
  out.assign(layout.size, glm::mat4(1.0f));
  evaluateGlobals(model, pose, globals);
  std::vector<glm::mat4> mats;
  for (const PaletteSlot& s : layout.slots) {
    switch (s.kind) {
    case PaletteSlot::Kind::Identity:
      break;
    case PaletteSlot::Kind::NodeGlobal:
      out[s.base] = globals[std::size_t(s.index)];
      break;
    case PaletteSlot::Kind::Skin:
      skinMatrices(model, s.index, globals, mats);
      for (std::size_t j = 0; j < mats.size(); ++j)
        out[s.base + j] = mats[j];
      break;
    }
  }
}

} // namespace terranaut::astronaut::gpu
