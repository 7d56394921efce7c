// Terraform brush (spec §5): the crosshair ray is cast into the CPU density each frame; a held
// button adds (left) or carves (right) a sphere at the hit. The renderer draws the reported gizmo.
#pragma once

#include "planet/planet_density.h"

#include <glm/glm.hpp>

namespace terranaut::game {

inline constexpr float kBrushMinRadius = 1.0f;
inline constexpr float kBrushMaxRadius = 8.0f;
inline constexpr float kBrushDefaultRadius = 3.0f;
inline constexpr float kBrushRadiusStep = 0.5f;
// Density units per second at the brush centre. The hit follows the growing surface, so edits feed
// back along the aim ray: 10 raises a radius-3 bump ~2.3 units (aim hit ~4.7 units closer) per 1 s
// click on the radius-20 sphere; 40 would shoot a 10-unit spike at the camera in that second.
inline constexpr float kBrushRate = 10.0f;
inline constexpr float kBrushMaxDistance = 60.0f;

enum class BrushMode { Add, Carve };

// What the gizmo pass needs: a translucent sphere at position, green for Add, red for Carve.
struct BrushHit {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  float distance = 0.0f; // along the aim ray
  float radius = kBrushDefaultRadius;
  BrushMode mode = BrushMode::Add;
  bool valid = false;  // the aim ray hit terrain within kBrushMaxDistance
  bool edited = false; // an edit was applied this frame
};

class Brush {
public:
  void grow() { setRadius(radius_ + kBrushRadiusStep); }
  void shrink() { setRadius(radius_ - kBrushRadiusStep); }
  void setRadius(float r);
  float radius() const { return radius_; }
  BrushMode mode() const { return mode_; }

  // Casts the aim ray; with add or carve held edits density at the hit by +-kBrushRate*dt. If both
  // are held, add wins. The mode sticks to the last button used so the gizmo colour stays meaningful.
  BrushHit update(planet::PlanetDensity& density, glm::vec3 rayOrigin, glm::vec3 rayDir, bool add, bool carve,
                  float dt);
  const BrushHit& lastHit() const { return hit_; }
  int editCount() const { return edits_; }

private:
  float radius_ = kBrushDefaultRadius;
  BrushMode mode_ = BrushMode::Add;
  BrushHit hit_;
  int edits_ = 0;
};

} // namespace terranaut::game
