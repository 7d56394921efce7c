// BrushGizmoPass: the translucent brush gizmo blended into the HDR after lighting, tested against the
// scene depth; never in the G-buffer. Its colour says the brush kind (brushGizmoColor), a stamp shows
// its cube or cylinder, and the flatten brush shows its plane as a disc inside the sphere. Compute, not
// raster: the sphere can cover most of the screen, and fragment shaders are slow on the NVIDIA target.
#pragma once
#include "gl/bindings.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "passes/pass_params.h"
#include "passes/render_data.h"
#include "render_graph/render_graph.h"

namespace terranaut::passes {

// Linear HDR colour per kind: sculpt green add / red carve, smooth blue, flatten amber (plane white),
// stamp violet add / pink carve.
glm::vec3 brushGizmoColor(const BrushInputs& brush);
inline constexpr glm::vec3 kFlattenPlaneColor{0.95f, 0.95f, 1.0f};

// Pixels [min, max) of a size.x x size.y target that the brush's shape can cover under viewProj (the
// frame's jittered world -> clip): its bounding sphere's box projected, one pixel of margin; the whole
// target when a corner is behind the camera; empty (min == max) when it is off-screen. The pass
// dispatches over this rectangle only: on llvmpipe the full-screen dispatch cost 3.7 ms at 448x252.
struct PixelRect {
  glm::ivec2 min{0}, max{0};
};
PixelRect brushGizmoRect(const BrushInputs& brush, const glm::mat4& viewProj, glm::ivec2 size);

// The gizmo's parameter block for a size.x x size.y target: shape, colour, plane and the screen
// rectangle (brushGizmoRect). The gizmo pass and the merged shading pass (shading_pass.h) bind it.
BrushGizmoParams brushGizmoParams(const BrushInputs& brush, const glm::mat4& viewProj, glm::ivec2 size);

class BrushGizmoPass {
public:
  explicit BrushGizmoPass(const gl::ShaderLoader& loader);
  // Blends the gizmo into hdr (read-modify-write), depth-tested against depth, over
  // brushGizmoRect(brush, viewProj, hdr size).
  rg::TextureHandle add(rg::RenderGraph& graph, rg::TextureHandle hdr, rg::TextureHandle depth,
                        const BrushInputs& brush, const glm::mat4& viewProj);

private:
  gl::Program program_; // compute: analytic ray hit per pixel (see glsl/gizmo/brush.comp.glsl)
  gl::UniformBlock<BrushGizmoParams> params_{"gizmo.params"};
};

} // namespace terranaut::passes
