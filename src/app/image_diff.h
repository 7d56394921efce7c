// Image comparison for goldens and tools/imgdiff: error metrics and SSIM over RGBA8 images and an
// amplified difference picture for eyes. Plain functions over plain data; no GL.
#pragma once

#include "app/image_io.h"

#include <cstddef>
#include <optional>
#include <string>

namespace terranaut::app {

struct DiffOptions {
  int threshold = 5;        // a pixel is "over" when any channel differs by more than this
  bool ignoreAlpha = false; // compare RGB only (alpha is then excluded from every metric)
};

struct DiffMetrics {
  int width = 0;
  int height = 0;
  int channels = 4; // channels compared: 4 (RGBA) or 3 (RGB)
  int maxAbs = 0;   // largest |a - b| over every compared channel sample
  int maxAbsPerChannel[4] = {0, 0, 0, 0};
  double meanAbs = 0.0; // mean |a - b| over every compared channel sample
  double mse = 0.0;     // mean squared error over the same samples
  double psnr = 0.0;    // 10 log10(255^2 / mse) in dB; +inf when identical
  int threshold = 5;
  size_t pixelsOver = 0;     // pixels with any channel over threshold
  double fractionOver = 0.0; // pixelsOver / pixel count (0 for an empty image)
};

// nullopt (with a message) when the sizes differ or a buffer does not match its size.
std::optional<DiffMetrics> compareImages(const Image& a, const Image& b, const DiffOptions& options = {},
                                         std::string* error = nullptr);

// min(255, |a - b| * amplify) per RGB channel, opaque. A pixel with any channel (alpha included)
// over `threshold` is lifted to at least 64 in every channel, so an isolated failing pixel stays
// visible. Images must have the same size (an empty image otherwise).
Image makeDiffImage(const Image& a, const Image& b, int amplify = 10, int threshold = 5);

// Structural similarity (Wang et al. 2004) of the luma (Rec. 601 weights on the 8-bit values), 11x11
// Gaussian window (sigma 1.5), K1 = 0.01, K2 = 0.03, averaged over every window inside the image:
// 1 for identical images, ~0 for unrelated ones. nullopt (with a message) when the sizes differ or
// either side is smaller than the window.
std::optional<double> ssim(const Image& a, const Image& b, std::string* error = nullptr);

// One JSON object on one line (psnr is null when infinite, i.e. the images are identical).
std::string metricsJson(const DiffMetrics& m);

} // namespace terranaut::app
