// CPU reference of the auto-exposure histogram and metering; must track glsl/exposure/ exactly.
#include "passes/exposure_reference.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace terranaut::passes {

int luminanceBin(float r, float g, float b) {
  // Same integer weights and evaluation order as the shader (products are exact for half inputs).
  volatile float rg = r * 54.0f + g * 183.0f; // volatile: no contraction or reassociation
  const float l256 = rg + b * 19.0f;
  if (!(l256 > 0.0f))
    return 0;
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(l256);
  const int octave = static_cast<int>(bits >> 23) - 127 - 8 - kMinLog2Lum;
  const int bin = octave * 16 + static_cast<int>((bits >> 19) & 15u);
  return std::clamp(bin, 0, kHistogramBins - 1);
}

float binLog2Luminance(int b) {
  return static_cast<float>(b / 16 + kMinLog2Lum) +
         std::log2(1.0f + (static_cast<float>(b % 16) + 0.5f) / 16.0f);
}

std::vector<std::uint32_t> luminanceHistogram(std::span<const float> rgba, int width, int height,
                                              int stride) {
  std::vector<std::uint32_t> bins(kHistogramBins, 0);
  for (int y = 0; y < height; y += stride)
    for (int x = 0; x < width; x += stride) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x;
      ++bins[static_cast<std::size_t>(luminanceBin(rgba[i * 4], rgba[i * 4 + 1], rgba[i * 4 + 2]))];
    }
  return bins;
}

bool meteredLog2Luminance(std::span<const std::uint32_t> bins, const MeteringParams& p, float& out) {
  double total = 0.0;
  for (std::uint32_t c : bins)
    total += c;
  const double lo = p.lowPercentile * total, hi = p.highPercentile * total;
  double cum = 0.0, w = 0.0, sum = 0.0;
  for (int b = 0; b < static_cast<int>(bins.size()); ++b) {
    const double a1 = cum + bins[static_cast<std::size_t>(b)];
    const double overlap = std::max(0.0, std::min(a1, hi) - std::max(cum, lo));
    w += overlap;
    sum += overlap * binLog2Luminance(b);
    cum = a1;
  }
  if (w <= 0.0)
    return false;
  out = static_cast<float>(sum / w);
  return true;
}

float targetExposure(std::span<const std::uint32_t> bins, const MeteringParams& p, float current) {
  float l = 0.0f;
  if (!meteredLog2Luminance(bins, p, l))
    return current;
  return std::clamp(p.key / std::exp2(l), p.minExposure, p.maxExposure);
}

float adaptationAlpha(float dt, float tau) {
  return 1.0f - std::exp(-dt / tau);
}

float adaptExposure(float current, float target, float dt, float tau) {
  return current + (target - current) * adaptationAlpha(dt, tau);
}

int framesToConverge(float start, float target, float tolerance, float dt, float tau) {
  const float gap = std::abs(start - target);
  if (gap <= tolerance)
    return 0;
  // gap * exp(-n dt / tau) <= tolerance  =>  n >= tau / dt * ln(gap / tolerance)
  return static_cast<int>(std::ceil(tau / dt * std::log(gap / tolerance)));
}

} // namespace terranaut::passes
