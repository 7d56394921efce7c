// Maps the game's brush state (game/terraform.h) onto the renderer's gizmo inputs (passes/frame_inputs.h):
// the kind's look, the stamp's shape in the frame planet::stamp uses, and the flatten plane.
#pragma once

#include "game/terraform.h"
#include "passes/frame_inputs.h"

namespace terranaut::app {

// aimForward: the aim ray's direction (the stamp's forward hint, as game::Brush passes it).
passes::BrushInputs brushGizmoInputs(const game::BrushHit& hit, glm::vec3 aimForward);

} // namespace terranaut::app
