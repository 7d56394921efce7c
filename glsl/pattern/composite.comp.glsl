#version 450 core
// Foundation test scene, part 3: composites the triangle over the pattern and encodes sRGB.
#include "lib/compute.glsl"
#include "lib/slots.glsl"
#include "lib/color.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = PATTERN_UNIT) uniform sampler2D uPattern;
layout(binding = PATTERN_TRIANGLE_UNIT) uniform sampler2D uTriangle;
layout(binding = OUT_IMAGE, rgba8) uniform writeonly image2D uOut;

void main() {
  COMPUTE_TEXEL(p, size, uOut);
  vec3 bg = texelFetch(uPattern, p, 0).rgb;
  vec4 tri = texelFetch(uTriangle, p, 0);
  vec3 c = mix(bg, tri.rgb, tri.a * 0.85);
  // Image row 0 is the bottom in GL; the harness flips on read-back.
  imageStore(uOut, p, vec4(linearToSrgb(c), 1.0));
}
