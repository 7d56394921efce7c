// Mesh conversion for the glTF loader: flattens every primitive into the Model's shared vertex and
// index arrays, converts strips/fans to lists, generates missing normals and cleans skin weights.
#include <cmath>
#include <numeric>

#include "astronaut/gltf_import.h"

namespace terranaut::astronaut::detail {
namespace {

struct Attributes {
  std::vector<glm::vec3> pos, nrm;
  std::vector<glm::vec2> uv;
  std::vector<glm::uvec4> joints;
  std::vector<glm::vec4> weights;
};

int attribute(const tinygltf::Primitive& p, const char* name) {
  auto it = p.attributes.find(name);
  return it == p.attributes.end() ? -1 : it->second;
}

template <class V> std::vector<V> toVectors(const std::vector<float>& f) {
  constexpr int n = V::length();
  std::vector<V> out(f.size() / n);
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int c = 0; c < n; ++c)
      out[i][c] = f[i * n + std::size_t(c)];
  return out;
}

std::vector<std::uint32_t> toTriangleList(const std::vector<std::uint32_t>& idx, int mode) {
  std::vector<std::uint32_t> out;
  if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (std::size_t i = 2; i < idx.size(); ++i) {
      const bool odd = (i % 2) == 1;
      out.insert(out.end(), {idx[i - 2 + (odd ? 1 : 0)], idx[i - 1 - (odd ? 1 : 0)], idx[i]});
    }
  } else {
    for (std::size_t i = 2; i < idx.size(); ++i)
      out.insert(out.end(), {idx[0], idx[i - 1], idx[i]});
  }
  return out;
}

// Un-welds so each triangle owns its three vertices (flat normals cannot share vertices).
void unweld(Attributes& a, std::vector<std::uint32_t>& idx) {
  Attributes b;
  auto pick = [&](auto& dst, const auto& src) {
    if (src.empty())
      return;
    dst.reserve(idx.size());
    for (std::uint32_t i : idx)
      dst.push_back(src[i]);
  };
  pick(b.pos, a.pos);
  pick(b.uv, a.uv);
  pick(b.joints, a.joints);
  pick(b.weights, a.weights);
  a = std::move(b);
  std::iota(idx.begin(), idx.end(), 0u);
}

void generateNormals(Attributes& a, const std::vector<std::uint32_t>& idx) {
  a.nrm.assign(a.pos.size(), glm::vec3(0.0f));
  for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
    const glm::vec3 e1 = a.pos[idx[t + 1]] - a.pos[idx[t]], e2 = a.pos[idx[t + 2]] - a.pos[idx[t]];
    const glm::vec3 n = glm::cross(e1, e2); // length = 2 * area: area weighting for smooth normals
    for (int k = 0; k < 3; ++k)
      a.nrm[idx[t + std::size_t(k)]] += n;
  }
}

} // namespace

