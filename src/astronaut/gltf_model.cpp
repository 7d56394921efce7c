// glTF loader front end: reads the file, checks the GLB container, lets tinygltf parse it, then
// converts and validates nodes, skins and materials (meshes and clips live in their own files).
#include "astronaut/gltf_model.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "astronaut/gltf_import.h"
#include "astronaut/gltf_limits.h"
#include "astronaut/gltf_sandbox.h"
#include "io/message_text.h"
#include "io/safe_read.h"

namespace terranaut::astronaut {
namespace {

using detail::AccessorContext;
using detail::fail;

// Finite after conversion to float: 1e39 is a fine double but an infinite float.
bool allFinite(const std::vector<double>& v) {
  for (double x : v)
    if (!(std::abs(x) <= double(std::numeric_limits<float>::max())))
      return false; // also rejects NaN
  return true;
}

std::string oneLine(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r'))
    s.pop_back();
  for (char& c : s)
    if (c == '\n' || c == '\r')
      c = ' ';
  return s;
}

void checkGlbHeader(const std::vector<unsigned char>& bytes, const std::string& file) {
  if (bytes.size() < 20)
    fail(file, "truncated GLB: " + std::to_string(bytes.size()) + " bytes, header needs 20");
  std::uint32_t version = 0, length = 0, jsonLength = 0, jsonType = 0;
  std::memcpy(&version, bytes.data() + 4, 4);
  std::memcpy(&length, bytes.data() + 8, 4);
  std::memcpy(&jsonLength, bytes.data() + 12, 4);
  std::memcpy(&jsonType, bytes.data() + 16, 4);
  if (version != 2)
    fail(file, "GLB version " + std::to_string(version) + " is not 2");
  if (length > bytes.size())
    fail(file, "truncated GLB: header declares " + std::to_string(length) + " bytes, file has " +
                   std::to_string(bytes.size()));
  if (jsonType != 0x4E4F534Au)
    fail(file, "corrupt GLB: first chunk is not JSON");
  if (20ull + jsonLength > length)
    fail(file, "corrupt GLB: JSON chunk runs past the end of the file");
}

void importNodes(const AccessorContext& ctx, Model& model) {
  const tinygltf::Model& g = ctx.gltf;
  const std::string& file = ctx.file;
  model.nodes.resize(g.nodes.size());
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    const tinygltf::Node& src = g.nodes[i];
    Node& n = model.nodes[i];
    const std::string where = "node " + std::to_string(i) + (src.name.empty() ? "" : " '" + src.name + "'");
    n.name = src.name;
    if (!allFinite(src.matrix) || !allFinite(src.translation) || !allFinite(src.rotation) ||
        !allFinite(src.scale))
      fail(file, where + " has a non-finite transform");
    if (!src.matrix.empty()) {
      if (src.matrix.size() != 16)
        fail(file, where + ": matrix must have 16 elements");
      n.useMatrix = true;
      for (int k = 0; k < 16; ++k)
        glm::value_ptr(n.matrix)[k] = float(src.matrix[std::size_t(k)]);
    }
    if (!src.translation.empty()) {
      if (src.translation.size() != 3)
        fail(file, where + ": translation must have 3 elements");
      n.rest.translation = {float(src.translation[0]), float(src.translation[1]), float(src.translation[2])};
    }
    if (!src.rotation.empty()) {
      if (src.rotation.size() != 4)
        fail(file, where + ": rotation must have 4 elements");
      glm::quat q(float(src.rotation[3]), float(src.rotation[0]), float(src.rotation[1]),
                  float(src.rotation[2]));
      const float len = glm::length(q);
      if (!(len > 1e-6f))
        fail(file, where + ": rotation is a zero quaternion");
      n.rest.rotation = q / len;
    }
    if (!src.scale.empty()) {
      if (src.scale.size() != 3)
        fail(file, where + ": scale must have 3 elements");
      n.rest.scale = {float(src.scale[0]), float(src.scale[1]), float(src.scale[2])};
    }
    if (src.mesh >= 0 && std::size_t(src.mesh) >= g.meshes.size())
      fail(file, where + " refers to missing mesh " + std::to_string(src.mesh));
    if (src.skin >= 0 && std::size_t(src.skin) >= g.skins.size())
      fail(file, where + " refers to missing skin " + std::to_string(src.skin));
    n.mesh = src.mesh < 0 ? -1 : src.mesh;
    n.skin = src.skin < 0 ? -1 : src.skin;
    for (int c : src.children) {
      if (c < 0 || std::size_t(c) >= g.nodes.size())
        fail(file, where + " has missing child " + std::to_string(c));
      if (std::size_t(c) == i)
        fail(file, where + " is its own child");
      n.children.push_back(c);
    }
  }
  for (std::size_t i = 0; i < model.nodes.size(); ++i)
    for (int c : model.nodes[i].children) {
      if (model.nodes[std::size_t(c)].parent >= 0)
        fail(file, "node " + std::to_string(c) + " has two parents");
      model.nodes[std::size_t(c)].parent = int(i);
    }
  // Every node has at most one parent, so a cycle is a parent chain that comes back to itself. Each
  // walk stops at the first node already known to reach a root: linear, not one root walk per node.
  {
    std::vector<char> state(model.nodes.size(), 0); // 0 unvisited, 1 on the current walk, 2 reaches a root
    std::vector<int> walk;
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
      int p = int(i);
      for (; p >= 0 && state[std::size_t(p)] == 0; p = model.nodes[std::size_t(p)].parent) {
        state[std::size_t(p)] = 1;
        walk.push_back(p);
      }
      if (p >= 0 && state[std::size_t(p)] == 1)
        fail(file, "node hierarchy has a cycle through node " + std::to_string(p));
      for (int w : walk)
        state[std::size_t(w)] = 2;
      walk.clear();
    }
  }
  const int scene = g.defaultScene >= 0 ? g.defaultScene : (g.scenes.empty() ? -1 : 0);
  if (scene >= 0) {
    if (std::size_t(scene) >= g.scenes.size())
      fail(file, "default scene " + std::to_string(scene) + " does not exist");
    for (int r : g.scenes[std::size_t(scene)].nodes) {
      if (r < 0 || std::size_t(r) >= model.nodes.size())
        fail(file, "scene refers to missing node " + std::to_string(r));
      if (model.nodes[std::size_t(r)].parent >= 0)
        fail(file, "scene root node " + std::to_string(r) + " has a parent");
      model.roots.push_back(r);
    }
  } else {
    for (std::size_t i = 0; i < model.nodes.size(); ++i)
      if (model.nodes[i].parent < 0)
        model.roots.push_back(int(i));
  }
}

