#version 450 core
// Brush gizmo as compute (gizmo/brush_gizmo.glsl), blended into the HDR over the shape's screen
// rectangle only. (As a rasterised sphere it cost 25 ms at 1080p on the NVIDIA target, where fragment
// shaders run on 4 of 132 SMs; this pass costs a few hundredths of a millisecond.) The colour is the
// brush kind (src/passes/gizmo_pass.cpp).
#include "lib/compute.glsl"
#include "lib/gbuffer.glsl"
#include "lib/slots.glsl"
#include "gizmo/brush_gizmo.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform image2D uHdr;

void main() {
  // Not COMPUTE_TEXEL: the dispatch covers the shape's rectangle from uOrigin, not the whole image.
  ivec2 p = uOrigin + ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(uHdr);
  if (any(greaterThanEqual(p, size))) return;
  vec4 dst = imageLoad(uHdr, p);
  bool touched;
  vec3 rgb = brushGizmoBlend(p, size, texelFetch(uDepth, p, 0).r, dst.rgb, touched);
  if (touched) imageStore(uHdr, p, vec4(rgb, dst.a));
}
