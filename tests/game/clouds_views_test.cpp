// Issue 19 end to end: the game with clouds against --noclouds over scripted views (the issue's
// new-player session, walking, zoomed out looking down), compared on the terrain within
// 20 units of the camera (mask from --view depth: 1 - distance / 40 encoded, so >= 128 means
// nearer than 20). Clouds must not fog the near world: mean |diff| <= 8/255 and SSIM >= 0.9 there.
#include "app/image_io.h"
#include "common/test_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;
namespace tt = terranaut::testing;
using terranaut::app::Image;

namespace {

Image render(const std::string& view, int frames, const std::string& extra) {
  const fs::path dir = tt::outputDir() / "clouds_views";
  fs::create_directories(dir);
  std::string tag = extra;
  for (char& c : tag)
    if (c == ' ' || c == '-')
      c = '_';
  const fs::path png = dir / (view + tag + ".png");
  std::string log;
  const std::string script = (tt::sourceDir() / "tests/data/scripts" / ("clouds_" + view + ".txt")).string();
  const int rc = tt::runCommand(
      tt::terranautBinary() + " --headless --backend egl --size 160x90 --nohud --frames " +
          std::to_string(frames) + " --script " + script + " " + extra + " --screenshot " + png.string(),
      &log);
  EXPECT_EQ(rc, 0) << log;
  auto img = terranaut::app::readPng(png);
  EXPECT_TRUE(img) << png;
  return img ? *img : Image{};
}

double luma(const Image& im, int x, int y) {
  const auto* p = im.pixel(x, y);
  return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

struct MaskedDiff {
  double meanAbs = 0.0, ssim = 1.0;
  int pixels = 0;
};

// Mean |diff| over RGB of the masked pixels; SSIM (luma, 7x7 box windows, the usual constants) over
// windows centred on a masked pixel.
MaskedDiff compare(const Image& a, const Image& b, const Image& depth) {
  MaskedDiff m;
  double sum = 0.0, ssimSum = 0.0;
  int windows = 0;
  const double c1 = std::pow(0.01 * 255.0, 2.0), c2 = std::pow(0.03 * 255.0, 2.0);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      if (depth.pixel(x, y)[0] < 128)
        continue;
      ++m.pixels;
      for (int c = 0; c < 3; ++c)
        sum += std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c]));
      if (x < 3 || y < 3 || x >= a.width - 3 || y >= a.height - 3)
        continue;
      double ma = 0, mb = 0, va = 0, vb = 0, cov = 0;
      for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx)
          ma += luma(a, x + dx, y + dy), mb += luma(b, x + dx, y + dy);
      ma /= 49.0, mb /= 49.0;
      for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx) {
          const double da = luma(a, x + dx, y + dy) - ma, db = luma(b, x + dx, y + dy) - mb;
          va += da * da, vb += db * db, cov += da * db;
        }
      va /= 48.0, vb /= 48.0, cov /= 48.0;
      ssimSum += ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
      ++windows;
    }
  if (m.pixels)
    m.meanAbs = sum / (3.0 * m.pixels);
  if (windows)
    m.ssim = ssimSum / windows;
  return m;
}

TEST(CloudsViews, NearTerrainLooksTheSameWithAndWithoutClouds) {
  const struct {
    const char* name;
    int frames;
  } views[] = {{"session", 240}, {"walk", 150}, {"look_down", 40}}; // 9 runs: keep the list short
  for (const auto& v : views) {
    const Image clouds = render(v.name, v.frames, "");
    const Image clear = render(v.name, v.frames, "--noclouds");
    const Image depth = render(v.name, v.frames, "--view depth");
    ASSERT_EQ(clouds.width, 160);
    const MaskedDiff d = compare(clouds, clear, depth);
    std::printf("[ %s ] terrain within 20 units: %d px, mean |diff| %.2f/255, SSIM %.3f\n", v.name, d.pixels,
                d.meanAbs, d.ssim);
    EXPECT_GT(d.pixels, 160 * 90 / 20) << v.name << ": too little near terrain to judge";
    EXPECT_LE(d.meanAbs, 8.0) << v.name;
    EXPECT_GE(d.ssim, 0.9) << v.name;
  }
}

} // namespace