void importSkins(const AccessorContext& ctx, const LoadOptions& options, Model& model) {
  const tinygltf::Model& g = ctx.gltf;
  for (std::size_t i = 0; i < g.skins.size(); ++i) {
    const tinygltf::Skin& src = g.skins[i];
    const std::string where = "skin " + std::to_string(i);
    Skin s;
    s.name = src.name;
    if (src.joints.empty())
      fail(ctx.file, where + " has no joints");
    for (int j : src.joints) {
      if (j < 0 || std::size_t(j) >= model.nodes.size())
        fail(ctx.file, where + " refers to missing joint node " + std::to_string(j));
      s.joints.push_back(j);
    }
    if (src.skeleton >= 0 && std::size_t(src.skeleton) >= model.nodes.size())
      fail(ctx.file, where + " has missing skeleton node " + std::to_string(src.skeleton));
    s.skeleton = src.skeleton;
    s.inverseBind.assign(s.joints.size(), glm::mat4(1.0f));
    if (src.inverseBindMatrices >= 0) {
      const std::vector<float> m =
          detail::readFloats(ctx, src.inverseBindMatrices, 16, "inverseBindMatrices");
      if (m.size() / 16 < s.joints.size())
        fail(ctx.file, where + ": " + std::to_string(m.size() / 16) + " inverse bind matrices for " +
                           std::to_string(s.joints.size()) + " joints");
      for (std::size_t j = 0; j < s.joints.size(); ++j)
        std::memcpy(glm::value_ptr(s.inverseBind[j]), &m[j * 16], 64);
    }
    s.rootTransform = armatureFixMatrix(options.armatureFix);
    model.skins.push_back(std::move(s));
  }
}

