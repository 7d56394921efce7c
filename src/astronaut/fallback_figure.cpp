// Procedural fallback figure (see header): everything is built in code, nothing can fail to load.
#include "astronaut/fallback_figure.h"

#include "astronaut/shapes.h"

namespace terranaut::astronaut {

Model makeFallbackFigure() {
  Model m;
  m.sourceName = "<fallback figure>";
  Node root;
  root.name = "fallback_root";
  root.children = {1};
  Node meshNode;
  meshNode.name = "fallback_mesh";
  meshNode.mesh = 0;
  meshNode.skin = 0;
  meshNode.parent = 0;
  m.nodes = {root, meshNode};
  m.roots = {0};
  m.skins.push_back(Skin{"fallback_skin", {0}, {glm::mat4(1.0f)}, 0, glm::mat4(1.0f)});
  m.materials.push_back(Material{"fallback_body", {0.95f, 0.45f, 0.1f, 1.0f}, 0.0f, 0.6f, -1});
  m.materials.push_back(Material{"fallback_head", {0.9f, 0.9f, 0.9f, 1.0f}, 0.0f, 0.4f, -1});
  Mesh mesh;
  mesh.name = "fallback";
  const ShapeMesh parts[2] = {makeCapsule({0, 0.3f, 0}, {0, 1.1f, 0}, 0.3f, 16, 6),
                              makeEllipsoid({0, 1.6f, 0}, glm::vec3(0.2f), 16, 10)};
  for (int p = 0; p < 2; ++p) {
    Primitive prim;
    prim.firstVertex = std::uint32_t(m.positions.size());
    prim.vertexCount = std::uint32_t(parts[p].positions.size());
    prim.firstIndex = std::uint32_t(m.indices.size());
    prim.indexCount = std::uint32_t(parts[p].indices.size());
    prim.material = p;
    prim.skinned = true;
    for (std::size_t v = 0; v < parts[p].positions.size(); ++v) {
      m.positions.emplace_back(parts[p].positions[v], 1.0f);
      m.normals.emplace_back(parts[p].normals[v], 0.0f);
      m.uvs.emplace_back(0.0f);
      m.joints.emplace_back(0u);
      m.weights.emplace_back(1, 0, 0, 0);
    }
    for (std::uint32_t i : parts[p].indices)
      m.indices.push_back(prim.firstVertex + i);
    mesh.primitives.push_back(prim);
  }
  m.meshes.push_back(mesh);
  // A slow 2 s bob so a stuck fallback still reads as "alive" rather than frozen.
  Channel bob;
  bob.node = 0;
  bob.path = TargetPath::Translation;
  bob.times = {0.0f, 1.0f, 2.0f};
  bob.values = {0, 0, 0, 0, 0.03f, 0, 0, 0, 0};
  m.clips.push_back(Clip{"Idle", 2.0f, {bob}});
  return m;
}

} // namespace terranaut::astronaut
