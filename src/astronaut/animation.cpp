// Keyframe sampling (LINEAR / STEP / CUBICSPLINE as the glTF spec defines them), pose evaluation
// and pose blending.
#include "astronaut/animation.h"

#include <algorithm>
#include <cmath>

namespace terranaut::astronaut {

glm::quat slerpShortest(const glm::quat& a, glm::quat const& bIn, float t) {
  glm::quat b = bIn;
  float d = glm::dot(a, b);
  if (d < 0.0f) {
    b = -b;
    d = -d;
  }
  if (d > 0.9995f)
    return glm::normalize(glm::quat(a * (1.0f - t) + b * t)); // nearly parallel: nlerp is exact enough
  const float theta = std::acos(std::min(d, 1.0f));
  const float s = std::sin(theta);
  return glm::normalize(glm::quat(a * (std::sin((1.0f - t) * theta) / s) + b * (std::sin(t * theta) / s)));
}

Pose restPose(const Model& model) {
  Pose p;
  p.local.reserve(model.nodes.size());
  for (const Node& n : model.nodes)
    p.local.push_back(n.rest);
  return p;
}

void sampleChannel(const Channel& ch, float t, float* out) {
  const int n = ch.path == TargetPath::Rotation ? 4 : 3;
  const bool cubic = ch.interpolation == Interpolation::CubicSpline;
  const std::size_t stride = std::size_t(n) * (cubic ? 3 : 1), valueOffset = cubic ? std::size_t(n) : 0;
  const std::size_t keys = ch.times.size();
  auto value = [&](std::size_t k) { return &ch.values[k * stride + valueOffset]; };
  auto copy = [&](const float* v) { std::copy(v, v + n, out); };
  if (keys == 1 || t <= ch.times.front())
    return copy(value(0));
  if (t >= ch.times.back())
    return copy(value(keys - 1));
  const std::size_t k1 =
      std::size_t(std::upper_bound(ch.times.begin(), ch.times.end(), t) - ch.times.begin());
  const std::size_t k0 = k1 - 1;
  const float t0 = ch.times[k0], td = ch.times[k1] - t0;
  if (ch.interpolation == Interpolation::Step)
    return copy(value(k0));
  if (!(td > 0.0f))
    return copy(value(k1));
  const float s = (t - t0) / td;
  if (cubic) {
    // glTF Hermite spline: tangents are per-second, so they scale by the key interval td.
    const float s2 = s * s, s3 = s2 * s;
    const float h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    const float* v0 = value(k0);
    const float* b0 = &ch.values[k0 * stride + 2 * std::size_t(n)]; // out-tangent of k0
    const float* v1 = value(k1);
    const float* a1 = &ch.values[k1 * stride]; // in-tangent of k1
    for (int i = 0; i < n; ++i)
      out[i] = h00 * v0[i] + h10 * td * b0[i] + h01 * v1[i] + h11 * td * a1[i];
    if (n == 4) {
      const float len = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3]);
      if (len > 1e-12f)
        for (int i = 0; i < 4; ++i)
          out[i] /= len;
      else
        copy(v0);
    }
    return;
  }
  const float* v0 = value(k0);
  const float* v1 = value(k1);
  if (n == 4) {
    const glm::quat q =
        slerpShortest(glm::quat(v0[3], v0[0], v0[1], v0[2]), glm::quat(v1[3], v1[0], v1[1], v1[2]), s);
    out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
    return;
  }
  for (int i = 0; i < n; ++i)
    out[i] = v0[i] + (v1[i] - v0[i]) * s;
}

void sampleClip(const Model& model, const Clip& clip, float t, Wrap wrap, Pose& pose) {
  if (pose.local.size() != model.nodes.size())
    pose = restPose(model);
  if (wrap == Wrap::Loop) {
    t = clip.duration > 0.0f ? std::fmod(t, clip.duration) : 0.0f;
    if (t < 0.0f)
      t += clip.duration;
  }
  float v[4];
  for (const Channel& ch : clip.channels) {
    if (ch.node < 0 || std::size_t(ch.node) >= pose.local.size())
      continue;
    sampleChannel(ch, t, v);
    Trs& trs = pose.local[std::size_t(ch.node)];
    switch (ch.path) {
    case TargetPath::Translation:
      trs.translation = {v[0], v[1], v[2]};
      break;
    case TargetPath::Rotation:
      trs.rotation = glm::quat(v[3], v[0], v[1], v[2]);
      break;
    case TargetPath::Scale:
      trs.scale = {v[0], v[1], v[2]};
      break;
    }
  }
}

Pose sampleClip(const Model& model, const Clip& clip, float t, Wrap wrap) {
  Pose p = restPose(model);
  sampleClip(model, clip, t, wrap, p);
  return p;
}

void evaluateGlobals(const Model& model, const Pose& pose, std::vector<glm::mat4>& globals) {
  const std::size_t n = model.nodes.size();
  globals.assign(n, glm::mat4(1.0f));
  std::vector<char> done(n, 0);
  std::vector<int> chain;
  for (std::size_t i = 0; i < n; ++i) {
    // Walk up to the first finished ancestor, then resolve downwards (iterative: deep rigs are fine).
    for (int c = int(i); c >= 0 && !done[std::size_t(c)]; c = model.nodes[std::size_t(c)].parent)
      chain.push_back(c);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const Node& node = model.nodes[std::size_t(*it)];
      const glm::mat4 local = node.useMatrix ? node.matrix : trsToMatrix(pose.local[std::size_t(*it)]);
      globals[std::size_t(*it)] = node.parent >= 0 ? globals[std::size_t(node.parent)] * local : local;
      done[std::size_t(*it)] = 1;
    }
    chain.clear();
  }
}

void skinMatrices(const Model& model, int skin, const std::vector<glm::mat4>& globals,
                  std::vector<glm::mat4>& out) {
  const Skin& s = model.skins[std::size_t(skin)];
  out.resize(s.joints.size());
  for (std::size_t j = 0; j < s.joints.size(); ++j)
    out[j] = s.rootTransform * globals[std::size_t(s.joints[j])] * s.inverseBind[j];
}

void blendPoses(const Pose& a, const Pose& b, float t, Pose& out) {
  const std::size_t n = std::min(a.local.size(), b.local.size());
  out.local.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Trs &x = a.local[i], &y = b.local[i];
    out.local[i].translation = glm::mix(x.translation, y.translation, t);
    out.local[i].scale = glm::mix(x.scale, y.scale, t);
    out.local[i].rotation = slerpShortest(x.rotation, y.rotation, t);
  }
}

} // namespace terranaut::astronaut
