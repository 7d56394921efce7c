#version 450 core
// The low preset's merged shading pass: one full-screen dispatch writes every HDR pixel. Sky where the
// depth is far (sky/sky_pixel.glsl), deferred lighting hazed by the froxel aerial LUT elsewhere
// (lighting/deferred_shade.glsl); that radiance is also stored to uLit, the image the exposure meters
// (as the separate passes' hdr before gizmo and clouds). Then the brush gizmo inside its screen
// rectangle (gizmo/brush_gizmo.glsl) and the quarter-resolution cloud overlay, which Clouds.march wrote
// before this pass from depth and the LUTs alone (clouds/overlay_sample.glsl): the order and the
// arithmetic of Sky, DeferredLighting, BrushGizmo and Clouds.composite, without three hdr round trips.
#ifndef AERIAL_LUT
#define AERIAL_LUT // the merged pass exists only with the froxel aerial perspective
#endif
#define ATMOSPHERE_LUTS_ABOVE_GBUFFER
#include "lib/compute.glsl"
#include "lib/slots.glsl"
#include "lighting/deferred_shade.glsl"
#include "sky/sky_pixel.glsl"
#include "gizmo/brush_gizmo.glsl"
#include "clouds/overlay_sample.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform writeonly image2D uHdr;
layout(binding = SHADING_LIT_IMAGE, rgba16f) uniform writeonly image2D uLit;

void main() {
  COMPUTE_TEXEL(p, size, uHdr);
  float depth = texelFetch(uDepth, p, 0).r;
  // An if, not ?: -- the conditional operator evaluated both calls for every pixel here (llvmpipe:
  // 23 ms instead of 14 at 448x252).
  vec3 c;
  if (depth <= 0.0) // reverse-Z: 0 = no geometry
    c = skyRadianceAt(p, size);
  else
    c = shadeDeferred(p, depth);
  imageStore(uLit, p, vec4(c, 1.0));
  if (inBrushGizmoRect(p)) {
    bool touched;
    c = brushGizmoBlend(p, size, depth, c, touched);
  }
  vec4 cloud = cloudOverlayAt(p, size, depth);
  imageStore(uHdr, p, vec4(c * (1.0 - cloud.a) + cloud.rgb, 1.0));
}
