#version 450 core
// GTAO horizon search (Jimenez et al. 2016), one invocation per half-res pixel: per slice, march both
// directions for the highest horizon, clamp to the normal's hemisphere and integrate the cosine-
// weighted visible arc analytically. Output r = visibility, g = view distance (0 = sky).
#include "lib/gbuffer.glsl"
#include "lib/slots.glsl"
#include "lib/view_uniforms.glsl"
#include "lib/octahedral.glsl"
#include "gtao/gtao_common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rg16f) uniform writeonly image2D uOut;
// Mirror: passes::GtaoHorizonParams (src/passes/pass_params.h).
layout(std140, binding = PASS_BLOCK) uniform GtaoHorizonParams {
  int uSlices;
  int uSteps;         // per side
  float uRadius;      // world units
  float uFalloffMul;  // weight = saturate(dist * mul + add): 1 inside, 0 at the radius
  float uFalloffAdd;
  float uMaxRadiusPx; // full-res pixels
  float uPower;
  int uFrameNoise;    // added to the noise index (0 for a static pattern)
};

const float kPi = 3.14159265;
const float kHalfPi = 1.5707963;

void main() {
  ivec2 q = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(q, imageSize(uOut)))) return;
  ivec2 fullSize = textureSize(uDepth, 0);
  vec2 fs = vec2(fullSize);
  ivec2 p = min(q * 2, fullSize - 1);
  float dist = gtaoViewDistance(texelFetch(uDepth, p, 0).r);
  if (dist <= 0.0) {
    imageStore(uOut, q, vec4(1.0, 0.0, 0.0, 0.0));
    return;
  }
  vec3 P = gtaoViewPosition(p, dist, fs);
  vec3 N = normalize(mat3(uView) * octDecode(texelFetch(uNormal, p, 0).rg));
  vec3 V = normalize(-P);
  // Projected radius: NDC y spans 2 over fullSize.y pixels.
  float radiusPx = min(uRadius * uProj[1][1] * 0.5 * fs.y / dist, uMaxRadiusPx);
  if (radiusPx < 1.0) { // the whole kernel fits in one pixel: nothing to resolve
    imageStore(uOut, q, vec4(1.0, dist, 0.0, 0.0));
    return;
  }
  int k = (gtaoNoiseIndex(q) + uFrameNoise) & 15;
  float sliceNoise = (float(k) + 0.5) / 16.0;
  float stepNoise = (float((k * 5 + 3) & 15) + 0.5) / 16.0; // a permutation: decorrelated from the slice
  const float kMinPx = 1.5; // never sample our own texel

  float visibility = 0.0;
  for (int slice = 0; slice < uSlices; ++slice) {
    float phi = (float(slice) + sliceNoise) * kPi / float(uSlices);
    vec2 omega = vec2(cos(phi), sin(phi)); // screen y and view y are both up in GL
    vec3 dirV = vec3(omega, 0.0);
    vec3 orthoDir = dirV - dot(dirV, V) * V;
    vec3 axis = normalize(cross(orthoDir, V));
    vec3 projN = N - axis * dot(N, axis);
    float projLen = length(projN);
    float cosN = clamp(dot(projN, V) / max(projLen, 1e-6), -1.0, 1.0);
    float n = sign(dot(orthoDir, projN)) * acos(cosN);
    float lowCos0 = cos(n + kHalfPi), lowCos1 = cos(n - kHalfPi);
    float hc0 = lowCos0, hc1 = lowCos1; // +omega side, -omega side
    for (int s = 0; s < uSteps; ++s) {
      float t = fract(stepNoise + float(slice + s * uSlices) * 0.618034);
      t = (float(s) + t) / float(uSteps);
      vec2 off = omega * (t * t * radiusPx + kMinPx);
      ivec2 s0 = ivec2(floor(vec2(p) + 0.5 + off));
      ivec2 s1 = ivec2(floor(vec2(p) + 0.5 - off));
      if (all(greaterThanEqual(s0, ivec2(0))) && all(lessThan(s0, fullSize))) {
        float d0 = gtaoViewDistance(texelFetch(uDepth, s0, 0).r);
        if (d0 > 0.0) {
          vec3 delta = gtaoViewPosition(s0, d0, fs) - P;
          float len = length(delta);
          float w = clamp(len * uFalloffMul + uFalloffAdd, 0.0, 1.0);
          hc0 = max(hc0, mix(lowCos0, dot(delta / len, V), w));
        }
      }
      if (all(greaterThanEqual(s1, ivec2(0))) && all(lessThan(s1, fullSize))) {
        float d1 = gtaoViewDistance(texelFetch(uDepth, s1, 0).r);
        if (d1 > 0.0) {
          vec3 delta = gtaoViewPosition(s1, d1, fs) - P;
          float len = length(delta);
          float w = clamp(len * uFalloffMul + uFalloffAdd, 0.0, 1.0);
          hc1 = max(hc1, mix(lowCos1, dot(delta / len, V), w));
        }
      }
    }
    float h0 = n + clamp(-acos(clamp(hc1, -1.0, 1.0)) - n, -kHalfPi, kHalfPi);
    float h1 = n + clamp(acos(clamp(hc0, -1.0, 1.0)) - n, -kHalfPi, kHalfPi);
    float sinN = sin(n);
    float a0 = (cosN + 2.0 * h0 * sinN - cos(2.0 * h0 - n)) * 0.25;
    float a1 = (cosN + 2.0 * h1 * sinN - cos(2.0 * h1 - n)) * 0.25;
    visibility += projLen * (a0 + a1);
  }
  // Single slices of an open plane integrate to cos n + n sin n, above 1 for tilted normals; only the
  // average over all directions is 1, so clamping happens after the denoiser has averaged them.
  visibility = pow(max(visibility / float(uSlices), 0.0), uPower);
  imageStore(uOut, q, vec4(visibility, dist, 0.0, 0.0));
}
