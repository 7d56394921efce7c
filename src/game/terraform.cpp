// Terraform brush: aim raycast, radius limits and the timed add/carve edit (spec §5).
#include "game/terraform.h"

#include <algorithm>

namespace terranaut::game {

void Brush::setRadius(float r) { radius_ = std::clamp(r, kBrushMinRadius, kBrushMaxRadius); }

BrushHit Brush::update(planet::PlanetDensity& density, glm::vec3 rayOrigin, glm::vec3 rayDir, bool add, bool carve,
                       float dt) {
  if (add) {
    mode_ = BrushMode::Add;
  } else if (carve) {
    mode_ = BrushMode::Carve;
  }
  hit_ = BrushHit{};
  hit_.radius = radius_;
  hit_.mode = mode_;
  auto hit = density.raycast(rayOrigin, glm::normalize(rayDir), kBrushMaxDistance);
  if (!hit) return hit_;
  hit_.position = hit->position;
  hit_.normal = hit->normal;
  hit_.distance = hit->distance;
  hit_.valid = true;
  if (add || carve) {
    // Positive strength adds material (density goes down), negative carves.
    float strength = (add ? 1.0f : -1.0f) * kBrushRate * dt;
    hit_.edited = density.edit(hit->position, radius_, strength);
    if (hit_.edited) ++edits_;
  }
  return hit_;
}

} // namespace terranaut::game
