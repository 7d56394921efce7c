#version 450 core
// Blends the cloud overlay over the HDR: hdr = hdr * (1 - a) + rgb (premultiplied), the overlay
// upsampled depth-aware (clouds/overlay_sample.glsl). With TILE_LIST (the tiled frame) it runs over
// Clouds.tiles' list only (tiles/classify_overlay.comp.glsl): the other tiles read zero cloud.
#include "lib/compute.glsl"
#include "lib/gbuffer.glsl"
#include "lib/slots.glsl"
#include "clouds/overlay_sample.glsl"
#include "tiles/tile_list.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform image2D uHdr;

void main() {
  TILE_TEXEL(p, size, uHdr);
  vec4 cloud = cloudOverlayAt(p, size, texelFetch(uDepth, p, 0).r);
  if (cloud.a <= 0.0 && all(equal(cloud.rgb, vec3(0.0)))) return;
  vec4 c = imageLoad(uHdr, p);
  imageStore(uHdr, p, vec4(c.rgb * (1.0 - cloud.a) + cloud.rgb, c.a));
}
