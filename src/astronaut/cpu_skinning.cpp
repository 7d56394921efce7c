// CPU reference linear-blend skinning (positions and normals).
#include "astronaut/cpu_skinning.h"

namespace terranaut::astronaut {
namespace {

glm::mat3 cofactor(const glm::mat3& m) {
  return glm::mat3(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
}

glm::vec4 transformNormal(const glm::mat4& m, const glm::vec4& n) {
  glm::vec3 r = cofactor(glm::mat3(m)) * glm::vec3(n);
  const float len = glm::length(r);
  return glm::vec4(len > 1e-20f ? r / len : glm::vec3(n), 0.0f);
}

} // namespace

void skinVertices(std::span<const glm::vec4> positions, std::span<const glm::vec4> normals,
                  std::span<const glm::uvec4> joints, std::span<const glm::vec4> weights,
                  std::span<const glm::mat4> skinMats, std::size_t first, std::size_t count,
                  std::span<glm::vec4> outPositions, std::span<glm::vec4> outNormals) {
  for (std::size_t v = first; v < first + count; ++v) {
    glm::mat4 m(0.0f);
    for (int i = 0; i < 4; ++i)
      if (weights[v][i] != 0.0f && joints[v][i] < skinMats.size())
        m += weights[v][i] * skinMats[joints[v][i]];
    outPositions[v] = glm::vec4(glm::vec3(m * glm::vec4(glm::vec3(positions[v]), 1.0f)), 1.0f);
    outNormals[v] = transformNormal(m, normals[v]);
  }
}

SkinnedMesh skinModel(const Model& model, const Pose& pose) {
  SkinnedMesh out;
  out.positions = model.positions;
  out.normals = model.normals;
  std::vector<glm::mat4> globals, mats;
  evaluateGlobals(model, pose, globals);
  std::vector<char> meshDone(model.meshes.size(), 0);
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const Node& node = model.nodes[n];
    if (node.mesh < 0 || meshDone[std::size_t(node.mesh)])
      continue;
    meshDone[std::size_t(node.mesh)] = 1;
    if (node.skin >= 0)
      skinMatrices(model, node.skin, globals, mats);
    for (const Primitive& p : model.meshes[std::size_t(node.mesh)].primitives) {
      if (node.skin >= 0 && p.skinned) {
        skinVertices(model.positions, model.normals, model.joints, model.weights, mats, p.firstVertex,
                     p.vertexCount, out.positions, out.normals);
        continue;
      }
      const glm::mat4& g = globals[n];
      for (std::size_t v = p.firstVertex; v < std::size_t(p.firstVertex) + p.vertexCount; ++v) {
        out.positions[v] = glm::vec4(glm::vec3(g * glm::vec4(glm::vec3(model.positions[v]), 1.0f)), 1.0f);
        out.normals[v] = transformNormal(g, model.normals[v]);
      }
    }
  }
  return out;
}

} // namespace terranaut::astronaut
