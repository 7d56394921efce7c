// The cloud overlay (premultiplied rgb, a = 1 - transmittance) at one full-resolution pixel. With a
// half- or quarter-resolution overlay, each full pixel takes its four nearest overlay texels, bilinear
// weights scaled by how well each texel's ray depth (the full pixel it was marched at) matches this
// pixel's depth. A texel whose ray stopped farther than this pixel may hold cloud in front of nothing
// here, so it gets no weight: clouds never bleed over near geometry. A nearer one stopped early (less
// cloud, never wrong cloud) and is the fallback when nothing matches. Shared by the cloud composite
// (clouds/composite.comp.glsl) and the low preset's merged shading pass (lighting/shading.comp.glsl).
#ifndef CLOUDS_OVERLAY_SAMPLE_GLSL
#define CLOUDS_OVERLAY_SAMPLE_GLSL
#include "lib/gbuffer.glsl"
#include "lib/slots.glsl"
#include "clouds/cloud_layout.glsl"
layout(binding = CLOUD_OVERLAY_UNIT) uniform sampler2D uOverlay;

// d: this pixel's depth, t: the texel's ray depth (reverse-Z: larger is nearer, 0 = background).
float depthWeight(float d, float t) {
  float rel = abs(d - t) / max(max(d, t), 1e-7); // reverse-Z depth ~ 1/distance: relative distance
  if (rel < 0.1) return 1.0 / (1e-3 + rel);
  return t > d ? 1e-3 : 0.0;
}

// p: the full-resolution pixel, size: the full resolution, d: p's depth. The overlay stride is
// cSteps.z (1 = same resolution, 2 = half, 4 = quarter; 0, the no-cloud block, reads as 1).
vec4 cloudOverlayAt(ivec2 p, ivec2 size, float d) {
  if (cSteps.z <= 1) return texelFetch(uOverlay, min(p, textureSize(uOverlay, 0) - 1), 0);
  ivec2 osize = textureSize(uOverlay, 0);
  ivec2 base = p / cSteps.z;
  vec2 f = vec2(p - base * cSteps.z) / float(cSteps.z);
  vec4 cloud = vec4(0.0);
  float wsum = 0.0;
  for (int i = 0; i < 4; ++i) {
    ivec2 o = ivec2(i & 1, i >> 1);
    ivec2 t = min(base + o, osize - 1);
    float bil = (o.x == 1 ? f.x : 1.0 - f.x) * (o.y == 1 ? f.y : 1.0 - f.y);
    if (bil <= 0.0) continue;
    float w = bil * depthWeight(d, texelFetch(uDepth, min(t * cSteps.z, size - 1), 0).r);
    cloud += w * texelFetch(uOverlay, t, 0);
    wsum += w;
  }
  return cloud / max(wsum, 1e-12);
}
#endif
