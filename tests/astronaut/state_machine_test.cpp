// State machine tests from scripted gait input, and the tool checks (make_astronaut reproduces the
// committed asset byte for byte; the Khronos validator accepts it when node is installed).
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "astronaut/animation_state_machine.h"
#include "astronaut/gltf_model.h"
#include "common/test_paths.h"

namespace fs = std::filesystem;
using namespace terranaut::astronaut;
using namespace terranaut::testing;

namespace {

constexpr float kDt = 1.0f / 60.0f;

const Model& astronaut() {
  static const Model m = loadModel((sourceDir() / "assets/astronaut.glb").string());
  return m;
}

float poseDistance(const Pose& a, const Pose& b) {
  float d = 0.0f;
  for (std::size_t i = 0; i < a.local.size(); ++i) {
    d = std::max(d, glm::length(a.local[i].translation - b.local[i].translation));
    d = std::max(d, 1.0f - std::abs(glm::dot(a.local[i].rotation, b.local[i].rotation)));
  }
  return d;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

} // namespace

TEST(StateMachine, MeasuredClipSpeedsMatchTheDesign) {
  const Model& m = astronaut();
  // make_astronaut designs Walk at 0.8 and Run at 2.5 units/s of planted-foot travel.
  EXPECT_NEAR(measureClipSpeed(m, m.clips[std::size_t(m.findClip("Walk"))]), 0.8f, 0.04f);
  EXPECT_NEAR(measureClipSpeed(m, m.clips[std::size_t(m.findClip("Run"))]), 2.5f, 0.12f);
  const Model fox = loadModel((sourceDir() / "tests/data/gltf/Fox.gltf").string());
  EXPECT_GT(measureClipSpeed(fox, fox.clips[std::size_t(fox.findClip("Run"))]),
            measureClipSpeed(fox, fox.clips[std::size_t(fox.findClip("Walk"))]));
}

TEST(StateMachine, ScriptedGaitIdleWalkRunJumpIdleWithContinuousCrossfades) {
  AnimationStateMachine sm(astronaut());
  struct Segment {
    GaitInput in;
    int frames;
  };
  const Segment script[] = {
      {{true, false, 0.0f, false}, 60}, {{true, false, 0.8f, false}, 90}, {{true, false, 2.5f, true}, 90},
      {{true, true, 2.5f, true}, 6},    {{false, false, 2.5f, true}, 40}, {{true, false, 0.0f, false}, 150},
  };
  std::vector<GaitState> visited;
  Pose previous = sm.pose();
  float maxStep = 0.0f, maxTransitionStep = 0.0f;
  for (const Segment& seg : script) {
    for (int f = 0; f < seg.frames; ++f) {
      const GaitState before = sm.state();
      const float weightBefore = sm.fadeWeight();
      sm.update(seg.in, kDt);
      if (visited.empty() || visited.back() != sm.state())
        visited.push_back(sm.state());
      const float step = poseDistance(previous, sm.pose());
      if (sm.state() != before) {
        EXPECT_LT(sm.fadeWeight(), 0.05f); // a transition starts a fresh crossfade
        maxTransitionStep = std::max(maxTransitionStep, step);
      } else {
        EXPECT_LE(std::abs(sm.fadeWeight() - weightBefore), 0.15f); // weights move smoothly
      }
      maxStep = std::max(maxStep, step);
      previous = sm.pose();
    }
  }
  EXPECT_EQ(visited, (std::vector<GaitState>{GaitState::Idle, GaitState::Walk, GaitState::Run,
                                             GaitState::Jump, GaitState::Idle}));
  EXPECT_EQ(sm.fadeWeight(), 1.0f);
  // No pops: a transition frame moves less than a normal frame of motion, and no frame moves more
  // than the fastest frame of the clips themselves (played up to 10% fast).
  float clipMax = 0.0f;
  const Model& m = astronaut();
  for (const Clip& c : m.clips)
    for (float t = 0.0f; t < c.duration; t += kDt)
      clipMax = std::max(clipMax, poseDistance(sampleClip(m, c, t, Wrap::Clamp),
                                               sampleClip(m, c, t + 1.1f * kDt, Wrap::Clamp)));
  EXPECT_LT(maxTransitionStep, 0.01f);
  EXPECT_LE(maxStep, clipMax * 1.1f);
}

TEST(StateMachine, CrossfadeStartingMidCrossfadeBlendsFromTheShownPose) {
  AnimationStateMachine sm(astronaut());
  for (int f = 0; f < 60; ++f)
    sm.update({true, false, 2.5f, true}, kDt); // settle into Run
  for (int f = 0; f < 5; ++f)
    sm.update({true, false, 0.0f, false}, kDt); // half-way to Idle
  const Pose shown = sm.pose();
  sm.update({true, false, 0.8f, false}, kDt); // to Walk, mid-crossfade
  EXPECT_EQ(sm.state(), GaitState::Walk);
  EXPECT_LT(poseDistance(shown, sm.pose()), 0.02f);
}

TEST(StateMachine, PlaybackRateFollowsGroundSpeed) {
  AnimationStateMachine sm(astronaut());
  const float walk = sm.naturalSpeed(GaitState::Walk), run = sm.naturalSpeed(GaitState::Run);
  ASSERT_GT(walk, 0.0f);
  ASSERT_GT(run, walk);
  sm.update({true, false, walk * 1.5f, false}, kDt);
  EXPECT_NEAR(sm.playbackRate(), 1.5f, 1e-5f);
  sm.update({true, false, run * 0.8f, true}, kDt);
  EXPECT_EQ(sm.state(), GaitState::Run);
  EXPECT_NEAR(sm.playbackRate(), 0.8f, 1e-5f);
  const float t0 = sm.clipTime();
  sm.update({true, false, run * 0.8f, true}, kDt);
  EXPECT_NEAR(sm.clipTime() - t0, kDt * 0.8f, 1e-5f);
}

TEST(StateMachine, IsDeterministic) {
  AnimationStateMachine a(astronaut()), b(astronaut());
  for (int f = 0; f < 200; ++f) {
    const GaitInput in{f < 150, f == 120, float(f % 50) * 0.05f, (f / 40) % 2 == 1};
    a.update(in, kDt);
    b.update(in, kDt);
  }
  for (std::size_t i = 0; i < a.pose().local.size(); ++i) {
    EXPECT_EQ(a.pose().local[i].translation, b.pose().local[i].translation);
    EXPECT_EQ(a.pose().local[i].rotation, b.pose().local[i].rotation);
  }
}

TEST(MakeAstronaut, OutputEqualsTheCommittedAsset) {
  const fs::path tool = fs::path(terranautBinary()).parent_path() / "make_astronaut";
  ASSERT_TRUE(fs::exists(tool)) << tool;
  const fs::path out = outputDir() / "astronaut_regenerated.glb";
  std::string log;
  ASSERT_EQ(runCommand(tool.string() + " " + out.string(), &log), 0) << log;
  const std::string committed = readAll(sourceDir() / "assets/astronaut.glb"), fresh = readAll(out);
  ASSERT_FALSE(committed.empty());
  EXPECT_TRUE(fresh == committed)
      << "assets/astronaut.glb is stale: rerun make_astronaut assets/astronaut.glb";
}

TEST(MakeAstronaut, PassesTheKhronosValidator) {
  const fs::path dir = sourceDir() / "tools/gltf-validate";
  if (!fs::exists(dir / "node_modules/gltf-validator") || runCommand("node --version") != 0)
    GTEST_SKIP() << "node or gltf-validator missing: run `npm ci --prefix tools/gltf-validate`";
  std::string log;
  const int rc = runCommand(
      "node " + (dir / "validate.js").string() + " " + (sourceDir() / "assets/astronaut.glb").string(), &log);
  EXPECT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("0 errors, 0 warnings"), std::string::npos) << log;
}
