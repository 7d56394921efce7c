#version 450 core
// Auto-exposure 1/2: log-luminance histogram of the lit HDR (every uStride-th pixel per axis: the
// low preset meters a quarter of them). A 16x16 group covers a tile of
// (16 * kHistogramTexelsPerThread)^2 metered pixels: each thread walks its pixels with a 16-pixel stride (so
// neighbouring threads read neighbouring texels) and merges runs of equal bins in registers before
// touching shared memory. Sky and flat ground give long runs, so shared-atomic contention drops
// several-fold and the per-group flush of 256 global atomics happens 16x less often than with one
// pixel per thread. Counts are integers: the result is the same histogram whatever the order.
#include "lib/slots.glsl"
#include "exposure/exposure_layout.glsl"
layout(local_size_x = 16, local_size_y = 16) in;
layout(binding = HDR_UNIT) uniform sampler2D uHdr;
layout(std430, binding = EXPOSURE_HISTOGRAM_BUFFER) buffer Histogram { uint bins[]; };
// Mirror: passes::ExposureHistogramParams (src/passes/pass_params.h).
layout(std140, binding = PASS_BLOCK) uniform ExposureHistogramParams {
  int uStride; // bin the pixels whose coordinates are multiples of this (MeteringParams::stride)
};
shared uint sBins[kHistogramBins];

void main() {
  uint li = gl_LocalInvocationIndex;
  sBins[li] = 0u;
  barrier();
  const ivec2 size = (textureSize(uHdr, 0) + uStride - 1) / uStride; // the metered grid
  const ivec2 tile = ivec2(gl_WorkGroupID.xy) * (16 * kHistogramTexelsPerThread) + ivec2(gl_LocalInvocationID.xy);
  uint runBin = 0u, runCount = 0u;
  for (int j = 0; j < kHistogramTexelsPerThread; ++j) {
    for (int i = 0; i < kHistogramTexelsPerThread; ++i) {
      const ivec2 p = tile + 16 * ivec2(i, j);
      if (any(greaterThanEqual(p, size))) continue;
      const uint b = luminanceBin(texelFetch(uHdr, p * uStride, 0).rgb);
      if (b != runBin && runCount != 0u) {
        atomicAdd(sBins[runBin], runCount);
        runCount = 0u;
      }
      runBin = b;
      ++runCount;
    }
  }
  if (runCount != 0u) atomicAdd(sBins[runBin], runCount);
  barrier();
  uint n = sBins[li];
  if (n != 0u) atomicAdd(bins[li], n);
}
