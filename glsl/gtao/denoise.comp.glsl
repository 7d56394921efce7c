#version 450 core
// GTAO spatial denoise at half res: depth-aware 4x4 box, which covers each of the 16 noise rotations
// once, so the slice pattern averages out. Keeps g = the centre's view distance for the upsample.
#include "lib/slots.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = GTAO_HALF_UNIT) uniform sampler2D uRaw; // r = visibility, g = view distance (0 = sky)
layout(binding = OUT_IMAGE, rg16f) uniform writeonly image2D uOut;
#include "gtao/filter_params.glsl"

void main() {
  ivec2 q = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(uOut);
  if (any(greaterThanEqual(q, size))) return;
  vec2 c = texelFetch(uRaw, q, 0).rg;
  if (c.g <= 0.0) {
    imageStore(uOut, q, vec4(1.0, 0.0, 0.0, 0.0));
    return;
  }
  // At the borders the window slides inward instead of clamping, so it still holds all 16 rotations
  // (a clamped window repeats some and biases the average).
  ivec2 start = clamp(q - 1, ivec2(0), max(size - 4, ivec2(0)));
  float sum = 0.0, wsum = 0.0;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      vec2 s = texelFetch(uRaw, min(start + ivec2(x, y), size - 1), 0).rg;
      float w = s.g > 0.0 ? clamp(1.0 - abs(s.g - c.g) / (c.g * uDepthTolerance), 0.0, 1.0) : 0.0;
      sum += s.r * w;
      wsum += w;
    }
  imageStore(uOut, q, vec4(min(sum / max(wsum, 1e-6), 1.0), c.g, 0.0, 0.0));
}
