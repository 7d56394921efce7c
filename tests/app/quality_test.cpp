// Quality presets end to end: one golden per preset of the fixed game view (spawn, no script, HUD
// off), the preset in dump-state, the software default, and SSIM(low, high) >= 0.8 (the cheaper
// image still reads as the same place).
#include "app/image_diff.h"
#include "app/image_io.h"
#include "common/golden.h"
#include "common/test_paths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

using namespace terranaut;
namespace tt = terranaut::testing;
namespace fs = std::filesystem;

namespace {
fs::path out(const std::string& name) {
  const fs::path d = tt::outputDir() / "quality";
  fs::create_directories(d);
  return d / name;
}

// Renders the fixed view; returns the image and fills `state` from --dump-state.
app::Image render(const std::string& qualityArgs, nlohmann::json* state, const std::string& tag) {
  const fs::path png = out(tag + ".png"), json = out(tag + ".json");
  std::string log;
  const int rc =
      tt::runCommand(tt::terranautBinary() + " --headless --size 320x180 --frames 12 --nohud " + qualityArgs +
                         " --screenshot " + png.string() + " --dump-state " + json.string(),
                     &log);
  EXPECT_EQ(rc, 0) << log;
  if (state) {
    std::ifstream f(json);
    *state = nlohmann::json::parse(f);
  }
  std::string err;
  auto img = app::readPng(png, &err);
  EXPECT_TRUE(img.has_value()) << err;
  return img.value_or(app::Image());
}
} // namespace

TEST(Quality, EveryPresetMatchesItsGoldenAndLowStillLooksLikeHigh) {
  app::Image images[3];
  const char* names[3] = {"low", "medium", "high"};
  for (int i = 0; i < 3; ++i) {
    nlohmann::json state;
    images[i] = render(std::string("--quality ") + names[i], &state, names[i]);
    EXPECT_EQ(state.value("quality", ""), names[i]);
    EXPECT_EQ(state.value("gl_debug_errors", -1), 0);
    // The player stands still: the sky-view LUT gate (camera height, sun zenith angle) stays shut
    // after the first build, where it used to run every frame.
    EXPECT_GE(state.value("sky_view_lut_builds", 0), 1);
    EXPECT_LE(state.value("sky_view_lut_builds", 99), 3);
    const std::string renderer = state.value("renderer", "") + " | " + state.value("gl_version", "");
    EXPECT_TRUE(tt::matchesGolden(std::string("game_quality_") + names[i], images[i], {}, renderer));
  }
  const auto s = app::ssim(images[0], images[2]);
  ASSERT_TRUE(s.has_value());
  std::cout << "SSIM(low, high) = " << *s
            << ", SSIM(medium, high) = " << app::ssim(images[1], images[2]).value() << "\n";
  ::testing::Test::RecordProperty("ssim_low_high", std::to_string(*s));
  EXPECT_GE(*s, 0.8);
  EXPECT_LT(*s, 1.0) << "low must actually render less than high";
}

TEST(Quality, DefaultIsLowOnSoftwareAndBadNamesAreUsageErrors) {
  nlohmann::json state;
  render("", &state, "default");
  const std::string renderer = state.value("renderer", "");
  const bool software =
      renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos;
  EXPECT_EQ(state.value("quality", ""), software ? "low" : "high") << renderer;
  std::string log;
  EXPECT_EQ(tt::runCommand(tt::terranautBinary() + " --headless --quality ultra", &log), 2);
  EXPECT_NE(log.find("--quality"), std::string::npos) << log;
}
