// Cascaded shadow lookup shared by lighting and the debug views. Mirror: src/passes/cascades.h.
// Shadow depth is conventional ([0,1], near 0), unlike the camera's reverse-Z.
#ifndef SHADOW_CASCADES_GLSL
#define SHADOW_CASCADES_GLSL
#include "lib/slots.glsl"
layout(std140, binding = SHADOW_BLOCK) uniform ShadowBlock {
  mat4 uCascadeViewProj[4];
  vec4 uSplitFar;
  vec4 uTexelWorld;
  vec4 uShadowParams; // resolution, blend band, enabled, active cascade count (quality preset)
  vec4 uShadowTowardSun;
};

// PCF kernel side (quality presets, src/passes/quality.h): 4 = 16 taps, 2 = 4 taps, 1 = one
// bilinear compare (the low preset).
#ifndef SHADOW_PCF_SIDE
#define SHADOW_PCF_SIDE 4
#endif
// Most cascades the preset draws (src/passes/quality.h). With one there is no blend band: llvmpipe
// runs both sides of every branch, so the second lookup must be compiled out, not skipped.
#ifndef SHADOW_CASCADE_COUNT
#define SHADOW_CASCADE_COUNT 4
#endif

// Cascade index for a view distance, or 4 beyond the last active cascade.
int cascadeIndex(float viewDist) {
  int count = int(uShadowParams.w);
  for (int i = 0; i < count; ++i)
    if (viewDist < uSplitFar[i]) return i;
  return 4;
}

// SIDE x SIDE taps at half-texel offsets, each a hardware 2x2 bilinear comparison: 4x4 gives a smooth
// 5x5-texel footprint, 2x2 a 3x3 one.
float pcfCascade(sampler2DArrayShadow shadowMap, int c, vec3 worldPos, vec3 n) {
  float texel = uTexelWorld[c];
  float ndl = clamp(dot(n, uShadowTowardSun.xyz), 0.0, 1.0);
  // Normal offset grows at grazing angles, where depth-slope acne is worst.
  vec3 p = worldPos + n * texel * (1.0 + 1.5 * (1.0 - ndl));
  vec4 clip = uCascadeViewProj[c] * vec4(p, 1.0);
  vec3 s = clip.xyz / clip.w;
  vec2 uv = s.xy * 0.5 + 0.5;
  float depth = s.z - 0.0003;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;
  float inv = 1.0 / uShadowParams.x;
  float sum = 0.0;
  const float mid = 0.5 * float(SHADOW_PCF_SIDE - 1);
  for (int y = 0; y < SHADOW_PCF_SIDE; ++y)
    for (int x = 0; x < SHADOW_PCF_SIDE; ++x) {
      vec2 o = (vec2(x, y) - mid) * inv;
      sum += texture(shadowMap, vec4(uv + o, float(c), depth));
    }
  return sum / float(SHADOW_PCF_SIDE * SHADOW_PCF_SIDE);
}

// Visibility in [0,1]; blends into the next cascade over the last `blend band` of each slice.
float shadowVisibility(sampler2DArrayShadow shadowMap, vec3 worldPos, vec3 n, float viewDist) {
  if (uShadowParams.z < 0.5) return 1.0;
  int c = cascadeIndex(viewDist);
  if (c >= 4) return 1.0;
  float vis = pcfCascade(shadowMap, c, worldPos, n);
#if SHADOW_CASCADE_COUNT > 1
  float start = c == 0 ? 0.0 : uSplitFar[c - 1];
  float band = (uSplitFar[c] - start) * uShadowParams.y;
  float t = (viewDist - (uSplitFar[c] - band)) / band;
  if (t > 0.0) {
    float next = c < int(uShadowParams.w) - 1 ? pcfCascade(shadowMap, c + 1, worldPos, n) : 1.0;
    vis = mix(vis, next, clamp(t, 0.0, 1.0));
  }
#endif
  return vis;
}
#endif
