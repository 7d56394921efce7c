#version 450 core
// GTAO depth-aware upsample to full res: bilinear weights over the 2x2 half-res neighbours times a
// view-distance similarity weight, falling back to the closest-distance neighbour across edges.
#include "lib/gbuffer.glsl"
#include "lib/slots.glsl"
#include "lib/view_uniforms.glsl"
#include "gtao/gtao_common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = GTAO_HALF_UNIT) uniform sampler2D uHalf; // r = visibility, g = view distance of texel 2q
layout(binding = OUT_IMAGE, r8) uniform writeonly image2D uOut;
#include "gtao/filter_params.glsl"

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(uOut)))) return;
  float dist = gtaoViewDistance(texelFetch(uDepth, p, 0).r);
  if (dist <= 0.0) {
    imageStore(uOut, p, vec4(1.0));
    return;
  }
  ivec2 halfSize = textureSize(uHalf, 0);
  ivec2 q0 = p >> 1;           // half-res texel q sits on full-res texel 2q
  vec2 t = vec2(p & 1) * 0.5;  // so odd pixels are halfway to the next one
  float sum = 0.0, wsum = 0.0, best = 1e30, bestAo = 1.0;
  for (int i = 0; i < 4; ++i) {
    ivec2 o = ivec2(i & 1, i >> 1);
    vec2 s = texelFetch(uHalf, min(q0 + o, halfSize - 1), 0).rg;
    if (s.g <= 0.0) continue;
    float diff = abs(s.g - dist);
    if (diff < best) best = diff, bestAo = s.r;
    float bil = (o.x == 1 ? t.x : 1.0 - t.x) * (o.y == 1 ? t.y : 1.0 - t.y);
    float w = bil * clamp(1.0 - diff / (dist * uDepthTolerance), 0.0, 1.0);
    sum += s.r * w;
    wsum += w;
  }
  imageStore(uOut, p, vec4(wsum > 1e-3 ? sum / wsum : bestAo));
}
