// Tile lists (src/passes/tile_classify.h): the 8x8 tiles of the render target that hold a sky pixel
// (reverse-Z depth == 0) or a geometry pixel, each as a DispatchIndirectCommand {n, 1, 1} followed by
// n packed tile coordinates (x | y << 16). tiles/classify.comp.glsl writes both; the sky and the
// deferred lighting read theirs at TILE_LIST_BUFFER and dispatch one 8x8 workgroup per listed tile.
// C++ mirror: passes::TileListHeader.
#ifndef TILES_TILE_LIST_GLSL
#define TILES_TILE_LIST_GLSL
#include "lib/slots.glsl"

#define TILE_SIZE 8 // = the 8x8 local size of the kernels that read the lists

uint packTile(ivec2 t) { return uint(t.x) | (uint(t.y) << 16); }
ivec2 unpackTile(uint t) { return ivec2(int(t & 0xffffu), int(t >> 16)); }

#ifdef TILE_LIST
layout(std430, binding = TILE_LIST_BUFFER) readonly buffer TileList {
  uvec4 command; // num_groups_x, 1, 1, unused
  uint tiles[];
} uTileList;
#endif

// TILE_TEXEL: COMPUTE_TEXEL (lib/compute.glsl) for a kernel dispatched over a tile list (TILE_LIST
// defined: workgroup i shades the tile uTileList.tiles[i]) or over the whole image (not defined).
// Declares `p` and `size` and returns from main() outside the image (partial tiles at the edges).
#ifdef TILE_LIST
#define TILE_TEXEL(p, size, image)                                                                      \
  ivec2 p = unpackTile(uTileList.tiles[gl_WorkGroupID.x]) * TILE_SIZE + ivec2(gl_LocalInvocationID.xy); \
  ivec2 size = imageSize(image);                                                                      \
  if (any(greaterThanEqual(p, size))) return
#else
#define TILE_TEXEL(p, size, image) COMPUTE_TEXEL(p, size, image)
#endif
#endif