void importMaterials(const AccessorContext& ctx, const LoadOptions& options, Model& model) {
  const tinygltf::Model& g = ctx.gltf;
  if (options.decodeTextures) {
    for (std::size_t i = 0; i < g.textures.size(); ++i) {
      const tinygltf::Texture& t = g.textures[i];
      Texture out;
      out.name = t.name;
      if (t.source >= 0 && std::size_t(t.source) < g.images.size()) {
        const tinygltf::Image& img = g.images[std::size_t(t.source)];
        const int bytesPerChannel = img.bits == 16 ? 2 : 1;
        const std::uint64_t texels =
            std::uint64_t(std::max(img.width, 0)) * std::uint64_t(std::max(img.height, 0));
        if (img.component == 4 && (img.bits == 8 || img.bits == 16) && texels > 0 &&
            img.image.size() == texels * 4 * std::uint64_t(bytesPerChannel)) {
          out.width = img.width;
          out.height = img.height;
          out.rgba.resize(std::size_t(texels) * 4);
          for (std::size_t k = 0; k < out.rgba.size(); ++k)
            out.rgba[k] = bytesPerChannel == 1
                              ? img.image[k]
                              : img.image[k * 2 + 1]; // 16-bit little endian: keep the high byte
        }
      }
      model.textures.push_back(std::move(out));
    }
  }
  for (std::size_t i = 0; i < g.materials.size(); ++i) {
    const tinygltf::Material& src = g.materials[i];
    const auto& pbr = src.pbrMetallicRoughness;
    const std::string where = "material " + std::to_string(i);
    Material m;
    m.name = src.name;
    if (pbr.baseColorFactor.size() != 4 || !allFinite(pbr.baseColorFactor))
      fail(ctx.file, where + ": baseColorFactor must be 4 finite numbers");
    m.baseColorFactor = {float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]),
                         float(pbr.baseColorFactor[2]), float(pbr.baseColorFactor[3])};
    if (!allFinite({pbr.metallicFactor, pbr.roughnessFactor}))
      fail(ctx.file, where + ": non-finite metallic/roughness factor");
    m.metallicFactor = float(pbr.metallicFactor);
    m.roughnessFactor = float(pbr.roughnessFactor);
    const int tex = pbr.baseColorTexture.index;
    if (tex >= 0) {
      if (std::size_t(tex) >= g.textures.size())
        fail(ctx.file, where + " refers to missing texture " + std::to_string(tex));
      if (options.decodeTextures) {
        if (model.textures[std::size_t(tex)].rgba.empty())
          fail(ctx.file, where + ": base colour texture " + std::to_string(tex) + " has no decodable image");
        m.baseColorTexture = tex;
      }
    }
    model.materials.push_back(std::move(m));
  }
}

