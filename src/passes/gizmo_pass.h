// BrushGizmoPass: the translucent brush sphere (green add, red carve) blended into the HDR after
// lighting, tested against the scene depth; never in the G-buffer. Compute, not raster: the sphere
// can cover most of the screen, and fragment shaders are slow on the NVIDIA target.
#pragma once
#include "gl/objects.h"
#include "gl/program.h"
#include "passes/render_data.h"
#include "render_graph/render_graph.h"

namespace terranaut::passes {

class BrushGizmoPass {
public:
  explicit BrushGizmoPass(const gl::ShaderLoader& loader);
  // Blends the sphere into hdr (read-modify-write), depth-tested against depth.
  rg::TextureHandle add(rg::RenderGraph& graph, rg::TextureHandle hdr, rg::TextureHandle depth,
                        const BrushInputs& brush);

private:
  gl::Program program_; // compute: analytic ray-sphere per pixel (see glsl/gizmo/brush.comp.glsl)
};

} // namespace terranaut::passes
