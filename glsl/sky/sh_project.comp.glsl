#version 450 core
// Projects the equirect panorama onto 9 real SH coefficients (rgb), weighting each texel by its solid
// angle. One work group; the SSBO then holds sum L(w) Y_i(w) dw.
#include "lib/slots.glsl"
#include "sky/ibl_common.glsl"
layout(local_size_x = 64) in; // 64 x 9 vec3 of shared memory stays well under the 32 KiB minimum
layout(binding = SKY_PANORAMA_UNIT) uniform sampler2D uPanorama;
layout(std430, binding = SKY_SH_BUFFER) writeonly buffer ShOut { vec4 uSh[9]; };
shared vec3 sAcc[64][9];

void main() {
  uint tid = gl_LocalInvocationIndex;
  ivec2 size = textureSize(uPanorama, 0);
  vec3 acc[9];
  for (int i = 0; i < 9; ++i) acc[i] = vec3(0.0);
  for (int idx = int(tid); idx < size.x * size.y; idx += 64) {
    ivec2 p = ivec2(idx % size.x, idx / size.x);
    vec2 uv = (vec2(p) + 0.5) / vec2(size);
    vec3 d = equirectDir(uv);
    float dOmega = (2.0 * kIblPi / float(size.x)) * (kIblPi / float(size.y)) * sin(uv.y * kIblPi);
    vec3 L = texelFetch(uPanorama, p, 0).rgb * dOmega;
    acc[0] += L * 0.282095;
    acc[1] += L * 0.488603 * d.y;
    acc[2] += L * 0.488603 * d.z;
    acc[3] += L * 0.488603 * d.x;
    acc[4] += L * 1.092548 * d.x * d.y;
    acc[5] += L * 1.092548 * d.y * d.z;
    acc[6] += L * 0.315392 * (3.0 * d.z * d.z - 1.0);
    acc[7] += L * 1.092548 * d.x * d.z;
    acc[8] += L * 0.546274 * (d.x * d.x - d.y * d.y);
  }
  for (int i = 0; i < 9; ++i) sAcc[tid][i] = acc[i];
  barrier();
  for (uint stride = 32u; stride > 0u; stride >>= 1u) {
    if (tid < stride)
      for (int i = 0; i < 9; ++i) sAcc[tid][i] += sAcc[tid + stride][i];
    barrier();
  }
  if (tid < 9u) uSh[tid] = vec4(sAcc[0][tid], 0.0);
}
