// Sampling and skinning tests: keys reproduce exactly, LINEAR/STEP/CUBICSPLINE between keys
// follow the glTF formulas, bind-pose skinning reproduces the bind mesh, blending is shortest-path.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "astronaut/animation.h"
#include "astronaut/cpu_skinning.h"
#include "astronaut/fallback_figure.h"
#include "astronaut/gltf_model.h"
#include "common/test_paths.h"

using namespace terranaut::astronaut;
using terranaut::testing::sourceDir;

namespace {

Model load(const std::string& rel) {
  return loadModel((sourceDir() / rel).string());
}

glm::vec4 channelValue(const Channel& ch, std::size_t k) {
  const std::size_t n = ch.path == TargetPath::Rotation ? 4 : 3;
  const std::size_t stride = n * (ch.interpolation == Interpolation::CubicSpline ? 3 : 1);
  const std::size_t off = ch.interpolation == Interpolation::CubicSpline ? n : 0;
  glm::vec4 v(0.0f);
  for (std::size_t i = 0; i < n; ++i)
    v[int(i)] = ch.values[k * stride + off + i];
  return v;
}

glm::vec4 poseValue(const Pose& p, const Channel& ch) {
  const Trs& t = p.local[std::size_t(ch.node)];
  switch (ch.path) {
  case TargetPath::Translation:
    return glm::vec4(t.translation, 0);
  case TargetPath::Scale:
    return glm::vec4(t.scale, 0);
  default:
    return {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w};
  }
}

// One-node model with a single hand-built channel.
Model oneChannelModel(Channel ch) {
  Model m;
  m.nodes.push_back(Node{});
  m.roots = {0};
  ch.node = 0;
  Clip c;
  c.name = "test";
  c.duration = ch.times.back();
  c.channels.push_back(std::move(ch));
  m.clips.push_back(std::move(c));
  return m;
}

} // namespace

TEST(Animation, PosesAtKeyframesEqualTheKeys) {
  for (const char* file :
       {"tests/data/gltf/Fox.gltf", "tests/data/gltf/RiggedFigure.gltf", "assets/astronaut.glb"}) {
    SCOPED_TRACE(file);
    const Model m = load(file);
    for (const Clip& clip : m.clips)
      for (const Channel& ch : clip.channels)
        for (std::size_t k = 0; k < ch.times.size(); ++k) {
          const Pose p = sampleClip(m, clip, ch.times[k], Wrap::Clamp);
          const glm::vec4 want = channelValue(ch, k), got = poseValue(p, ch);
          if (ch.path == TargetPath::Rotation)
            ASSERT_GT(std::abs(glm::dot(want, got)), 1.0f - 1e-6f) << clip.name << " key " << k;
          else
            ASSERT_LT(glm::length(want - got), 1e-5f) << clip.name << " key " << k;
        }
  }
}

TEST(Animation, LinearMidpointsSlerpAndLerp) {
  const Model m = load("tests/data/gltf/Fox.gltf");
  const Clip& walk = m.clips[std::size_t(m.findClip("Walk"))];
  for (const Channel& ch : walk.channels) {
    for (std::size_t k = 0; k + 1 < ch.times.size(); ++k) {
      const float t = 0.5f * (ch.times[k] + ch.times[k + 1]);
      const glm::vec4 got = poseValue(sampleClip(m, walk, t, Wrap::Clamp), ch);
      const glm::vec4 a = channelValue(ch, k), b = channelValue(ch, k + 1);
      if (ch.path == TargetPath::Rotation) {
        glm::quat qa(a.w, a.x, a.y, a.z), qb(b.w, b.x, b.y, b.z);
        if (glm::dot(qa, qb) < 0)
          qb = -qb;
        const glm::quat want = glm::normalize(qa + qb); // the slerp midpoint bisects the arc
        ASSERT_GT(std::abs(glm::dot(want, glm::quat(got.w, got.x, got.y, got.z))), 1.0f - 1e-6f);
      } else {
        ASSERT_LT(glm::length(got - 0.5f * (a + b)), 1e-5f);
      }
    }
  }
}

