// The shared prologue of the full-screen compute passes: 8x8 groups cover the image, so the edge
// groups run partly outside it. COMPUTE_TEXEL declares the invocation's texel `p` and the image size
// `size`, and returns from main() outside the image; texelUv is the texel centre in [0, 1]^2.
#ifndef LIB_COMPUTE_GLSL
#define LIB_COMPUTE_GLSL
#define COMPUTE_TEXEL(p, size, image)                                                                   \
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);                                                          \
  ivec2 size = imageSize(image);                                                                      \
  if (any(greaterThanEqual(p, size))) return

vec2 texelUv(ivec2 p, ivec2 size) { return (vec2(p) + 0.5) / vec2(size); }
#endif
