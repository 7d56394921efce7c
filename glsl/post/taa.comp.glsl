#version 450 core
// TAA resolve: reproject the history with the G-buffer motion (dilated to the closest depth in 3x3),
// clip it to the current 3x3 neighbourhood's variance box in YCoCg, blend 1/(1+luma)-weighted.
// TAA_CROSS (the low preset) reads a 5-tap cross instead of the 3x3 block, reprojects with the
// centre's own motion (no depth dilation) and takes one bilinear history tap instead of the 5-tap
// Catmull-Rom: 7 fetches per pixel instead of 25.
#include "lib/compute.glsl"
#include "lib/gbuffer.glsl"
#include "lib/slots.glsl"
#include "lib/view_uniforms.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = TAA_CURRENT_UNIT) uniform sampler2D uCurrent;
layout(binding = TAA_HISTORY_UNIT) uniform sampler2D uHistory; // bilinear, clamp to edge
layout(binding = OUT_IMAGE, rgba16f) uniform writeonly image2D uOut;
// Mirror: passes::TaaParams (src/passes/pass_params.h).
layout(std140, binding = PASS_BLOCK) uniform TaaParams {
  int uHistoryValid;
  float uBlend; // weight of the current frame
  float uGamma; // variance box half-size in standard deviations
  int uClip;    // 0 disables the neighbourhood clip (tests show the ghost it prevents)
};
#ifdef TAA_CROSS
const int kTapCount = 5; // the low preset's cross neighbourhood
#else
const int kTapCount = 9; // 3x3
#endif

vec3 toYCoCg(vec3 c) {
  return vec3(dot(c, vec3(0.25, 0.5, 0.25)), dot(c, vec3(0.5, 0.0, -0.5)), dot(c, vec3(-0.25, 0.5, -0.25)));
}
vec3 fromYCoCg(vec3 c) { return vec3(c.x + c.y - c.z, c.x + c.z, c.x - c.y - c.z); }

// Clips `h` toward the box centre along the segment (Playdead's clip, not a per-axis clamp).
vec3 clipToBox(vec3 h, vec3 lo, vec3 hi) {
  vec3 c = 0.5 * (hi + lo), e = 0.5 * (hi - lo) + 1e-5;
  vec3 v = h - c;
  vec3 a = abs(v / e);
  float m = max(a.x, max(a.y, a.z));
  return m > 1.0 ? c + v / m : h;
}

// 5-tap bicubic Catmull-Rom from bilinear taps (Jimenez, Filmic SMAA): keeps the history sharp.
vec3 sampleHistory(vec2 uv, vec2 size) {
  vec2 pos = uv * size, c = floor(pos - 0.5) + 0.5, f = pos - c;
  vec2 w0 = f * (-0.5 + f * (1.0 - 0.5 * f)), w1 = 1.0 + f * f * (-2.5 + 1.5 * f);
  vec2 w2 = f * (0.5 + f * (2.0 - 1.5 * f)), w3 = f * f * (-0.5 + 0.5 * f);
  vec2 w12 = w1 + w2, tc0 = (c - 1.0) / size, tc3 = (c + 2.0) / size, tc12 = (c + w2 / w12) / size;
  vec3 r = textureLod(uHistory, vec2(tc12.x, tc0.y), 0.0).rgb * (w12.x * w0.y) +
           textureLod(uHistory, vec2(tc0.x, tc12.y), 0.0).rgb * (w0.x * w12.y) +
           textureLod(uHistory, tc12, 0.0).rgb * (w12.x * w12.y) +
           textureLod(uHistory, vec2(tc3.x, tc12.y), 0.0).rgb * (w3.x * w12.y) +
           textureLod(uHistory, vec2(tc12.x, tc3.y), 0.0).rgb * (w12.x * w3.y);
  float w = w12.x * w0.y + w0.x * w12.y + w12.x * w12.y + w3.x * w12.y + w12.x * w3.y;
  return max(r / w, vec3(0.0));
}

void main() {
  COMPUTE_TEXEL(p, size, uOut);
  vec3 cur = texelFetch(uCurrent, p, 0).rgb;
  if (uHistoryValid == 0) {
    imageStore(uOut, p, vec4(cur, 1.0));
    return;
  }
  vec3 m1 = vec3(0.0), m2 = vec3(0.0), lo = vec3(1e30), hi = vec3(-1e30);
  float closest = -1.0;
  ivec2 closestP = p;
#ifdef TAA_CROSS
  // Low preset (TaaSettings::crossNeighbourhood): the centre and its 4 direct neighbours.
  const ivec2 kTaps[kTapCount] = ivec2[](ivec2(0, 0), ivec2(-1, 0), ivec2(1, 0), ivec2(0, -1), ivec2(0, 1));
  for (int i = 0; i < kTapCount; ++i) {
    ivec2 q = clamp(p + kTaps[i], ivec2(0), size - 1);
#else
  for (int i = 0; i < kTapCount; ++i) { // 3x3, row by row
    ivec2 q = clamp(p + ivec2(i % 3 - 1, i / 3 - 1), ivec2(0), size - 1);
#endif
    vec3 c = toYCoCg(texelFetch(uCurrent, q, 0).rgb);
    m1 += c;
    m2 += c * c;
    lo = min(lo, c);
    hi = max(hi, c);
#ifndef TAA_CROSS // the low preset reprojects with the centre's own motion (no depth fetches)
    float d = texelFetch(uDepth, q, 0).r;
    if (d > closest) closest = d, closestP = q; // reverse-Z: larger is nearer
#endif
  }
  vec2 uv = texelUv(p, size);
  vec2 prevUv = uv - texelFetch(uMotion, closestP, 0).rg;
  if (any(lessThan(prevUv, vec2(0.0))) || any(greaterThan(prevUv, vec2(1.0)))) {
    imageStore(uOut, p, vec4(cur, 1.0)); // history was off-screen: nothing to reuse
    return;
  }
#ifdef TAA_CROSS
  vec3 hist = toYCoCg(max(textureLod(uHistory, prevUv, 0.0).rgb, vec3(0.0))); // one bilinear tap
#else
  vec3 hist = toYCoCg(sampleHistory(prevUv, vec2(size)));
#endif
  vec3 c = toYCoCg(cur);
  if (uClip != 0) {
    vec3 mu = m1 / float(kTapCount), sigma = sqrt(max(m2 / float(kTapCount) - mu * mu, 0.0));
    // The variance box, intersected with the min/max box so it never grows past the neighbourhood,
    // and stretched to hold the centre sample: an isolated highlight lies outside its own variance
    // box, and clipping the history below it would dim it for good.
    vec3 boxLo = min(max(lo, mu - uGamma * sigma), c), boxHi = max(min(hi, mu + uGamma * sigma), c);
    hist = clipToBox(hist, boxLo, boxHi);
  }
  float wc = uBlend / (1.0 + c.x), wh = (1.0 - uBlend) / (1.0 + max(hist.x, 0.0));
  vec3 outC = fromYCoCg((c * wc + hist * wh) / (wc + wh));
  if (any(isnan(outC)) || any(isinf(outC))) outC = cur;
  imageStore(uOut, p, vec4(max(outC, vec3(0.0)), 1.0));
}
