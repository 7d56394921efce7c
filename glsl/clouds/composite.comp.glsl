#version 450 core
// Blends the cloud overlay over the HDR: hdr = hdr * (1 - a) + rgb (premultiplied). With a
// half- or quarter-resolution overlay, each full pixel takes its four nearest overlay texels, bilinear weights
// scaled by how well each texel's ray depth (the full pixel it was marched at) matches this pixel's
// depth. A texel whose ray stopped farther than this pixel may hold cloud in front of nothing here,
// so it gets no weight: clouds never bleed over near geometry. A nearer one stopped early (less
// cloud, never wrong cloud) and is the fallback when nothing matches.
#include "lib/compute.glsl"
#include "lib/gbuffer.glsl"
#include "lib/slots.glsl"
#include "clouds/cloud_layout.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform image2D uHdr;
layout(binding = CLOUD_OVERLAY_UNIT) uniform sampler2D uOverlay;

// d: this pixel's depth, t: the texel's ray depth (reverse-Z: larger is nearer, 0 = background).
float depthWeight(float d, float t) {
  float rel = abs(d - t) / max(max(d, t), 1e-7); // reverse-Z depth ~ 1/distance: relative distance
  if (rel < 0.1) return 1.0 / (1e-3 + rel);
  return t > d ? 1e-3 : 0.0;
}

void main() {
  COMPUTE_TEXEL(p, size, uHdr);
  vec4 cloud;
  if (cSteps.z == 1) { // overlay stride: 1 = same resolution, 2 = half, 4 = quarter
    cloud = texelFetch(uOverlay, p, 0);
  } else {
    ivec2 osize = textureSize(uOverlay, 0);
    float d = texelFetch(uDepth, p, 0).r;
    ivec2 base = p / cSteps.z;
    vec2 f = vec2(p - base * cSteps.z) / float(cSteps.z);
    cloud = vec4(0.0);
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
    cloud /= max(wsum, 1e-12);
  }
  if (cloud.a <= 0.0 && all(equal(cloud.rgb, vec3(0.0)))) return;
  vec4 c = imageLoad(uHdr, p);
  imageStore(uHdr, p, vec4(c.rgb * (1.0 - cloud.a) + cloud.rgb, c.a));
}
