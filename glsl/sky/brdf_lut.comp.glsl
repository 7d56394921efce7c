#version 450 core
// Split-sum BRDF LUT (Karis 2013): x = NdotV, y = roughness, rg = (scale, bias) on F0, Smith-GGX
// height-uncorrelated G with k = alpha / 2 for IBL.
#include "lib/compute.glsl"
#include "lib/slots.glsl"
#include "sky/bake_params.glsl"
#include "sky/ibl_common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rg16f) uniform writeonly image2D uOut;

float gSchlick(float nDotX, float k) { return nDotX / (nDotX * (1.0 - k) + k); }

void main() {
  COMPUTE_TEXEL(p, size, uOut);
  float nDotV = max((float(p.x) + 0.5) / float(size.x), 1e-3);
  float roughness = (float(p.y) + 0.5) / float(size.y);
  vec3 v = vec3(sqrt(1.0 - nDotV * nDotV), 0.0, nDotV);
  vec3 n = vec3(0.0, 0.0, 1.0);
  float k = roughness * roughness / 2.0;
  float a = 0.0, b = 0.0;
  for (int i = 0; i < uSamples; ++i) {
    vec3 h = importanceSampleGgx(hammersley(uint(i), uint(uSamples)), n, roughness);
    vec3 l = normalize(2.0 * dot(v, h) * h - v);
    float nDotL = max(l.z, 0.0), nDotH = max(h.z, 0.0), vDotH = max(dot(v, h), 0.0);
    if (nDotL <= 0.0) continue;
    float g = gSchlick(nDotV, k) * gSchlick(nDotL, k);
    float gVis = g * vDotH / (nDotH * nDotV);
    float fc = pow(1.0 - vDotH, 5.0);
    a += (1.0 - fc) * gVis;
    b += fc * gVis;
  }
  imageStore(uOut, p, vec4(a / float(uSamples), b / float(uSamples), 0.0, 0.0));
}