Model convert(const tinygltf::Model& g, const std::string& file, const LoadOptions& options) {
  Model model;
  model.sourceName = file;
  const AccessorContext ctx{g, file};
  importNodes(ctx, model);
  importSkins(ctx, options, model);
  importMaterials(ctx, options, model);
  std::vector<int> meshMaxJoint;
  detail::importMeshes(ctx, options, model, meshMaxJoint);
  if (model.meshes.empty())
    fail(file, "has no meshes (nothing to draw)");
  for (const Mesh& mesh : model.meshes)
    for (const Primitive& p : mesh.primitives)
      if (p.material >= int(model.materials.size()))
        fail(file, "primitive refers to missing material " + std::to_string(p.material));
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const Node& n = model.nodes[i];
    if (n.mesh < 0 || n.skin < 0)
      continue;
    const int maxJoint = meshMaxJoint[std::size_t(n.mesh)];
    const std::size_t jointCount = model.skins[std::size_t(n.skin)].joints.size();
    if (maxJoint >= 0 && std::size_t(maxJoint) >= jointCount)
      fail(file, "mesh " + std::to_string(n.mesh) + " uses joint index " + std::to_string(maxJoint) +
                     " but skin " + std::to_string(n.skin) + " has " + std::to_string(jointCount) +
                     " joints");
  }
  detail::importClips(ctx, model);
  return model;
}

} // namespace

std::optional<ArmatureFix> parseArmatureFix(std::string_view text) {
  if (text == "none")
    return ArmatureFix::None;
  if (text == "fbx2gltf")
    return ArmatureFix::Fbx2Gltf;
  return std::nullopt;
}

glm::mat4 armatureFixMatrix(ArmatureFix fix) {
  if (fix == ArmatureFix::None)
    return glm::mat4(1.0f);
  return glm::rotate(glm::mat4(1.0f), glm::half_pi<float>(), glm::vec3(1, 0, 0)) *
         glm::scale(glm::mat4(1.0f), glm::vec3(0.01f));
}

Model loadModelFromMemory(const std::vector<unsigned char>& bytes, const std::string& name,
                          const std::string& baseDir, const LoadOptions& options) {
  if (bytes.empty())
    fail(name, "file is empty");
  if (bytes.size() > kMaxModelFileBytes)
    fail(name, "file is larger than the limit of " + io::byteSize(kMaxModelFileBytes));
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  if (binary) {
    checkGlbHeader(bytes, name);
    std::uint32_t jsonLength = 0;
    std::memcpy(&jsonLength, bytes.data() + 12, 4);
    detail::preflightJson(std::string_view(reinterpret_cast<const char*>(bytes.data()) + 20, jsonLength),
                          name);
  } else {
    detail::preflightJson(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), name);
  }
  tinygltf::TinyGLTF parser;
  detail::LoadSandbox sandbox{baseDir, options.decodeTextures};
  detail::installSandbox(parser, sandbox);
  tinygltf::Model gltf;
  std::string err, warn;
  bool ok = false;
  try {
    ok = binary
             ? parser.LoadBinaryFromMemory(&gltf, &err, &warn, bytes.data(), unsigned(bytes.size()), baseDir)
             : parser.LoadASCIIFromString(&gltf, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                          unsigned(bytes.size()), baseDir);
  } catch (const std::exception& e) {
    fail(name, std::string("parse error: ") + e.what());
  }
  if (!ok)
    fail(name, (binary ? "invalid GLB: " : "invalid glTF: ") + oneLine(err.empty() ? "parse failed" : err));
  try {
    return convert(gltf, name, options);
  } catch (const LoadError&) {
    throw;
  } catch (const std::exception& e) { // e.g. bad_alloc from a hostile size
    fail(name, std::string("cannot convert: ") + e.what());
  }
}

Model loadModel(const std::string& path, const LoadOptions& options) {
  std::vector<unsigned char> bytes;
  const io::ReadOutcome read = io::readRegularFile(path, kMaxModelFileBytes, bytes);
  if (!read.ok())
    fail(io::printable(path), read.problem);
  std::string baseDir = std::filesystem::path(path).parent_path().string();
  if (baseDir.empty())
    baseDir = ".";
  return loadModelFromMemory(bytes, io::printable(path), baseDir, options);
}

std::optional<Model> tryLoadModel(const std::string& path, const LoadOptions& options, std::string* error) {
  try {
    return loadModel(path, options);
  } catch (const LoadError& e) {
    if (error)
      *error = e.what();
  }
  return std::nullopt;
}

} // namespace terranaut::astronaut
