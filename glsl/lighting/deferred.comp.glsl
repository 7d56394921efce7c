#version 450 core
// Deferred lighting pass: every geometry pixel of the HDR target gets lighting/deferred_shade.glsl's
// radiance. Sky pixels (depth == 0) are left as the sky pass wrote them, or get uSkyColor. With
// TILE_LIST one workgroup per tile of TileClassify's geometry list (tiles/tile_list.glsl; mixed tiles
// keep the per-pixel test; uWriteSky is then 0), else one per tile of the image.
#include "lib/compute.glsl"
#include "lighting/deferred_shade.glsl"
#include "tiles/tile_list.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform writeonly image2D uHdr;

void main() {
  TILE_TEXEL(p, size, uHdr);
  float depth = texelFetch(uDepth, p, 0).r;
  if (depth <= 0.0) { // reverse-Z: cleared to 0 = nothing drawn
    if (uWriteSky != 0) imageStore(uHdr, p, vec4(uSkyColor, 1.0));
    return;
  }
  imageStore(uHdr, p, vec4(shadeDeferred(p, depth), 1.0));
}