TEST(Animation, SlerpTakesTheShortestPathAtQuarterPoints) {
  const glm::quat a = glm::angleAxis(0.0f, glm::vec3(0, 1, 0));
  const glm::quat b = -glm::angleAxis(2.0f, glm::vec3(0, 1, 0)); // same rotation, opposite hemisphere
  const glm::quat q = slerpShortest(a, b, 0.25f);
  EXPECT_NEAR(glm::angle(q), 0.5f, 1e-4f);
}

TEST(Animation, StepHoldsThePreviousKey) {
  Channel ch;
  ch.path = TargetPath::Translation;
  ch.interpolation = Interpolation::Step;
  ch.times = {0.0f, 1.0f, 2.0f};
  ch.values = {0, 0, 0, 5, 0, 0, 9, 0, 0};
  const Model m = oneChannelModel(ch);
  EXPECT_EQ(sampleClip(m, m.clips[0], 0.99f, Wrap::Clamp).local[0].translation.x, 0.0f);
  EXPECT_EQ(sampleClip(m, m.clips[0], 1.0f, Wrap::Clamp).local[0].translation.x, 5.0f);
  EXPECT_EQ(sampleClip(m, m.clips[0], 1.7f, Wrap::Clamp).local[0].translation.x, 5.0f);
  EXPECT_EQ(sampleClip(m, m.clips[0], 5.0f, Wrap::Clamp).local[0].translation.x, 9.0f);
  EXPECT_EQ(sampleClip(m, m.clips[0], 2.5f, Wrap::Loop).local[0].translation.x, 0.0f); // wraps to 0.5
}

TEST(Animation, CubicSplineFollowsTheGltfHermiteFormula) {
  Channel ch;
  ch.path = TargetPath::Translation;
  ch.interpolation = Interpolation::CubicSpline;
  ch.times = {0.5f, 2.5f}; // key interval 2 s: tangents must be scaled by it
  // key 0: in (9,9,9), value (1,2,3), out (4,-2,0); key 1: in (-1,6,2), value (3,0,1), out (7,7,7)
  ch.values = {9, 9, 9, 1, 2, 3, 4, -2, 0, -1, 6, 2, 3, 0, 1, 7, 7, 7};
  const Model m = oneChannelModel(ch);
  for (float t : {0.5f, 0.9f, 1.5f, 2.2f, 2.5f}) {
    const float td = 2.0f, s = (t - 0.5f) / td;
    const float h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s,
                h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
    const glm::vec3 want = h00 * glm::vec3(1, 2, 3) + h10 * td * glm::vec3(4, -2, 0) +
                           h01 * glm::vec3(3, 0, 1) + h11 * td * glm::vec3(-1, 6, 2);
    const glm::vec3 got = sampleClip(m, m.clips[0], t, Wrap::Clamp).local[0].translation;
    EXPECT_LT(glm::length(got - want), 1e-5f) << "t=" << t;
  }
  // Cubic rotations are normalised.
  Channel r;
  r.path = TargetPath::Rotation;
  r.interpolation = Interpolation::CubicSpline;
  r.times = {0.0f, 1.0f};
  r.values = {0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0.7071068f, 0, 0.7071068f, 0, 0, 0, 0};
  const Model mr = oneChannelModel(r);
  EXPECT_NEAR(glm::length(sampleClip(mr, mr.clips[0], 0.4f, Wrap::Clamp).local[0].rotation), 1.0f, 1e-6f);
}

TEST(Animation, BlendEndsAreTheInputs) {
  const Model m = load("assets/astronaut.glb");
  const Pose a = sampleClip(m, m.clips[0], 0.3f, Wrap::Loop), b = sampleClip(m, m.clips[1], 0.6f, Wrap::Loop);
  Pose out;
  blendPoses(a, b, 0.0f, out);
  for (std::size_t i = 0; i < a.local.size(); ++i)
    EXPECT_GT(std::abs(glm::dot(out.local[i].rotation, a.local[i].rotation)), 1 - 1e-6f);
  blendPoses(a, b, 1.0f, out);
  for (std::size_t i = 0; i < a.local.size(); ++i)
    EXPECT_LT(glm::length(out.local[i].translation - b.local[i].translation), 1e-6f);
}

