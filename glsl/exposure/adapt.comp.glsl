#version 450 core
// Auto-exposure 2/2: percentile metering of the histogram and exponential adaptation (one group).
// The percentile walk is serial on one thread: 256 steps are cheaper than a parallel scan's barriers.
#include "lib/slots.glsl"
#include "exposure/exposure_layout.glsl"
layout(local_size_x = 256) in;
layout(std430, binding = EXPOSURE_HISTOGRAM_BUFFER) readonly buffer Histogram { uint bins[]; };
layout(std430, binding = EXPOSURE_STATE_BUFFER) buffer Exposure { ExposureState state; };
// Mirror: passes::AdaptParams (src/passes/pass_params.h).
layout(std140, binding = PASS_BLOCK) uniform AdaptParams {
  float uLowPercentile;  // ignore the darkest fraction
  float uHighPercentile; // and everything above this fraction
  float uKey;            // target luminance after exposure
  float uMinExposure;
  float uMaxExposure;
  float uAlpha;          // 1 - exp(-dt / tau)
  int uAuto;
  float uFixedExposure;
};
shared float sCount[kHistogramBins];

void main() {
  uint i = gl_LocalInvocationIndex;
  sCount[i] = float(bins[i]);
  barrier();
  if (i != 0u) return;
  float total = 0.0;
  for (int b = 0; b < kHistogramBins; ++b) total += sCount[b];
  float lo = uLowPercentile * total, hi = uHighPercentile * total;
  float cum = 0.0, w = 0.0, sum = 0.0;
  for (int b = 0; b < kHistogramBins; ++b) {
    float a1 = cum + sCount[b];
    float overlap = max(0.0, min(a1, hi) - max(cum, lo));
    w += overlap;
    sum += overlap * binLog2Luminance(b);
    cum = a1;
  }
  float current = state.exposure;
  float target = current;
  if (w > 0.0) {
    state.meteredLog2Lum = sum / w;
    target = clamp(uKey / exp2(sum / w), uMinExposure, uMaxExposure);
  }
  state.target = target;
  state.exposure = uAuto != 0 ? current + (target - current) * uAlpha : uFixedExposure;
  state.frames += 1u;
}
