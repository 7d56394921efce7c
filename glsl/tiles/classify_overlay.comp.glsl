#version 450 core
// Clouds.tiles (src/passes/tile_classify.h: OverlayTileClassifyPass): one invocation per 8x8 tile of
// the render target appends the tile to the cloud list when any overlay texel that the composite's
// depth-aware upsample (clouds/overlay_sample.glsl) can read for the tile's pixels is not exactly
// zero. Every other tile's pixels get cloud == 0 whatever their depth (a weighted sum of zero texels),
// which clouds/composite.comp.glsl leaves untouched, so the composite dispatched over this list writes
// the same image. Footprint at stride s > 1: pixel p reads texels p / s and p / s + 1 (the +1 only
// with a bilinear weight > 0, i.e. p not a multiple of s; taken always here for the tile's last
// pixel, which is exact at s = 2 and 4), clamped to the overlay; at s <= 1, texel p clamped.
#include "clouds/cloud_layout.glsl"
#include "lib/slots.glsl"
#include "tiles/tile_list.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = CLOUD_OVERLAY_UNIT) uniform sampler2D uOverlay;
uniform ivec2 uSize; // the render target (the composite's image) in pixels

layout(std430, binding = TILE_CLOUD_BUFFER) buffer CloudTiles {
  uvec4 command;
  uint tiles[];
} uCloud;

void main() {
  ivec2 t = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(t * TILE_SIZE, uSize))) return;
  ivec2 first = t * TILE_SIZE, last = min(first + TILE_SIZE, uSize) - 1;
  ivec2 omax = textureSize(uOverlay, 0) - 1;
  int s = max(cSteps.z, 1);
  ivec2 lo = min(first / s, omax), hi = min(last / s + (s > 1 ? 1 : 0), omax);
  bool cloud = false;
  for (int y = lo.y; y <= hi.y; ++y)
    for (int x = lo.x; x <= hi.x; ++x)
      cloud = cloud || any(notEqual(texelFetch(uOverlay, ivec2(x, y), 0), vec4(0.0))); // NaN counts
  if (cloud) uCloud.tiles[atomicAdd(uCloud.command.x, 1u)] = packTile(t);
}
