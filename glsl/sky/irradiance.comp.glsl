#version 450 core
// Diffuse irradiance cube from SH9 (Ramamoorthi & Hanrahan 2001). Stores E(n) / pi, the radiance of a
// white Lambertian surface, so the lighting's diffuse IBL is albedo * texture(irradiance, n).
#include "lib/slots.glsl"
#include "sky/ibl_common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform writeonly imageCube uOut;
layout(std430, binding = SKY_SH_BUFFER) readonly buffer ShIn { vec4 uSh[9]; };

void main() {
  ivec3 p = ivec3(gl_GlobalInvocationID.xyz);
  int size = imageSize(uOut).x;
  if (p.x >= size || p.y >= size) return;
  vec3 d = cubeDir(p, size);
  // Cosine-lobe band factors A_l / pi: 1, 2/3, 1/4.
  vec3 e = uSh[0].rgb * 0.282095;
  e += (2.0 / 3.0) * 0.488603 * (uSh[1].rgb * d.y + uSh[2].rgb * d.z + uSh[3].rgb * d.x);
  e += 0.25 * (uSh[4].rgb * 1.092548 * d.x * d.y + uSh[5].rgb * 1.092548 * d.y * d.z +
               uSh[6].rgb * 0.315392 * (3.0 * d.z * d.z - 1.0) + uSh[7].rgb * 1.092548 * d.x * d.z +
               uSh[8].rgb * 0.546274 * (d.x * d.x - d.y * d.y));
  imageStore(uOut, p, vec4(max(e, vec3(0.0)), 1.0));
}
