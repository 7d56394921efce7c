// SSIM over RGBA8 images: 1 for identical, high for a small brightness shift, low for noise.
#include "app/image_diff.h"

#include <gtest/gtest.h>

#include <cstdint>

using namespace terranaut;

namespace {
app::Image gradient(int w, int h, int offset) {
  app::Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      const int v = (x * 255) / (w - 1) / 2 + ((x / 8 + y / 8) % 2) * 60 + offset;
      p[0] = p[1] = p[2] = static_cast<std::uint8_t>(std::min(255, std::max(0, v)));
      p[3] = 255;
    }
  return img;
}
} // namespace

TEST(ImageSsim, IdenticalShiftedAndNoise) {
  const app::Image a = gradient(64, 48, 0);
  EXPECT_DOUBLE_EQ(app::ssim(a, a).value(), 1.0);
  const double shifted = app::ssim(a, gradient(64, 48, 6)).value();
  EXPECT_GT(shifted, 0.95);
  EXPECT_LT(shifted, 1.0);
  app::Image noise(64, 48);
  std::uint32_t seed = 1;
  for (std::size_t i = 0; i < noise.rgba.size(); ++i) {
    seed = seed * 1664525u + 1013904223u;
    noise.rgba[i] = i % 4 == 3 ? 255 : static_cast<std::uint8_t>(seed >> 24);
  }
  EXPECT_LT(app::ssim(a, noise).value(), 0.2);
}

TEST(ImageSsim, SizeMismatchAndTinyImagesAreErrors) {
  std::string err;
  EXPECT_FALSE(app::ssim(gradient(64, 48, 0), gradient(32, 48, 0), &err).has_value());
  EXPECT_FALSE(err.empty());
  EXPECT_FALSE(app::ssim(app::Image(8, 8), app::Image(8, 8)).has_value());
}
