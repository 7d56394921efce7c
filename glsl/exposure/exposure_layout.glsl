// Auto-exposure layout and the luminance -> histogram bin rule. Mirror: src/passes/exposure_reference.h.
// Bins come from the float's bits (16 octaves from 2^-10, 16 linear sub-bins per octave) and the
// luminance from exact small-integer weights, so the CPU reference lands every pixel in the same bin.
#ifndef EXPOSURE_LAYOUT_GLSL
#define EXPOSURE_LAYOUT_GLSL
const int kHistogramBins = 256;
const int kMinLog2Lum = -10;
const int kHistogramTexelsPerThread = 4; // per axis: each histogram thread bins 4x4 pixels

struct ExposureState {
  float exposure;       // what the composite multiplies HDR by
  float target;         // metered target this frame (before adaptation)
  float meteredLog2Lum; // mean log2 luminance of the metered percentile band
  uint frames;          // adaptation steps taken
};

uint luminanceBin(vec3 c) {
  // 256 x Rec.709-ish luminance with integer weights (54, 183, 19)/256: each product of a half-float
  // and a small integer is exact, so fused or unfused evaluation gives the same float.
  precise float l256 = (c.r * 54.0 + c.g * 183.0) + c.b * 19.0;
  if (!(l256 > 0.0)) return 0u;
  uint bits = floatBitsToUint(l256);
  int octave = int(bits >> 23) - 127 - 8 - kMinLog2Lum;
  int bin = octave * 16 + int((bits >> 19) & 15u);
  return uint(clamp(bin, 0, kHistogramBins - 1));
}

// Representative log2 luminance of a bin (centre of its linear sub-range).
float binLog2Luminance(int b) {
  return float(b / 16 + kMinLog2Lum) + log2(1.0 + (float(b % 16) + 0.5) / 16.0);
}
#endif
