// CPU twin of the auto-exposure kernels (glsl/exposure/*): the histogram bin rule, percentile
// metering and exponential adaptation as plain functions, for tests and for reasoning about tau.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

namespace terranaut::passes {

inline constexpr int kHistogramBins = 256;
inline constexpr int kMinLog2Lum = -10; // bin 0 starts at 2^-10; 16 bins per octave up to 2^6
// Pixels per histogram thread, per axis (glsl/exposure/histogram.comp.glsl): the dispatch covers
// the image divided by this.
inline constexpr int kHistogramTexelsPerThread = 4;

// std430 mirror of ExposureState in glsl/exposure/exposure_layout.glsl.
struct ExposureState {
  float exposure = 1.5f;
  float target = 1.5f;
  float meteredLog2Lum = 0.0f;
  std::uint32_t frames = 0;
};
static_assert(sizeof(ExposureState) == 16, "ExposureState must match the std430 block");

struct MeteringParams {
  float lowPercentile = 0.5f;   // ignore the darkest 50%
  float highPercentile = 0.95f; // and the brightest 5%
  float key = 0.5f;             // metered luminance maps to this after exposure
  float minExposure = 0.8f;     // spec §8 clamp
  float maxExposure = 2.6f;
  float tau = 1.1f; // adaptation time constant, seconds
  // The histogram bins every stride-th pixel on each axis (from pixel 0): 2 at the low preset, a
  // quarter of the pixels; the percentile band's mean moves by a few hundredths of a stop
  // (AutoExposureGpu.StridedMeteringStaysWithinTolerance).
  int stride = 1;
};

int luminanceBin(float r, float g, float b);
float binLog2Luminance(int bin);
// rgba: w*h RGBA float pixels (alpha ignored); bins the pixels (x, y) with x and y multiples of
// stride (MeteringParams::stride).
std::vector<std::uint32_t> luminanceHistogram(std::span<const float> rgba, int width, int height,
                                              int stride = 1);
// Mean log2 luminance of the [low, high] percentile band; false when the histogram is empty.
bool meteredLog2Luminance(std::span<const std::uint32_t> bins, const MeteringParams& p, float& out);
float targetExposure(std::span<const std::uint32_t> bins, const MeteringParams& p, float current);
float adaptationAlpha(float dt, float tau); // fraction of the gap closed per frame
float adaptExposure(float current, float target, float dt, float tau);
// Frames until |exposure - target| <= tolerance starting from `start` (target constant).
int framesToConverge(float start, float target, float tolerance, float dt, float tau);

} // namespace terranaut::passes
