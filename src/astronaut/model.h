// Plain-data skinned model as the loader produces it: flattened std430-friendly vertex arrays, node
// hierarchy, skins and animation clips. No GL, no tinygltf types; safe to copy and to test.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace terranaut::astronaut {

// Thrown by the loader; what() always starts with the file name and then names the problem.
class LoadError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct Trs {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f}; // glm order: w, x, y, z
  glm::vec3 scale{1.0f};
};

glm::mat4 trsToMatrix(const Trs& trs);

struct Node {
  std::string name;
  int parent = -1;
  std::vector<int> children;
  Trs rest;               // rest transform (used unless useMatrix)
  bool useMatrix = false; // glTF "matrix" nodes are never animated (the loader converts them if they are)
  glm::mat4 matrix{1.0f};
  int mesh = -1;
  int skin = -1;
};

struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};
  float metallicFactor = 1.0f;
  float roughnessFactor = 1.0f;
  int baseColorTexture = -1; // index into Model::textures
};

// Decoded base colour texture, always RGBA8, rows top to bottom as stored in the image.
struct Texture {
  std::string name;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

// A primitive is a contiguous range of Model::indices; indices are absolute (already offset by
// firstVertex), so one index buffer and one vertex buffer serve every primitive.
struct Primitive {
  std::uint32_t firstVertex = 0;
  std::uint32_t vertexCount = 0;
  std::uint32_t firstIndex = 0;
  std::uint32_t indexCount = 0;
  int material = -1;    // -1: default material
  bool skinned = false; // had JOINTS_0 and WEIGHTS_0
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
};

struct Skin {
  std::string name;
  std::vector<int> joints;            // node indices; vertex joint indices point into this list
  std::vector<glm::mat4> inverseBind; // one per joint (identity when the file has none)
  int skeleton = -1;
  // Applied left-most to every skin matrix: identity, or the FBX2glTF armature fix.
  glm::mat4 rootTransform{1.0f};
};

enum class TargetPath : std::uint8_t { Translation, Rotation, Scale };
enum class Interpolation : std::uint8_t { Linear, Step, CubicSpline };

// One animated property of one node. values holds the output accessor flattened: 3 (T, S) or 4
// (R, x y z w) floats per key, and for CUBICSPLINE three elements per key (in-tangent, value, out-tangent).
struct Channel {
  int node = -1;
  TargetPath path = TargetPath::Translation;
  Interpolation interpolation = Interpolation::Linear;
  std::vector<float> times;
  std::vector<float> values;
};

struct Clip {
  std::string name;
  float duration = 0.0f; // largest key time; sampling runs over [0, duration]
  std::vector<Channel> channels;
};

// Vertex data is one array per attribute so a compute shader can bind each as a std430 buffer:
// vec4 arrays have a 16-byte stride in std430 (vec3 arrays would not match a C++ glm::vec3 array).
struct Model {
  std::string sourceName;
  std::vector<glm::vec4> positions; // w = 1
  std::vector<glm::vec4> normals;   // w = 0, unit length
  std::vector<glm::vec2> uvs;
  std::vector<glm::uvec4> joints; // indices into the owning skin's joint list (0 when unskinned)
  std::vector<glm::vec4> weights; // sum to 1 for skinned vertices, (1,0,0,0) when unskinned
  std::vector<std::uint32_t> indices;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Node> nodes;
  std::vector<int> roots; // nodes of the scene (or every parentless node when the file has no scene)
  std::vector<Skin> skins;
  std::vector<Clip> clips;

  int findNode(const std::string& name) const;
  int findClip(const std::string& name) const;
  std::size_t triangleCount() const { return indices.size() / 3; }
};

} // namespace terranaut::astronaut
