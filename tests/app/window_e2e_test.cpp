// The game in a real GLFW window under Xvfb (issue 10 item 3): the windowed path (splash, HUD,
// present blit, swap) is not reached by the headless tests, so it gets its own run with a scripted
// walk + sculpt, a screenshot and --dump-state, and any KHR_debug error fails it.
#include "app/image_io.h"
#include "common/test_paths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
namespace tt = terranaut::testing;

TEST(WindowE2E, ScriptedWalkAndSculptInAGlfwWindowHasNoGlErrors) {
  // xvfb-run comes from tools/setup-deps.sh (package xvfb): its absence is a broken set-up, not a skip.
  ASSERT_EQ(tt::runCommand("command -v xvfb-run"), 0) << "xvfb-run missing: run tools/setup-deps.sh";
  const fs::path dir = tt::outputDir() / "window";
  fs::create_directories(dir);
  const fs::path png = dir / "window.png", state = dir / "window.json";
  fs::remove(png);
  fs::remove(state);
  std::string log;
  const std::string cmd = "env -u WAYLAND_DISPLAY xvfb-run -a -s '-screen 0 640x480x24' " +
                          tt::terranautBinary() + " --backend glfw --size 320x180 --frames 60 --script " +
                          (tt::sourceDir() / "tests/data/scripts/window_walk_sculpt.txt").string() +
                          " --screenshot " + png.string() + " --dump-state " + state.string();
  ASSERT_EQ(tt::runCommand(cmd, &log), 0) << log;
  EXPECT_EQ(log.find("GL error"), std::string::npos) << log;

  std::ifstream f(state);
  ASSERT_TRUE(f) << "no state written: " << log;
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["backend"], "glfw");
  EXPECT_EQ(j["gl_debug_errors"], 0) << log;
  EXPECT_GE(j["frames"].get<int>(), 60);
  // The scripted carve and add reached the planet: the first march plus at least one edit re-march.
  EXPECT_GE(j["march_count"].get<int>(), 2);

  // The window's image is the game, not a cleared framebuffer: many distinct colours.
  const auto img = terranaut::app::readPng(png);
  ASSERT_TRUE(img);
  ASSERT_EQ(img->width, 320);
  ASSERT_EQ(img->height, 180);
  std::vector<bool> seen(1 << 15, false);
  int distinct = 0;
  for (std::size_t i = 0; i < img->pixelCount(); ++i) {
    const auto* p = img->rgba.data() + i * 4;
    const int key = (p[0] >> 3) << 10 | (p[1] >> 3) << 5 | (p[2] >> 3);
    if (!seen[std::size_t(key)]) {
      seen[std::size_t(key)] = true;
      ++distinct;
    }
  }
  EXPECT_GT(distinct, 100);
}
