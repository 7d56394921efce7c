// BrushGizmoPass: the translucent brush gizmo blended into the HDR after lighting, tested against the
// scene depth; never in the G-buffer. Its colour says the brush kind (brushGizmoColor), a stamp shows
// its cube or cylinder, and the flatten brush shows its plane as a disc inside the sphere. Compute, not
// raster: the sphere can cover most of the screen, and fragment shaders are slow on the NVIDIA target.
#pragma once
#include "gl/objects.h"
#include "gl/program.h"
#include "passes/render_data.h"
#include "render_graph/render_graph.h"

namespace terranaut::passes {

// Linear HDR colour per kind: sculpt green add / red carve, smooth blue, flatten amber (plane white),
// stamp violet add / pink carve.
glm::vec3 brushGizmoColor(const BrushInputs& brush);
inline constexpr glm::vec3 kFlattenPlaneColor{0.95f, 0.95f, 1.0f};

class BrushGizmoPass {
public:
  explicit BrushGizmoPass(const gl::ShaderLoader& loader);
  // Blends the gizmo into hdr (read-modify-write), depth-tested against depth.
  rg::TextureHandle add(rg::RenderGraph& graph, rg::TextureHandle hdr, rg::TextureHandle depth,
                        const BrushInputs& brush);

private:
  gl::Program program_; // compute: analytic ray hit per pixel (see glsl/gizmo/brush.comp.glsl)
};

} // namespace terranaut::passes
