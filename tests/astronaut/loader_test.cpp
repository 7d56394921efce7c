// Loader tests: the Khronos samples, the generated asset's skeleton and clips, the broken corpus.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "astronaut/animation.h"
#include "astronaut/gltf_model.h"
#include "common/test_paths.h"

namespace fs = std::filesystem;
using namespace terranaut::astronaut;
using terranaut::testing::sourceDir;

namespace {

Model load(const std::string& rel, LoadOptions o = {}) {
  return loadModel((sourceDir() / rel).string(), o);
}

std::vector<std::string> clipNames(const Model& m) {
  std::vector<std::string> names;
  for (const Clip& c : m.clips)
    names.push_back(c.name);
  return names;
}

} // namespace

TEST(GltfLoader, SampleModelsLoadWithTheirSkinsAndClips) {
  struct Expect {
    const char* file;
    std::size_t joints;
    std::vector<std::string> clips;
    std::size_t vertices;
  };
  const Expect cases[] = {
      {"tests/data/gltf/Fox.gltf", 24, {"Survey", "Walk", "Run"}, 1728},
      {"tests/data/gltf/RiggedFigure.gltf", 19, {"clip0"}, 370},
      {"tests/data/gltf/RiggedSimple.gltf", 2, {"clip0"}, 96},
      {"tests/data/gltf/SimpleSkin.gltf",
       2,
       {"clip0"},
       24}, // no normals: un-welded for flat normals (8 tris)
  };
  for (const Expect& e : cases) {
    SCOPED_TRACE(e.file);
    const Model m = load(e.file);
    ASSERT_EQ(m.skins.size(), 1u);
    EXPECT_EQ(m.skins[0].joints.size(), e.joints);
    EXPECT_EQ(clipNames(m), e.clips);
    EXPECT_EQ(m.positions.size(), e.vertices);
    EXPECT_EQ(m.normals.size(), m.positions.size());
    for (const glm::vec4& n : m.normals)
      ASSERT_NEAR(glm::length(glm::vec3(n)), 1.0f, 1e-4f);
    for (std::uint32_t i : m.indices)
      ASSERT_LT(i, m.positions.size());
    for (std::size_t v = 0; v < m.weights.size(); ++v) {
      const glm::vec4 w = m.weights[v];
      ASSERT_NEAR(w.x + w.y + w.z + w.w, 1.0f, 1e-5f);
      for (int c = 0; c < 4; ++c)
        ASSERT_LT(m.joints[v][c], e.joints);
    }
    for (const Clip& c : m.clips)
      EXPECT_GT(c.duration, 0.0f);
  }
}

TEST(GltfLoader, FoxTextureIsDecodedToRgba8) {
  const Model m = load("tests/data/gltf/Fox.gltf");
  ASSERT_EQ(m.materials.size(), 1u);
  const int t = m.materials[0].baseColorTexture;
  ASSERT_GE(t, 0);
  EXPECT_EQ(m.textures[std::size_t(t)].width, 1024);
  EXPECT_EQ(m.textures[std::size_t(t)].height, 1024);
  EXPECT_EQ(m.textures[std::size_t(t)].rgba.size(), 1024u * 1024u * 4u);
  EXPECT_NEAR(m.materials[0].roughnessFactor, 0.58f, 1e-6f);
  EXPECT_EQ(m.materials[0].metallicFactor, 0.0f);
}

TEST(GltfLoader, MatrixRootsAreKept) {
  const Model m = load("tests/data/gltf/RiggedSimple.gltf");
  bool anyMatrix = false;
  for (const Node& n : m.nodes)
    anyMatrix = anyMatrix || n.useMatrix;
  EXPECT_TRUE(anyMatrix);
}

