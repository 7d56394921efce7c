// brushGizmoInputs: one place that knows both the game's brush kinds and the renderer's looks.
#include "app/brush_gizmo.h"

namespace terranaut::app {

passes::BrushInputs brushGizmoInputs(const game::BrushHit& hit, glm::vec3 aimForward) {
  passes::BrushInputs b;
  b.visible = hit.valid;
  b.center = hit.position;
  b.radius = hit.radius;
  b.carve = hit.mode == game::BrushMode::Carve;
  switch (hit.kind) {
  case game::BrushKind::Sculpt:
    b.look = passes::BrushLook::Sculpt;
    break;
  case game::BrushKind::Smooth:
    b.look = passes::BrushLook::Smooth;
    break;
  case game::BrushKind::Flatten:
    b.look = passes::BrushLook::Flatten;
    break;
  case game::BrushKind::Stamp:
    b.look = passes::BrushLook::Stamp;
    b.shape = hit.shape == planet::StampShape::Cube ? passes::BrushShape::Cube : passes::BrushShape::Cylinder;
    b.shapeHalf = hit.radius * game::kStampScale; // as game::Brush::apply sizes it
    b.shapeUp = glm::length(hit.position) > 0.0f ? glm::normalize(hit.position) : glm::vec3(0.0f, 1.0f, 0.0f);
    b.shapeForward = aimForward;
    break;
  }
  b.plane = hit.kind == game::BrushKind::Flatten && hit.planeValid;
  b.planePoint = hit.planePoint;
  b.planeNormal = hit.planeNormal;
  return b;
}

} // namespace terranaut::app
