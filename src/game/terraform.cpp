// Terraform brush: aim raycast, radius limits, stroke tracking and the per-kind edit (spec §5).
#include "game/terraform.h"

#include <algorithm>
#include <cmath>

namespace terranaut::game {

std::string_view brushKindName(BrushKind k) {
  switch (k) {
  case BrushKind::Sculpt:
    return "sculpt";
  case BrushKind::Smooth:
    return "smooth";
  case BrushKind::Flatten:
    return "flatten";
  case BrushKind::Stamp:
    return "stamp";
  }
  return "?";
}

std::string_view stampShapeName(planet::StampShape s) {
  return s == planet::StampShape::Cube ? "cube" : "cylinder";
}

void Brush::setRadius(float r) {
  radius_ = std::clamp(r, kBrushMinRadius, kBrushMaxRadius);
}

void Brush::select(BrushKind k) {
  if (k == BrushKind::Stamp && kind_ == BrushKind::Stamp) {
    shape_ = shape_ == planet::StampShape::Cube ? planet::StampShape::Cylinder : planet::StampShape::Cube;
  }
  kind_ = k;
}

bool Brush::apply(planet::PlanetDensity& density, glm::vec3 at, glm::vec3 rayDir, bool add, float dt,
                  planet::DensityUndo* undo) {
  const float r = radius_;
  auto capture = [&](float halfExtent) {
    if (undo)
      undo->capture(density, planet::interiorBox(density, at, halfExtent));
  };
  switch (kind_) {
  case BrushKind::Sculpt:
    capture(r);
    // Positive strength adds material (density goes down), negative carves.
    return density.edit(at, r, (add ? 1.0f : -1.0f) * kBrushRate * dt);
  case BrushKind::Smooth:
    capture(r);
    return planet::smoothSphere(density, at, r, std::min(1.0f, kSmoothRate * dt));
  case BrushKind::Flatten:
    capture(r);
    return planet::flattenSphere(density, at, r, planePoint_, planeNormal_,
                                 std::min(1.0f, kFlattenRate * dt));
  case BrushKind::Stamp: {
    if (stamped_)
      return false; // one stamp per click
    stamped_ = true;
    const float half = r * kStampScale;
    capture(half * 1.7321f + density.cellSize());
    return planet::stamp(density, shape_, at, glm::normalize(at), rayDir, half, add);
  }
  }
  return false;
}

BrushHit Brush::update(planet::PlanetDensity& density, glm::vec3 rayOrigin, glm::vec3 rayDir, bool add,
                       bool carve, float dt, planet::DensityUndo* undo) {
  if (add) {
    mode_ = BrushMode::Add;
  } else if (carve) {
    mode_ = BrushMode::Carve;
  }
  const bool held = add || carve;
  if (held && !stroke_) {
    stroke_ = true;
    stamped_ = planeSet_ = false;
    if (undo)
      undo->beginStroke(density);
  } else if (held && undo && !undo->strokeOpen()) {
    undo->beginStroke(density); // an undo mid-stroke closed it: what follows is a new stroke
  } else if (!held && stroke_) {
    stroke_ = false;
    if (undo)
      undo->endStroke();
  }
  hit_ = BrushHit{};
  hit_.radius = radius_;
  hit_.mode = mode_;
  hit_.kind = kind_;
  hit_.shape = shape_;
  auto hit = density.raycast(rayOrigin, glm::normalize(rayDir), kBrushMaxDistance);
  if (hit) {
    hit_.position = hit->position;
    hit_.normal = hit->normal;
    hit_.distance = hit->distance;
    hit_.valid = true;
    // Flatten's plane: fixed at the stroke's first hit; between strokes it follows the aim as a preview.
    if (kind_ == BrushKind::Flatten && (!held || !planeSet_)) {
      planePoint_ = hit->position;
      planeNormal_ = glm::normalize(hit->position);
      planeSet_ = held;
    }
    if (held) {
      hit_.edited = apply(density, hit->position, glm::normalize(rayDir), add, dt, undo);
      if (hit_.edited)
        ++edits_;
    }
  }
  if (kind_ == BrushKind::Flatten && (hit_.valid || planeSet_)) {
    hit_.planeValid = true;
    hit_.planePoint = planePoint_;
    hit_.planeNormal = planeNormal_;
  }
  return hit_;
}

} // namespace terranaut::game
