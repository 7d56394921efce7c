// Animation conversion for the glTF loader: validates samplers (times, counts, interpolation)
// and flattens each channel's keys so sampling needs no tinygltf types.
#include <cmath>

#include <glm/gtx/matrix_decompose.hpp>

#include "astronaut/gltf_import.h"

namespace terranaut::astronaut::detail {

void importClips(const AccessorContext& ctx, Model& model) {
  const tinygltf::Model& g = ctx.gltf;
  for (std::size_t a = 0; a < g.animations.size(); ++a) {
    const tinygltf::Animation& src = g.animations[a];
    Clip clip;
    clip.name = src.name.empty() ? "clip" + std::to_string(a) : src.name;
    const std::string where = "animation " + std::to_string(a) + " '" + clip.name + "'";
    if (src.channels.empty())
      fail(ctx.file, where + " has no channels");
    for (std::size_t c = 0; c < src.channels.size(); ++c) {
      const tinygltf::AnimationChannel& ch = src.channels[c];
      const std::string cw = where + " channel " + std::to_string(c);
      if (ch.target_path == "weights")
        continue; // morph targets are not supported; the rest still plays
      Channel out;
      int components = 3;
      if (ch.target_path == "translation")
        out.path = TargetPath::Translation;
      else if (ch.target_path == "rotation")
        out.path = TargetPath::Rotation, components = 4;
      else if (ch.target_path == "scale")
        out.path = TargetPath::Scale;
      else
        fail(ctx.file, cw + ": unknown target path '" + ch.target_path + "'");
      if (ch.target_node < 0)
        continue; // targets defined by extensions only
      if (std::size_t(ch.target_node) >= model.nodes.size())
        fail(ctx.file, cw + " targets missing node " + std::to_string(ch.target_node));
      out.node = ch.target_node;
      if (ch.sampler < 0 || std::size_t(ch.sampler) >= src.samplers.size())
        fail(ctx.file, cw + " refers to missing sampler " + std::to_string(ch.sampler));
      const tinygltf::AnimationSampler& s = src.samplers[std::size_t(ch.sampler)];
      if (s.interpolation.empty() || s.interpolation == "LINEAR")
        out.interpolation = Interpolation::Linear;
      else if (s.interpolation == "STEP")
        out.interpolation = Interpolation::Step;
      else if (s.interpolation == "CUBICSPLINE")
        out.interpolation = Interpolation::CubicSpline;
      else
        fail(ctx.file, cw + ": unknown interpolation '" + s.interpolation + "'");
      out.times = readFloats(ctx, s.input, 1, "animation input");
      for (std::size_t k = 0; k < out.times.size(); ++k) {
        if (out.times[k] < 0.0f)
          fail(ctx.file, cw + ": negative key time");
        if (k > 0 && out.times[k] < out.times[k - 1])
          fail(ctx.file, cw + ": key times decrease at key " + std::to_string(k));
      }
      out.values = readFloats(ctx, s.output, components, "animation output");
      const bool cubic = out.interpolation == Interpolation::CubicSpline;
      const std::size_t keys = out.times.size(), perKey = std::size_t(components) * (cubic ? 3 : 1);
      if (out.values.size() != keys * perKey)
        fail(ctx.file, cw + ": output has " + std::to_string(out.values.size() / std::size_t(components)) +
                           " elements for " + std::to_string(keys) + " keys");
      if (cubic && keys < 2)
        fail(ctx.file, cw + ": CUBICSPLINE needs at least 2 keys");
      if (out.path == TargetPath::Rotation) {
        const std::size_t valueOffset = cubic ? 4 : 0; // cubic keys are (in-tangent, value, out-tangent)
        for (std::size_t k = 0; k < keys; ++k) {
          float* q = &out.values[k * perKey + valueOffset];
          const float len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
          if (!(len > 1e-6f))
            fail(ctx.file, cw + ": zero rotation quaternion at key " + std::to_string(k));
          for (int i = 0; i < 4; ++i)
            q[i] /= len;
        }
      }
      Node& node = model.nodes[std::size_t(out.node)];
      if (node.useMatrix) { // glTF forbids animating matrix nodes; be lenient and switch it to TRS
        glm::vec3 skew;
        glm::vec4 perspective;
        if (!glm::decompose(node.matrix, node.rest.scale, node.rest.rotation, node.rest.translation, skew,
                            perspective))
          fail(ctx.file, cw + ": animated node " + std::to_string(out.node) + " has a singular matrix");
        node.rest.rotation = glm::normalize(node.rest.rotation);
        node.useMatrix = false;
      }
      clip.duration = std::max(clip.duration, out.times.back());
      clip.channels.push_back(std::move(out));
    }
    model.clips.push_back(std::move(clip));
  }
}

} // namespace terranaut::astronaut::detail
