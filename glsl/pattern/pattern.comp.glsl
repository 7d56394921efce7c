#version 450 core
// Foundation test scene, part 1: a compute shader writes a deterministic pattern into an image.
#include "lib/compute.glsl"
#include "lib/slots.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform writeonly image2D uOut;

void main() {
  COMPUTE_TEXEL(p, size, uOut);
  vec2 uv = texelUv(p, size);
  float checker = float(((p.x / 32) + (p.y / 32)) & 1);
  vec3 c = vec3(uv.x, uv.y, 0.5) * (0.55 + 0.45 * checker);
  imageStore(uOut, p, vec4(c, 1.0));
}
