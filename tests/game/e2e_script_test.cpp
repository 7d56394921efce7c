// End-to-end game checks through the terranaut binary: headless scripts, --dump-state, --trace,
// screenshots and exports (issue 6 item 7, issue 3 items 3 and 5).
#include "app/image_io.h"
#include "common/game_run.h"
#include "common/test_paths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
namespace tt = terranaut::testing;
using nlohmann::json;

namespace {
fs::path out(const std::string& name) {
  return tt::outputFile("e2e", name);
}
json runGame(const std::string& name, const std::string& args, int expectedExit = 0) {
  return tt::runGame("--size 96x54 " + args, out(name + ".json"), expectedExit);
}
float radius(const json& a) {
  const auto& p = a["position"];
  return std::sqrt(p[0].get<float>() * p[0].get<float>() + p[1].get<float>() * p[1].get<float>() +
                   p[2].get<float>() * p[2].get<float>());
}
} // namespace

TEST(GameE2E, CleanFramesDoNotMarch) {
  json s = runGame("clean", "--frames 20");
  EXPECT_EQ(s["march_count"], 1); // the first frame marches the generated planet, then nothing changes
  EXPECT_EQ(s["gl_debug_errors"], 0);
  EXPECT_GT(s["triangle_count"].get<int>(), 1000);
}

TEST(GameE2E, CarveMakesAHoleTheRaycastSees) {
  json before = runGame("carve_before", "--frames 4 --script " + tt::scriptPath("carve.txt"));
  json after = runGame("carve_after", "--frames 75 --script " + tt::scriptPath("carve.txt"));
  ASSERT_TRUE(before["brush"]["hit_valid"].get<bool>());
  ASSERT_TRUE(after["brush"]["hit_valid"].get<bool>());
  EXPECT_GT(after["brush"]["hit_distance"].get<float>(), before["brush"]["hit_distance"].get<float>() + 0.5f);
  EXPECT_NE(after["triangle_count"], before["triangle_count"]);
  // One march for the generated planet plus one per edit frame (60 held frames), none afterwards.
  EXPECT_GE(after["march_count"].get<int>(), 30);
  EXPECT_LE(after["march_count"].get<int>(), 62);
  EXPECT_EQ(after["gl_debug_errors"], 0);
}

TEST(GameE2E, JumpLeavesAndReturnsToTheGround) {
  const auto trace = out("jump.jsonl");
  json s =
      runGame("jump", "--frames 90 --script " + tt::scriptPath("jump.txt") + " --trace " + trace.string());
  auto frames = tt::readJsonLines(trace);
  ASSERT_EQ(frames.size(), 90u);
  const float r0 = radius(frames[0]["astronaut"]);
  bool left = false;
  float peak = 0.0f;
  for (const auto& f : frames) {
    if (!f["astronaut"]["grounded"].get<bool>())
      left = true;
    peak = std::max(peak, radius(f["astronaut"]) - r0);
  }
  EXPECT_TRUE(left);
  EXPECT_GT(peak, 0.5f);
  EXPECT_TRUE(frames.back()["astronaut"]["grounded"].get<bool>());
  EXPECT_NEAR(radius(frames.back()["astronaut"]), r0, 0.05f);
}

TEST(GameE2E, KeysToggleExposureGrowBrushAndRegenerate) {
  json s = runGame("toggles", "--frames 16 --script " + tt::scriptPath("toggles.txt"));
  EXPECT_EQ(s["exposure"]["mode"], "fixed");
  EXPECT_FLOAT_EQ(s["brush"]["radius"].get<float>(), 4.0f);
  EXPECT_EQ(s["seed"], 2); // R: seed + 1
  EXPECT_GE(s["march_count"].get<int>(), 2);
  json locked = runGame("noexp", "--frames 2 --noexp");
  EXPECT_EQ(locked["exposure"]["mode"], "fixed");
}

TEST(GameE2E, SouthernHemisphereSpawnIsLit) {
  // Seed 13 spawns at about 38 degrees south (findSpawn, src/game/planet_controller.cpp), where the pinned
  // sun points below world y = 0: without disableHorizonFade the terrain would render black.
  const auto png = out("south.png");
  json s = runGame("south", "--seed 13 --frames 3 --size 160x90 --nohud --screenshot " + png.string());
  ASSERT_LT(s["astronaut"]["up"][1].get<float>(), -0.3f);
  ASSERT_LT(s["sun"]["toward_sun"][1].get<float>(), 0.0f);
  auto img = terranaut::app::readPng(png);
  ASSERT_TRUE(img);
  // The lower half of the frame is the sunlit terrain in front of the astronaut.
  double sum = 0;
  size_t n = 0;
  for (int y = img->height / 2; y < img->height; ++y)
    for (int x = 0; x < img->width; ++x, ++n) {
      const auto* p = img->pixel(x, y);
      sum += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    }
  EXPECT_GT(sum / static_cast<double>(n), 60.0);
}