TEST(GltfLoader, GeneratedAstronautRoundTripsSkeletonAndClips) {
  const Model m = load("assets/astronaut.glb");
  ASSERT_EQ(m.skins.size(), 1u);
  const std::map<std::string, std::string> parents = {{"hips", ""},
                                                      {"spine", "hips"},
                                                      {"chest", "spine"},
                                                      {"neck", "chest"},
                                                      {"head", "neck"},
                                                      {"shoulder_L", "chest"},
                                                      {"upperArm_L", "shoulder_L"},
                                                      {"lowerArm_L", "upperArm_L"},
                                                      {"hand_L", "lowerArm_L"},
                                                      {"shoulder_R", "chest"},
                                                      {"upperArm_R", "shoulder_R"},
                                                      {"lowerArm_R", "upperArm_R"},
                                                      {"hand_R", "lowerArm_R"},
                                                      {"upperLeg_L", "hips"},
                                                      {"lowerLeg_L", "upperLeg_L"},
                                                      {"foot_L", "lowerLeg_L"},
                                                      {"upperLeg_R", "hips"},
                                                      {"lowerLeg_R", "upperLeg_R"},
                                                      {"foot_R", "lowerLeg_R"}};
  ASSERT_EQ(m.skins[0].joints.size(), parents.size());
  for (int j : m.skins[0].joints) {
    const Node& n = m.nodes[std::size_t(j)];
    ASSERT_TRUE(parents.count(n.name)) << n.name;
    EXPECT_EQ(n.parent < 0 ? std::string() : m.nodes[std::size_t(n.parent)].name, parents.at(n.name))
        << n.name;
  }
  EXPECT_EQ(clipNames(m), (std::vector<std::string>{"Idle", "Walk", "Run", "Jump"}));
  // Bind pose: global(joint) * IBM is the identity for every joint.
  std::vector<glm::mat4> globals, mats;
  evaluateGlobals(m, restPose(m), globals);
  skinMatrices(m, 0, globals, mats);
  for (const glm::mat4& s : mats)
    for (int c = 0; c < 4; ++c)
      ASSERT_LT(glm::length(s[c] - glm::mat4(1.0f)[c]), 1e-5f);
  // About 1.8 units tall, feet on y = 0, a lean triangle budget.
  float lo = 1e9f, hi = -1e9f;
  for (const glm::vec4& p : m.positions)
    lo = std::min(lo, p.y), hi = std::max(hi, p.y);
  EXPECT_NEAR(lo, 0.0f, 0.01f);
  EXPECT_NEAR(hi, 1.8f, 0.05f);
  EXPECT_LT(m.triangleCount(), 6000u);
  EXPECT_EQ(m.materials.size(), 4u);
  const int visor = [&] {
    for (std::size_t i = 0; i < m.materials.size(); ++i)
      if (m.materials[i].name == "visor")
        return int(i);
    return -1;
  }();
  ASSERT_GE(visor, 0);
  EXPECT_EQ(m.materials[std::size_t(visor)].metallicFactor, 1.0f);
}

TEST(GltfLoader, LoopingClipsAreSeamless) {
  const Model m = load("assets/astronaut.glb");
  for (const char* name : {"Idle", "Walk", "Run"}) {
    SCOPED_TRACE(name);
    const Clip& c = m.clips[std::size_t(m.findClip(name))];
    const Pose a = sampleClip(m, c, 0.0f, Wrap::Clamp), b = sampleClip(m, c, c.duration, Wrap::Clamp);
    for (std::size_t i = 0; i < a.local.size(); ++i) {
      EXPECT_LT(glm::length(a.local[i].translation - b.local[i].translation), 1e-6f);
      EXPECT_GT(std::abs(glm::dot(a.local[i].rotation, b.local[i].rotation)), 1.0f - 1e-6f);
    }
  }
}

TEST(GltfLoader, Fbx2GltfFixIsAnOption) {
  const Model plain = load("tests/data/gltf/RiggedSimple.gltf");
  const Model fixed =
      load("tests/data/gltf/RiggedSimple.gltf", LoadOptions{.armatureFix = ArmatureFix::Fbx2Gltf});
  EXPECT_EQ(plain.skins[0].rootTransform, glm::mat4(1.0f));
  const glm::vec4 p =
      fixed.skins[0].rootTransform * glm::vec4(0, 0, 100, 1); // +Z*100 -> -Y*1 under rotX(90)*0.01
  EXPECT_NEAR(p.y, -1.0f, 1e-5f);
  EXPECT_NEAR(p.z, 0.0f, 1e-5f);
  EXPECT_EQ(parseArmatureFix("fbx2gltf"), ArmatureFix::Fbx2Gltf);
  EXPECT_FALSE(parseArmatureFix("bogus").has_value());
}

TEST(GltfLoader, BrokenCorpusFailsCleanlyNamingTheFile) {
  const fs::path dir = sourceDir() / "tests/data/gltf_broken";
  std::map<std::string, std::string> expected;
  std::ifstream manifest(dir / "EXPECTED.txt");
  for (std::string line; std::getline(manifest, line);)
    if (!line.empty() && line[0] != '#')
      expected[line.substr(0, line.find('\t'))] = line.substr(line.find('\t') + 1);
  ASSERT_GE(expected.size(), 25u);
  std::size_t seen = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".gltf" && e.path().extension() != ".glb")
      continue;
    SCOPED_TRACE(name);
    ASSERT_TRUE(expected.count(name)) << "corpus file without an EXPECTED.txt entry";
    ++seen;
    std::string error;
    EXPECT_FALSE(tryLoadModel(e.path().string(), {}, &error).has_value());
    EXPECT_EQ(error.rfind(e.path().string() + ": ", 0), 0u) << error;
    EXPECT_NE(error.find(expected[name]), std::string::npos) << error;
  }
  EXPECT_EQ(seen, expected.size());
  std::string error;
  EXPECT_FALSE(tryLoadModel((dir / "no_such_model.glb").string(), {}, &error).has_value());
  EXPECT_NE(error.find("no_such_model.glb: file not found"), std::string::npos) << error;
  // The corpus's unbroken base loads, so each broken file fails for its own defect.
  EXPECT_NO_THROW(load("tests/data/gltf/CorpusBase.gltf"));
}
