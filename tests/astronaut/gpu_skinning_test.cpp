// GPU skinning against the CPU reference (skinModel) on the same poses, the ping-pong previous-frame
// buffer, and the skinning pass's place in the renderer's frame graph.
#include "astronaut/cpu_skinning.h"
#include "astronaut/fallback_figure.h"
#include "astronaut/gltf_model.h"
#include "astronaut/gpu/astronaut_renderer.h"
#include "common/gl_test_context.h"
#include "common/test_paths.h"
#include "gl/debug_output.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>

namespace terranaut::testing {
namespace {

using namespace astronaut;
using gpu::AstronautRenderer;
using gpu::SkinnedVertex;

constexpr float kTolerance = 1e-4f;

Model load(const char* rel) {
  return loadModel((sourceDir() / rel).string());
}

std::vector<SkinnedVertex> skinOnGpu(AstronautRenderer& r, const Pose& pose, const glm::mat4& modelMatrix) {
  r.setPose(pose, modelMatrix);
  r.skinNow();
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  return r.readSkinned();
}

struct Diff {
  float position = 0.0f, normal = 0.0f;
};
Diff compare(const SkinnedMesh& cpu, const std::vector<SkinnedVertex>& gpu, const glm::mat4& modelMatrix) {
  Diff d;
  const glm::mat3 normalMat = glm::transpose(glm::inverse(glm::mat3(modelMatrix)));
  for (std::size_t v = 0; v < gpu.size(); ++v) {
    const glm::vec3 p = glm::vec3(modelMatrix * glm::vec4(glm::vec3(cpu.positions[v]), 1.0f));
    const glm::vec3 n = glm::normalize(normalMat * glm::vec3(cpu.normals[v]));
    d.position = std::max(d.position, glm::length(p - glm::vec3(gpu[v].position)));
    d.normal = std::max(d.normal, glm::length(n - glm::vec3(gpu[v].normal)));
  }
  return d;
}

void expectGpuMatchesCpu(const Model& model, const glm::mat4& modelMatrix) {
  AstronautRenderer r(model, shaderLoader());
  ASSERT_EQ(r.vertexCount(), model.positions.size());
  std::vector<std::pair<int, float>> cases = {{-1, 0.0f}}; // -1: rest pose
  for (std::size_t c = 0; c < model.clips.size(); ++c)
    for (float f : {0.0f, 0.37f, 0.81f})
      cases.emplace_back(int(c), f * model.clips[c].duration);
  for (const auto& [clip, t] : cases) {
    const Pose pose =
        clip < 0 ? restPose(model) : sampleClip(model, model.clips[std::size_t(clip)], t, Wrap::Clamp);
    const SkinnedMesh cpu = skinModel(model, pose);
    const std::vector<SkinnedVertex> gpuOut = skinOnGpu(r, pose, modelMatrix);
    ASSERT_EQ(gpuOut.size(), cpu.positions.size());
    const Diff d = compare(cpu, gpuOut, modelMatrix);
    const std::string what =
        (clip < 0 ? std::string("rest") : model.clips[std::size_t(clip)].name) + " t=" + std::to_string(t);
    EXPECT_LT(d.position, kTolerance) << what;
    EXPECT_LT(d.normal, kTolerance) << what;
  }
}

class GpuSkinning : public ::testing::TestWithParam<const char*> {};

TEST_P(GpuSkinning, EqualsCpuReference) {
  REQUIRE_GL();
  const std::string file = GetParam();
  const Model model = file == "fallback" ? makeFallbackFigure() : load(GetParam());
  expectGpuMatchesCpu(model, glm::mat4(1.0f));
  EXPECT_NO_GL_ERRORS();
}

INSTANTIATE_TEST_SUITE_P(
    Models, GpuSkinning,
    ::testing::Values("assets/astronaut.glb", "tests/data/gltf/Fox.gltf", "tests/data/gltf/RiggedFigure.gltf",
                      "tests/data/gltf/RiggedSimple.gltf", "tests/data/gltf/SimpleSkin.gltf", "fallback"),
    [](const auto& info) {
      std::string s = std::filesystem::path(info.param).stem().string();
      std::erase_if(s, [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); });
      return s;
    });

// The model matrix places the skinned result in the world (rotation + translation + uniform scale).
TEST(GpuSkinningWorld, ModelMatrixIsApplied) {
  REQUIRE_GL();
  const Model model = load("assets/astronaut.glb");
  const glm::mat4 m = glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(3.0f, 20.0f, -1.0f)),
                                             0.7f, glm::normalize(glm::vec3(0.3f, 1.0f, 0.2f))),
                                 glm::vec3(1.25f));
  expectGpuMatchesCpu(model, m);
  EXPECT_NO_GL_ERRORS();
}

float maxPositionDelta(const std::vector<SkinnedVertex>& a, const std::vector<SkinnedVertex>& b) {
  float d = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i)
    d = std::max(d, glm::length(a[i].position - b[i].position));
  return d;
}

TEST(GpuSkinningHistory, PreviousBufferHoldsLastFramesPose) {
  REQUIRE_GL();
  const Model model = load("assets/astronaut.glb");
  const Clip& walk = model.clips[std::size_t(model.findClip("Walk"))];
  AstronautRenderer r(model, shaderLoader());
  const std::vector<SkinnedVertex> a =
      skinOnGpu(r, sampleClip(model, walk, 0.10f, Wrap::Loop), glm::mat4(1.0f));
  // First frame: no history, so the previous buffer is this frame's (zero motion, not garbage).
  EXPECT_EQ(maxPositionDelta(r.readSkinned(true), a), 0.0f);
  const std::vector<SkinnedVertex> b =
      skinOnGpu(r, sampleClip(model, walk, 0.30f, Wrap::Loop), glm::mat4(1.0f));
  EXPECT_GT(maxPositionDelta(a, b), 0.05f) << "the walk moves the limbs between the two times";
  EXPECT_EQ(maxPositionDelta(r.readSkinned(true), a), 0.0f);
  EXPECT_EQ(maxPositionDelta(r.readSkinned(false), b), 0.0f);
  const std::vector<SkinnedVertex> c =
      skinOnGpu(r, sampleClip(model, walk, 0.50f, Wrap::Loop), glm::mat4(1.0f));
  EXPECT_EQ(maxPositionDelta(r.readSkinned(true), b), 0.0f);
  // Skinning again without a new pose means nothing moved: previous == current.
  r.skinNow();
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  EXPECT_EQ(maxPositionDelta(r.readSkinned(true), c), 0.0f);
  EXPECT_NO_GL_ERRORS();
}

// Joint indices past 256 (the palette is an unsized SSBO array).
TEST(GpuSkinningPalette, JointIndicesPast256) {
  REQUIRE_GL();
  Model model = load("tests/data/gltf/RiggedFigure.gltf");
  // Pad the skin with 300 extra copies of its first joint and remap vertices onto the tail copies.
  Skin& skin = model.skins[0];
  const std::size_t original = skin.joints.size();
  for (int i = 0; i < 300; ++i) {
    skin.joints.push_back(skin.joints[i % original]);
    skin.inverseBind.push_back(skin.inverseBind[i % original]);
  }
  // Entry original * 14 + j holds a copy of joint j, and lies past 256 for RiggedFigure's 19 joints.
  for (glm::uvec4& j : model.joints)
    j += glm::uvec4(std::uint32_t(original) * 14u);
  ASSERT_GT(original * 14, 256u);
  ASSERT_LT(original * 15, skin.joints.size());
  expectGpuMatchesCpu(model, glm::mat4(1.0f));
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::testing
