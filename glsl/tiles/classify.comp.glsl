#version 450 core
// TileClassify (src/passes/tile_classify.h): one invocation per 8x8 tile of the render-resolution
// depth appends the tile to the sky list when any of its pixels has depth == 0 (what the sky pass
// writes) and to the geometry list when any has depth > 0 or NaN (what the lighting writes); a mixed
// tile goes in both. The lists' DispatchIndirectCommands were reset to {0, 1, 1} by the pass, the
// atomics count them up. List order varies between runs (atomics); the kernels reading them do not care.
#include "lib/gbuffer.glsl"
#include "lib/slots.glsl"
#include "tiles/tile_list.glsl"
layout(local_size_x = 8, local_size_y = 8) in;

layout(std430, binding = TILE_SKY_BUFFER) buffer SkyTiles {
  uvec4 command;
  uint tiles[];
} uSky;
layout(std430, binding = TILE_GEOMETRY_BUFFER) buffer GeometryTiles {
  uvec4 command;
  uint tiles[];
} uGeometry;

void main() {
  ivec2 size = textureSize(uDepth, 0);
  ivec2 t = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(t * TILE_SIZE, size))) return;
  ivec2 origin = t * TILE_SIZE;
  // Edge tiles re-read their last row/column instead of reading outside the image: the same classes.
  ivec2 last = min(origin + TILE_SIZE, size) - 1;
  bool sky = false, geometry = false;
  for (int y = 0; y < TILE_SIZE; ++y)
    for (int x = 0; x < TILE_SIZE; ++x) {
      float d = texelFetch(uDepth, min(origin + ivec2(x, y), last), 0).r;
      sky = sky || d == 0.0;
      geometry = geometry || !(d <= 0.0); // deferred.comp.glsl shades every pixel not <= 0
    }
  if (sky) uSky.tiles[atomicAdd(uSky.command.x, 1u)] = packTile(t);
  if (geometry) uGeometry.tiles[atomicAdd(uGeometry.command.x, 1u)] = packTile(t);
}
