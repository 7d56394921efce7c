#version 450 core
// Sky pass: background pixels (reverse-Z depth == 0) get the sky's radiance (sky/sky_pixel.glsl).
// Geometry pixels are left untouched. With TILE_LIST one workgroup per tile of TileClassify's sky list
// (tiles/tile_list.glsl; mixed tiles keep the per-pixel test), else one per tile of the image.
#include "lib/compute.glsl"
#include "lib/gbuffer.glsl"
#include "lib/slots.glsl"
#include "sky/sky_pixel.glsl"
#include "tiles/tile_list.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform image2D uHdr;

void main() {
  TILE_TEXEL(p, size, uHdr);
  if (texelFetch(uDepth, p, 0).r != 0.0) return;
  imageStore(uHdr, p, vec4(skyRadianceAt(p, size), 1.0));
}
