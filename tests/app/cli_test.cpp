// End-to-end checks of the terranaut binary: exit codes, error lines, no partial outputs, and the
// foundation screenshot scene on egl and osmesa (golden, backend agreement, run-to-run identity).
#include "app/image_io.h"
#include "common/golden.h"
#include "common/test_paths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace terranaut;
namespace tt = terranaut::testing;
namespace fs = std::filesystem;

namespace {
std::string bin() {
  return tt::terranautBinary();
}
int run(const std::string& args, std::string* out = nullptr) {
  return tt::runCommand(bin() + " " + args, out);
}
fs::path tmp(const std::string& name) {
  auto p = tt::outputDir() / "cli";
  fs::create_directories(p);
  return p / name;
}
nlohmann::json readJson(const fs::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}
} // namespace

TEST(Cli, HelpListsEveryFlag) {
  std::string out;
  ASSERT_EQ(run("--help", &out), 0);
  for (const char* flag : {"--backend", "--headless", "--size", "--frames", "--script", "--screenshot",
                           "--dump-state", "--seed", "--gl-info", "--grid", "--bench"})
    EXPECT_NE(out.find(flag), std::string::npos) << flag;
}

TEST(Cli, UsageErrorsExitTwoWithOneLine) {
  std::string out;
  EXPECT_EQ(run("--bogus-flag", &out), 2);
  EXPECT_NE(out.find("--bogus-flag"), std::string::npos) << out;
  EXPECT_EQ(run("--size 12xq", &out), 2);
  EXPECT_EQ(run("--size 0x10", &out), 2);
  EXPECT_EQ(run("--backend vulkan", &out), 2);
  EXPECT_EQ(run("--frames", &out), 2);
}

TEST(Cli, MissingOrMalformedScriptExitsThreeWithLine) {
  std::string out;
  EXPECT_EQ(run("--headless --script /nonexistent/script.txt", &out), 3);
  auto bad = tmp("bad_script.txt");
  std::ofstream(bad) << "# comment\n0 key W down\n5 key NOT_A_KEY down\n";
  EXPECT_EQ(run("--headless --script " + bad.string(), &out), 3);
  EXPECT_NE(out.find(":3:"), std::string::npos) << out;
}

TEST(Cli, UnreadableShaderDirExitsThree) {
  std::string out;
  EXPECT_EQ(run("--headless --scene pattern --shader-dir /nonexistent/glsl", &out), 3);
  EXPECT_NE(out.find("/nonexistent/glsl"), std::string::npos) << out;
}

TEST(Cli, ShaderCompileErrorNamesFileAndLineAndLeavesNoOutput) {
  auto dir = tt::outputDir() / "cli" / "broken_glsl";
  fs::remove_all(dir);
  fs::copy(tt::sourceDir() / "glsl", dir, fs::copy_options::recursive);
  {
    std::ofstream f(dir / "pattern" / "composite.comp.glsl", std::ios::app);
    f << "\nvoid broken() { this_is_not_declared = 1; }\n";
  }
  auto png = tmp("never_written.png");
  fs::remove(png);
  std::string out;
  EXPECT_EQ(run("--headless --scene pattern --size 64x64 --shader-dir " + dir.string() + " --screenshot " +
                    png.string(),
                &out),
            3);
  EXPECT_NE(out.find("pattern/composite.comp.glsl:"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(png));
}

TEST(Cli, OutputIntoMissingDirectoryIsAnError) {
  std::string out;
  EXPECT_EQ(run("--headless --scene pattern --screenshot /nonexistent/dir/out.png", &out), 2);
}

TEST(Cli, ContextBelowGl45ExitsFour) {
  std::string out;
  EXPECT_EQ(tt::runCommand("MESA_GL_VERSION_OVERRIDE=3.3 " + bin() + " --gl-info --backend egl", &out), 4);
  EXPECT_NE(out.find("4.5"), std::string::npos) << out;
}

class CliBackend : public ::testing::TestWithParam<std::string> {};

TEST_P(CliBackend, GlInfoIsOneJsonObject) {
  std::string out;
  ASSERT_EQ(tt::runCommand(bin() + " --gl-info --backend " + GetParam() + " 2>/dev/null", &out), 0) << out;
  auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["backend"], GetParam());
  EXPECT_TRUE(j.contains("renderer"));
  EXPECT_TRUE(j.contains("context_version"));
  EXPECT_TRUE(j["features"].contains("GL_ARB_gl_spirv"));
  EXPECT_TRUE(j["features"].contains("indirect_parameters"));
  const std::string cv = j["context_version"];
  EXPECT_TRUE(cv == "4.5" || cv == "4.6") << cv;
}

TEST_P(CliBackend, PatternSceneMatchesGoldenWithoutGlErrors) {
  auto png = tmp("pattern_" + GetParam() + ".png");
  auto state = tmp("pattern_" + GetParam() + ".json");
  std::string out;
  ASSERT_EQ(run("--headless --backend " + GetParam() +
                    " --scene pattern --size 320x180 --frames 2 --screenshot " + png.string() +
                    " --dump-state " + state.string(),
                &out),
            0)
      << out;
  auto j = readJson(state);
  EXPECT_EQ(j["gl_debug_errors"], 0);
  EXPECT_EQ(j["frames"], 2);
  EXPECT_EQ(j["backend"], GetParam());
  auto img = app::readPng(png);
  ASSERT_TRUE(img);
  EXPECT_TRUE(
      tt::matchesGolden("foundation_pattern", *img, {},
                        j["renderer"].get<std::string>() + " | " + j["gl_version"].get<std::string>()));
}

TEST_P(CliBackend, SameCommandGivesByteIdenticalPng) {
  auto a = tmp("det_a_" + GetParam() + ".png"), b = tmp("det_b_" + GetParam() + ".png");
  const std::string args =
      "--headless --backend " + GetParam() + " --scene pattern --size 200x120 --screenshot ";
  ASSERT_EQ(run(args + a.string()), 0);
  ASSERT_EQ(run(args + b.string()), 0);
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  std::string sa((std::istreambuf_iterator<char>(fa)), {}), sb((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_FALSE(sa.empty());
  EXPECT_EQ(sa, sb);
}

INSTANTIATE_TEST_SUITE_P(Backends, CliBackend, ::testing::Values("egl", "osmesa"));

TEST(Cli, EglAndOsmesaGiveIdenticalImages) {
  auto a = tmp("agree_egl.png"), b = tmp("agree_osmesa.png");
  ASSERT_EQ(run("--headless --backend egl --scene pattern --size 256x160 --screenshot " + a.string()), 0);
  ASSERT_EQ(run("--headless --backend osmesa --scene pattern --size 256x160 --screenshot " + b.string()), 0);
  auto ia = app::readPng(a), ib = app::readPng(b);
  ASSERT_TRUE(ia && ib);
  EXPECT_EQ(ia->rgba, ib->rgba);
}