TEST(GameE2E, ExportsMeshAndDensity) {
  const auto ply = out("planet.ply"), npy = out("planet.npy");
  json s = runGame("export", "--frames 1 --grid 32 --export-mesh " + ply.string() + " --export-density " +
                                 npy.string());
  ASSERT_TRUE(fs::exists(ply));
  ASSERT_TRUE(fs::exists(npy));
  EXPECT_EQ(fs::file_size(npy) > 32u * 32u * 32u * 4u, true);
  std::ifstream f(ply, std::ios::binary);
  std::string header, line;
  while (std::getline(f, line) && line != "end_header")
    header += line + "\n";
  EXPECT_NE(header.find("binary_little_endian"), std::string::npos);
  EXPECT_NE(header.find("element face " + std::to_string(s["terrain_triangles"].get<int>())),
            std::string::npos)
      << header;
  EXPECT_EQ(s["density"]["n"], 32);
  EXPECT_FLOAT_EQ(s["density"]["sample0_world"][0].get<float>(), -32.0f);
}

TEST(GameE2E, GridOutOfRangeIsAUsageError) {
  std::string log;
  EXPECT_EQ(tt::runCommand(tt::terranautBinary() + " --headless --grid 31", &log), 2);
  EXPECT_EQ(tt::runCommand(tt::terranautBinary() + " --headless --grid 257", &log), 2);
}

TEST(GameE2E, SameScriptSameImage) {
  const auto a = out("det_a.png"), b = out("det_b.png");
  runGame("det_a", "--frames 30 --script " + tt::scriptPath("carve.txt") + " --screenshot " + a.string());
  runGame("det_b", "--frames 30 --script " + tt::scriptPath("carve.txt") + " --screenshot " + b.string());
  auto ia = terranaut::app::readPng(a), ib = terranaut::app::readPng(b);
  ASSERT_TRUE(ia && ib);
  EXPECT_EQ(ia->rgba, ib->rgba);
}

TEST(GameE2E, DumpGraphWritesTheCompiledFrame) {
  const auto dot = out("frame.dot");
  fs::remove(dot);
  runGame("graph", "--frames 2 --dump-graph " + dot.string());
  const std::string g = tt::readFile(dot);
  EXPECT_EQ(g.rfind("digraph", 0), 0u) << g.substr(0, 80);
  for (const char* pass : {"GBuffer", "Shadow.cascade0", "DeferredLighting", "Exposure.histogram", "Sky",
                           "Composite", "Astronaut.skin"})
    EXPECT_NE(g.find(pass), std::string::npos) << pass;
  // Frame 2 has no edit: the march is not in the graph at all.
  EXPECT_EQ(g.find("PlanetMC.march"), std::string::npos);
}

TEST(GameE2E, BrokenAstronautFallsBackAndKeepsRunning) {
  std::string log;
  const auto state = out("fallback.json");
  const int rc = tt::runCommand(tt::terranautBinary() +
                                    " --headless --backend egl --size 64x36 --frames 2 --astronaut " +
                                    (tt::sourceDir() / "tests/data/gltf_broken").string() +
                                    "/truncated.glb --dump-state " + state.string(),
                                &log);
  EXPECT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("truncated.glb"), std::string::npos) << log;
  EXPECT_NE(log.find("fallback"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(state));
}

TEST(GameE2E, ViewModelRendersAModelAlone) {
  const auto png = out("view_model_fox.png");
  std::string log;
  ASSERT_EQ(tt::runCommand(tt::terranautBinary() + " --headless --backend egl --size 96x96 --view-model " +
                               (tt::sourceDir() / "tests/data/gltf/Fox.gltf").string() +
                               " --clip Walk --time 0.3 --screenshot " + png.string(),
                           &log),
            0)
      << log;
  auto img = terranaut::app::readPng(png);
  ASSERT_TRUE(img);
  // The fox is orange: some pixels must be clearly red-dominant.
  int orange = 0;
  for (size_t i = 0; i < img->pixelCount(); ++i) {
    const auto* p = img->rgba.data() + i * 4;
    orange += p[0] > 120 && p[0] > p[2] + 60;
  }
  EXPECT_GT(orange, 50);
}

// The model viewer has nothing to show without its file: one error line naming it, exit 3 (bad
// asset), and no screenshot or state file left behind (issue 10 item 4). The game's --astronaut keeps
// its fallback figure (BrokenAstronautFallsBackAndKeepsRunning).
TEST(GameE2E, ViewModelOfAFileThatDoesNotLoadExits3WithoutOutputs) {
  for (const char* broken : {"truncated.glb", "bad_json.gltf", "missing_external_buffer.gltf"}) {
    const auto png = out(std::string("view_model_broken_") + broken + ".png");
    const auto state = out(std::string("view_model_broken_") + broken + ".json");
    fs::remove(png);
    fs::remove(state);
    std::string log;
    const int rc =
        tt::runCommand(tt::terranautBinary() + " --headless --backend egl --size 64x64 --view-model " +
                           (tt::sourceDir() / "tests/data/gltf_broken" / broken).string() + " --screenshot " +
                           png.string() + " --dump-state " + state.string(),
                       &log);
    EXPECT_EQ(rc, 3) << broken << ": " << log;
    EXPECT_NE(log.find(broken), std::string::npos) << log;
    EXPECT_EQ(log.find("fallback"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(png)) << broken;
    EXPECT_FALSE(fs::exists(state)) << broken;
  }
}
