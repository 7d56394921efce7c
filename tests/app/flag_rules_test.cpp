// Flag misuse (issue 17): --clip / --time without --view-model and --bench with a scene that has no
// benchmark exit 2 before any GL work; a --clip the model does not have exits 2 naming the clips it
// has, with no output written (it used to play clip 0, and --bench --view-model printed `{}`).
#include "app/flag_rules.h"
#include "app/options.h"
#include "app/view_model_scene.h"
#include "common/test_paths.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace terranaut;
namespace tt = terranaut::testing;
namespace fs = std::filesystem;

namespace {
std::string rule(const std::vector<std::string>& args) {
  app::OptionsResult r = app::parseOptions(args);
  EXPECT_TRUE(r.ok()) << r.error;
  return app::checkFlagCombinations(r.options);
}
int run(const std::string& args, std::string* out) {
  return tt::runCommand(tt::terranautBinary() + " " + args, out);
}
fs::path dir() {
  const fs::path p = tt::outputDir() / "flag_rules";
  fs::create_directories(p);
  return p;
}
std::string fox() {
  return (tt::sourceDir() / "tests/data/gltf/Fox.gltf").string();
}
astronaut::Model modelWithClips(std::initializer_list<const char*> names) {
  astronaut::Model m;
  for (const char* n : names)
    m.clips.push_back(astronaut::Clip{n, 1.0f, {}});
  return m;
}
} // namespace

TEST(FlagRules, ClipAndTimeNeedViewModel) {
  EXPECT_EQ(rule({"--clip", "Walk"}),
            "--clip needs --view-model FILE (it picks an animation clip of that model)");
  EXPECT_EQ(rule({"--time", "0.5"}), "--time needs --view-model FILE (it poses that model at T seconds)");
  EXPECT_EQ(rule({"--view-model", "m.glb", "--clip", "Walk", "--time", "0.5"}), "");
  EXPECT_EQ(rule({"--view-model", "m.glb"}), "");
}

TEST(FlagRules, BenchOnlyWithTheGameScene) {
  EXPECT_NE(rule({"--bench", "--view-model", "m.glb"}).find("cannot be combined with --view-model"),
            std::string::npos);
  EXPECT_NE(rule({"--bench", "--scene", "pattern"}).find("cannot be combined with --scene pattern"),
            std::string::npos);
  EXPECT_EQ(rule({"--bench", "--size", "64x36"}), "");
  EXPECT_EQ(rule({}), "");
}

TEST(FlagRules, TimedemoOnlyReplaysTheGame) {
  EXPECT_EQ(rule({"--timedemo", "rec.txt", "--view-model", "m.glb"}),
            "--timedemo replays a game session; it cannot be combined with --view-model");
  EXPECT_EQ(rule({"--timedemo", "rec.txt", "--scene", "pattern"}),
            "--timedemo replays a game session; it cannot be combined with --scene pattern");
  EXPECT_EQ(rule({"--timedemo", "rec.txt", "--bench"}),
            "--timedemo and --bench are two different timed runs; give one of them");
  EXPECT_EQ(rule({"--timedemo", "rec.txt", "--script", "s.txt"}),
            "--timedemo FILE replays FILE; do not give --script too");
  EXPECT_EQ(rule({"--timedemo", "rec.txt", "--size", "64x36"}), "");
}

TEST(FlagRules, ResolveClipNamesTheClipsTheModelHas) {
  const astronaut::Model m = modelWithClips({"Survey", "Walk", "Run"});
  EXPECT_EQ(app::resolveClip(m, "", "fox.gltf"), 0);
  EXPECT_EQ(app::resolveClip(m, "Run", "fox.gltf"), 2);
  EXPECT_EQ(app::resolveClip(modelWithClips({}), "", "still.gltf"), -1); // rest pose
  try {
    app::resolveClip(m, "Jump", "fox.gltf");
    FAIL() << "a missing clip was accepted";
  } catch (const app::UsageError& e) {
    EXPECT_STREQ(e.what(), "--clip 'Jump': no such clip in 'fox.gltf'; it has 'Survey', 'Walk', 'Run'");
  }
  try {
    app::resolveClip(modelWithClips({}), "Walk", "still.gltf");
    FAIL() << "a clip was accepted on a model without clips";
  } catch (const app::UsageError& e) {
    EXPECT_STREQ(e.what(), "--clip 'Walk': 'still.gltf' has no animation clips");
  }
}

TEST(FlagRules, ClipListStaysOneBoundedLine) {
  astronaut::Model m;
  for (int i = 0; i < 40; ++i)
    m.clips.push_back(astronaut::Clip{std::string(200, 'a') + "\n\x01", 1.0f, {}});
  try {
    app::resolveClip(m, "x", "many.gltf");
    FAIL();
  } catch (const app::UsageError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos);
    EXPECT_NE(msg.find("(40 in all)"), std::string::npos) << msg;
    EXPECT_LT(msg.size(), 2000u) << msg;
  }
}

TEST(FlagRules, MisusedFlagsExitTwoBeforeTheRun) {
  std::string out;
  EXPECT_EQ(run("--headless --backend egl --size 32x32 --clip Walk", &out), 2);
  EXPECT_NE(out.find("--clip needs --view-model"), std::string::npos) << out;
  EXPECT_EQ(out.find("backend ("), std::string::npos) << "the run started: " << out;
  EXPECT_EQ(run("--headless --backend egl --size 32x32 --time 1", &out), 2);
  EXPECT_NE(out.find("--time needs --view-model"), std::string::npos) << out;
  EXPECT_EQ(run("--bench --backend egl --size 32x32 --frames 1 --view-model " + fox(), &out), 2);
  EXPECT_NE(out.find("--bench runs the game's benchmark scene"), std::string::npos) << out;
  EXPECT_EQ(out.find("{}"), std::string::npos) << out;
  EXPECT_EQ(out.find("(see --help) (see --help)"), std::string::npos) << out;
}

TEST(FlagRules, UnknownClipExitsTwoListingClipsWithoutOutputs) {
  const fs::path png = dir() / "unknown_clip.png", state = dir() / "unknown_clip.json";
  fs::remove(png);
  fs::remove(state);
  std::string out;
  EXPECT_EQ(run("--headless --backend egl --size 32x32 --view-model " + fox() + " --clip Jump --screenshot " +
                    png.string() + " --dump-state " + state.string(),
                &out),
            2);
  EXPECT_NE(out.find("--clip 'Jump': no such clip in '" + fox() + "'; it has 'Survey', 'Walk', 'Run'"),
            std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(png));
  EXPECT_FALSE(fs::exists(state));
  // The same model with a clip it has still renders.
  EXPECT_EQ(run("--headless --backend egl --size 32x32 --view-model " + fox() + " --clip Run --screenshot " +
                    png.string(),
                &out),
            0)
      << out;
  EXPECT_TRUE(fs::exists(png));
}