void importMeshes(const AccessorContext& ctx, const LoadOptions& options, Model& model,
                  std::vector<int>& meshMaxJoint) {
  const tinygltf::Model& g = ctx.gltf;
  meshMaxJoint.assign(g.meshes.size(), -1);
  for (std::size_t m = 0; m < g.meshes.size(); ++m) {
    Mesh mesh;
    mesh.name = g.meshes[m].name;
    for (std::size_t pi = 0; pi < g.meshes[m].primitives.size(); ++pi) {
      const tinygltf::Primitive& src = g.meshes[m].primitives[pi];
      const std::string where = "mesh " + std::to_string(m) + " primitive " + std::to_string(pi);
      const int mode = src.mode < 0 ? TINYGLTF_MODE_TRIANGLES : src.mode;
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          mode != TINYGLTF_MODE_TRIANGLE_FAN)
        fail(ctx.file,
             where + ": only triangle primitives are supported (mode " + std::to_string(mode) + ")");
      const int posIndex = attribute(src, "POSITION");
      if (posIndex < 0)
        fail(ctx.file, where + " has no POSITION");
      Attributes a;
      a.pos = toVectors<glm::vec3>(readFloats(ctx, posIndex, 3, "POSITION", true));
      const std::size_t n = a.pos.size();
      auto checkCount = [&](std::size_t count, const char* what) {
        if (count != n)
          fail(ctx.file, where + ": " + what + " has " + std::to_string(count) + " elements, POSITION has " +
                             std::to_string(n));
      };
      if (const int i = attribute(src, "NORMAL"); i >= 0) {
        a.nrm = toVectors<glm::vec3>(readFloats(ctx, i, 3, "NORMAL"));
        checkCount(a.nrm.size(), "NORMAL");
      }
      if (const int i = attribute(src, "TEXCOORD_0"); i >= 0) {
        a.uv = toVectors<glm::vec2>(readFloats(ctx, i, 2, "TEXCOORD_0"));
        checkCount(a.uv.size(), "TEXCOORD_0");
      }
      const int ji = attribute(src, "JOINTS_0"), wi = attribute(src, "WEIGHTS_0");
      if ((ji >= 0) != (wi >= 0))
        fail(ctx.file, where + ": JOINTS_0 and WEIGHTS_0 must come together");
      if (ji >= 0) {
        const std::vector<std::uint32_t> j = readUints(ctx, ji, 4, "JOINTS_0");
        if (ctx.gltf.accessors[std::size_t(ji)].componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
          fail(ctx.file, where + ": JOINTS_0 must be unsigned byte or short");
        a.joints.resize(j.size() / 4);
        for (std::size_t v = 0; v < a.joints.size(); ++v)
          a.joints[v] = {j[v * 4], j[v * 4 + 1], j[v * 4 + 2], j[v * 4 + 3]};
        a.weights = toVectors<glm::vec4>(readFloats(ctx, wi, 4, "WEIGHTS_0"));
        checkCount(a.joints.size(), "JOINTS_0");
        checkCount(a.weights.size(), "WEIGHTS_0");
      }
      std::vector<std::uint32_t> idx;
      if (src.indices >= 0) {
        idx = readUints(ctx, src.indices, 1, "indices");
        for (std::size_t k = 0; k < idx.size(); ++k)
          if (idx[k] >= n)
            fail(ctx.file, where + ": index " + std::to_string(idx[k]) + " at position " + std::to_string(k) +
                               " is past the vertex count " + std::to_string(n));
      } else {
        idx.resize(n);
        std::iota(idx.begin(), idx.end(), 0u);
      }
      if (mode != TINYGLTF_MODE_TRIANGLES)
        idx = toTriangleList(idx, mode);
      if (idx.size() % 3 != 0)
        fail(ctx.file, where + ": " + std::to_string(idx.size()) + " indices is not a multiple of 3");
      if (idx.empty())
        fail(ctx.file, where + " has no triangles");
      if (a.nrm.empty()) {
        if (options.missingNormals == MissingNormals::Flat)
          unweld(a, idx);
        generateNormals(a, idx);
      }
      for (glm::vec3& v : a.nrm) {
        const float len = glm::length(v);
        v = len > 1e-20f ? v / len : glm::vec3(0, 1, 0);
      }
      Primitive prim;
      prim.skinned = !a.joints.empty();
      for (std::size_t v = 0; v < a.joints.size(); ++v) {
        glm::vec4& w = a.weights[v];
        for (int c = 0; c < 4; ++c)
          if (!(w[c] > 0.0f))
            w[c] = 0.0f; // negative weights are invalid; drop them
        const float sum = w.x + w.y + w.z + w.w;
        if (!(sum > 1e-6f))
          fail(ctx.file, where + ": vertex " + std::to_string(v) + " has all-zero skin weights");
        w /= sum;
        for (int c = 0; c < 4; ++c) {
          if (w[c] == 0.0f)
            a.joints[v][c] = 0; // unused slots must not index past the skin on the GPU
          else
            meshMaxJoint[m] = std::max(meshMaxJoint[m], int(a.joints[v][c]));
        }
      }
      const std::size_t base = model.positions.size();
      if (base + a.pos.size() > 0xFFFFFFFFull || model.indices.size() + idx.size() > 0xFFFFFFFFull)
        fail(ctx.file, where + ": model has more than 2^32 vertices or indices");
      prim.firstVertex = std::uint32_t(base);
      prim.vertexCount = std::uint32_t(a.pos.size());
      prim.firstIndex = std::uint32_t(model.indices.size());
      prim.indexCount = std::uint32_t(idx.size());
      prim.material = src.material < 0 ? -1 : src.material;
      for (std::size_t v = 0; v < a.pos.size(); ++v) {
        model.positions.emplace_back(a.pos[v], 1.0f);
        model.normals.emplace_back(a.nrm[v], 0.0f);
        model.uvs.push_back(a.uv.empty() ? glm::vec2(0.0f) : a.uv[v]);
        model.joints.push_back(a.joints.empty() ? glm::uvec4(0) : a.joints[v]);
        model.weights.push_back(a.weights.empty() ? glm::vec4(1, 0, 0, 0) : a.weights[v]);
      }
      for (std::uint32_t i : idx)
        model.indices.push_back(std::uint32_t(base) + i);
      mesh.primitives.push_back(prim);
    }
    if (mesh.primitives.empty())
      fail(ctx.file, "mesh " + std::to_string(m) + " has no primitives");
    model.meshes.push_back(std::move(mesh));
  }
}

} // namespace terranaut::astronaut::detail
