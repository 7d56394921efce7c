#version 450 core
// GGX prefiltered specular cube, one mip per dispatch (roughness uRoughness), importance sampled from
// the mipped equirect panorama with Karis' PDF-based source LOD to keep few samples noise-free.
// N = V = R (split-sum assumption); roughness 0 is a straight copy.
#include "lib/slots.glsl"
#include "sky/bake_params.glsl"
#include "sky/ibl_common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform writeonly imageCube uOut;
layout(binding = SKY_PANORAMA_UNIT) uniform sampler2D uPanorama;

vec3 samplePanorama(vec3 d, float lod) { return textureLod(uPanorama, equirectUv(d), lod).rgb; }

void main() {
  ivec3 p = ivec3(gl_GlobalInvocationID.xyz);
  int size = imageSize(uOut).x;
  if (p.x >= size || p.y >= size) return;
  vec3 n = cubeDir(p, size);
  if (uRoughness <= 0.0) {
    imageStore(uOut, p, vec4(samplePanorama(n, 0.0), 1.0));
    return;
  }
  ivec2 psize = textureSize(uPanorama, 0);
  float texelSolidAngle = 4.0 * kIblPi / float(psize.x * psize.y);
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (int i = 0; i < uSamples; ++i) {
    vec3 h = importanceSampleGgx(hammersley(uint(i), uint(uSamples)), n, uRoughness);
    vec3 l = normalize(2.0 * dot(n, h) * h - n);
    float nDotL = dot(n, l);
    if (nDotL <= 0.0) continue;
    float nDotH = max(dot(n, h), 0.0);
    float pdf = ggxD(nDotH, uRoughness) * 0.25; // D * NdotH / (4 VdotH) with V = N
    float sampleSolidAngle = 1.0 / (float(uSamples) * pdf + 1e-6);
    float lod = max(0.5 * log2(sampleSolidAngle / texelSolidAngle) + 1.0, 0.0);
    sum += samplePanorama(l, lod) * nDotL;
    weight += nDotL;
  }
  imageStore(uOut, p, vec4(sum / max(weight, 1e-6), 1.0));
}
