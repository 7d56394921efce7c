// make_astronaut OUT.glb: writes the Terranaut astronaut (skinned mesh, PBR materials, Idle/Walk/
// Run/Jump clips) as a binary glTF with one embedded buffer. Output is byte-for-byte deterministic.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include <tiny_gltf.h>

#include "rig.h"

namespace rig = terranaut::make_astronaut;

namespace {

struct Writer {
  tinygltf::Model gltf;
  std::vector<unsigned char>& data() { return gltf.buffers[0].data; }

  template <class T> int view(const std::vector<T>& items, int target) {
    while (data().size() % 4)
      data().push_back(0); // every view starts 4-byte aligned
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = data().size();
    v.byteLength = items.size() * sizeof(T);
    v.target = target;
    const auto* bytes = reinterpret_cast<const unsigned char*>(items.data());
    data().insert(data().end(), bytes, bytes + v.byteLength);
    gltf.bufferViews.push_back(v);
    return int(gltf.bufferViews.size() - 1);
  }

  template <class T>
  int accessor(const std::vector<T>& items, int componentType, int type, int count, int target,
               std::vector<double> min = {}, std::vector<double> max = {}) {
    tinygltf::Accessor a;
    a.bufferView = view(items, target);
    a.componentType = componentType;
    a.type = type;
    a.count = std::size_t(count);
    a.minValues = std::move(min);
    a.maxValues = std::move(max);
    gltf.accessors.push_back(a);
    return int(gltf.accessors.size() - 1);
  }
};

void addMaterial(tinygltf::Model& g, const char* name, glm::vec3 color, double metallic, double roughness) {
  tinygltf::Material m;
  m.name = name;
  m.pbrMetallicRoughness.baseColorFactor = {color.r, color.g, color.b, 1.0};
  m.pbrMetallicRoughness.metallicFactor = metallic;
  m.pbrMetallicRoughness.roughnessFactor = roughness;
  g.materials.push_back(m);
}

void addMesh(Writer& w) {
  const std::vector<rig::BodyPart> parts = rig::buildBody();
  tinygltf::Mesh mesh;
  mesh.name = "astronaut";
  for (int mat = 0; mat < rig::kMaterialCount; ++mat) {
    std::vector<glm::vec3> pos, nrm;
    std::vector<glm::u8vec4> jnt;
    std::vector<glm::vec4> wgt;
    std::vector<std::uint16_t> idx;
    for (const rig::BodyPart& p : parts) {
      if (p.material != mat)
        continue;
      const std::size_t base = pos.size();
      pos.insert(pos.end(), p.mesh.positions.begin(), p.mesh.positions.end());
      nrm.insert(nrm.end(), p.mesh.normals.begin(), p.mesh.normals.end());
      for (const glm::uvec4& j : p.joints)
        jnt.emplace_back(j);
      wgt.insert(wgt.end(), p.weights.begin(), p.weights.end());
      for (std::uint32_t i : p.mesh.indices)
        idx.push_back(std::uint16_t(base + i));
    }
    if (pos.empty())
      continue;
    if (pos.size() > 65535)
      throw std::runtime_error("primitive too large for 16-bit indices");
    glm::vec3 lo = pos[0], hi = pos[0];
    for (const glm::vec3& p : pos)
      lo = glm::min(lo, p), hi = glm::max(hi, p);
    const int n = int(pos.size());
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material = mat;
    prim.attributes["POSITION"] =
        w.accessor(pos, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n, TINYGLTF_TARGET_ARRAY_BUFFER,
                   {lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z});
    prim.attributes["NORMAL"] =
        w.accessor(nrm, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n, TINYGLTF_TARGET_ARRAY_BUFFER);
    prim.attributes["JOINTS_0"] = w.accessor(jnt, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4,
                                             n, TINYGLTF_TARGET_ARRAY_BUFFER);
    prim.attributes["WEIGHTS_0"] =
        w.accessor(wgt, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, n, TINYGLTF_TARGET_ARRAY_BUFFER);
    prim.indices = w.accessor(idx, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR,
                              int(idx.size()), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    mesh.primitives.push_back(prim);
  }
  w.gltf.meshes.push_back(mesh);
}

void addSkeleton(Writer& w) {
  const auto& J = rig::joints();
  std::vector<glm::mat4> ibm;
  tinygltf::Skin skin;
  skin.name = "astronaut_skeleton";
  skin.skeleton = rig::kHips;
  for (int j = 0; j < rig::kJointCount; ++j) {
    tinygltf::Node n;
    n.name = J[std::size_t(j)].name;
    const glm::vec3 parent =
        J[std::size_t(j)].parent >= 0 ? J[std::size_t(J[std::size_t(j)].parent)].position : glm::vec3(0.0f);
    const glm::vec3 t = J[std::size_t(j)].position - parent;
    n.translation = {t.x, t.y, t.z};
    for (int c = 0; c < rig::kJointCount; ++c)
      if (J[std::size_t(c)].parent == j)
        n.children.push_back(c);
    w.gltf.nodes.push_back(n);
    glm::mat4 inv(1.0f);
    inv[3] = glm::vec4(-J[std::size_t(j)].position, 1.0f); // bind pose is pure translation
    ibm.push_back(inv);
    skin.joints.push_back(j);
  }
  skin.inverseBindMatrices =
      w.accessor(ibm, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, rig::kJointCount, 0);
  w.gltf.skins.push_back(skin);
  // The skinned mesh node sits at the scene root with no transform, as the validator expects.
  tinygltf::Node meshNode;
  meshNode.name = "astronaut_mesh";
  meshNode.mesh = 0;
  meshNode.skin = 0;
  w.gltf.nodes.push_back(meshNode);
  tinygltf::Scene scene;
  scene.name = "Astronaut";
  scene.nodes = {rig::kHips, rig::kJointCount};
  w.gltf.scenes.push_back(scene);
  w.gltf.defaultScene = 0;
}

void addClips(Writer& w) {
  for (const rig::BakedClip& c : rig::buildClips()) {
    tinygltf::Animation anim;
    anim.name = c.name;
    const int keys = int(c.times.size());
    const int input = w.accessor(c.times, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, keys, 0,
                                 {c.times.front()}, {c.times.back()});
    auto channel = [&](int node, const char* path, int output) {
      tinygltf::AnimationSampler s;
      s.input = input;
      s.output = output;
      s.interpolation = "LINEAR";
      anim.samplers.push_back(s);
      tinygltf::AnimationChannel ch;
      ch.sampler = int(anim.samplers.size() - 1);
      ch.target_node = node;
      ch.target_path = path;
      anim.channels.push_back(ch);
    };
    channel(rig::kHips, "translation",
            w.accessor(c.hipsTranslation, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, keys, 0));
    for (int j = 0; j < rig::kJointCount; ++j) {
      std::vector<glm::quat> q;
      for (const auto& r : c.rotations)
        q.push_back(r[std::size_t(j)]);
      std::vector<float> xyzw;
      for (const glm::quat& k : q)
        xyzw.insert(xyzw.end(), {k.x, k.y, k.z, k.w}); // glTF order, not glm's storage
      channel(j, "rotation", w.accessor(xyzw, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, keys, 0));
    }
    w.gltf.animations.push_back(anim);
  }
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_astronaut OUT.glb\n");
    return 2;
  }
  try {
    Writer w;
    w.gltf.asset.version = "2.0";
    w.gltf.asset.generator = "Terranaut make_astronaut";
    w.gltf.buffers.emplace_back();
    addMaterial(w.gltf, "suit", {0.9f, 0.9f, 0.88f}, 0.0, 0.55);
    addMaterial(w.gltf, "visor", {1.0f, 0.766f, 0.336f}, 1.0, 0.15);
    addMaterial(w.gltf, "gear", {0.36f, 0.37f, 0.39f}, 0.2, 0.6);
    addMaterial(w.gltf, "trim", {0.12f, 0.12f, 0.13f}, 0.5, 0.4);
    addMesh(w);
    addSkeleton(w);
    addClips(w);
    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&w.gltf, out, false, true))
      throw std::runtime_error("tinygltf failed to serialise");
    const std::string bytes = out.str();
    std::ofstream file(argv[1], std::ios::binary | std::ios::trunc);
    if (!file.write(bytes.data(), std::streamsize(bytes.size())))
      throw std::runtime_error(std::string("cannot write ") + argv[1]);
    std::printf("make_astronaut: wrote %s (%zu bytes)\n", argv[1], bytes.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_astronaut: %s\n", e.what());
    return 1;
  }
  return 0;
}