TEST(CpuSkinning, BindPoseReproducesTheBindMesh) {
  for (const char* file : {"tests/data/gltf/Fox.gltf", "tests/data/gltf/RiggedFigure.gltf",
                           "tests/data/gltf/RiggedSimple.gltf", "assets/astronaut.glb"}) {
    SCOPED_TRACE(file);
    const Model m = load(file);
    const SkinnedMesh s = skinModel(m, restPose(m));
    // At rest global(joint) * IBM is one common matrix C for every joint (identity for the
    // astronaut and Fox; the root's Z-up fix for the Cesium models), so skinning yields C * bind.
    std::vector<glm::mat4> globals, mats;
    evaluateGlobals(m, restPose(m), globals);
    skinMatrices(m, 0, globals, mats);
    const glm::mat4 c = mats[0];
    for (const glm::mat4& x : mats)
      for (int k = 0; k < 4; ++k)
        ASSERT_LT(glm::length(x[k] - c[k]), 1e-4f);
    const glm::mat3 cn = glm::transpose(glm::inverse(glm::mat3(c)));
    float scale = 0.0f;
    for (const glm::vec4& p : m.positions)
      scale = std::max(scale, glm::length(glm::vec3(p)));
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      ASSERT_LT(glm::length(s.positions[v] - c * m.positions[v]), 1e-4f * scale) << "vertex " << v;
      ASSERT_GT(glm::dot(glm::vec3(s.normals[v]), glm::normalize(cn * glm::vec3(m.normals[v]))), 0.9999f)
          << "vertex " << v;
    }
  }
}

TEST(CpuSkinning, BlendsJointMatricesByWeight) {
  const std::vector<glm::vec4> pos = {{1, 0, 0, 1}}, nrm = {{0, 1, 0, 0}};
  const std::vector<glm::uvec4> jnt = {{0, 1, 0, 0}};
  const std::vector<glm::vec4> wgt = {{0.25f, 0.75f, 0, 0}};
  const std::vector<glm::mat4> mats = {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(0, 4, 0))};
  std::vector<glm::vec4> op(1), on(1);
  skinVertices(pos, nrm, jnt, wgt, mats, 0, 1, op, on);
  EXPECT_LT(glm::length(op[0] - glm::vec4(1, 3, 0, 1)), 1e-6f);
  EXPECT_LT(glm::length(on[0] - glm::vec4(0, 1, 0, 0)), 1e-6f);
}

TEST(FallbackFigure, IsAValidSkinnedModel) {
  const Model m = makeFallbackFigure();
  ASSERT_EQ(m.skins.size(), 1u);
  EXPECT_EQ(m.skins[0].joints.size(), 1u);
  ASSERT_FALSE(m.meshes.empty());
  EXPECT_EQ(m.positions.size(), m.normals.size());
  EXPECT_EQ(m.positions.size(), m.weights.size());
  EXPECT_EQ(m.indices.size() % 3, 0u);
  for (std::uint32_t i : m.indices)
    ASSERT_LT(i, m.positions.size());
  for (const glm::uvec4& j : m.joints)
    ASSERT_EQ(j.x, 0u);
  float lo = 1e9f, hi = -1e9f;
  for (const glm::vec4& p : m.positions)
    lo = std::min(lo, p.y), hi = std::max(hi, p.y);
  EXPECT_NEAR(lo, 0.0f, 1e-4f);
  EXPECT_NEAR(hi, 1.8f, 1e-4f);
  ASSERT_GE(m.findClip("Idle"), 0);
  const SkinnedMesh s = skinModel(m, sampleClip(m, m.clips[0], 1.0f, Wrap::Loop));
  EXPECT_NEAR(s.positions[0].y - m.positions[0].y, 0.03f, 1e-5f); // the bob lifts the whole figure
}
