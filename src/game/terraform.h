// Terraform brush (spec §5): the crosshair ray is cast into the CPU density each frame; a held button
// applies the selected brush kind at the hit. Kinds (keys 1-4): sculpt (left adds, right carves a sphere),
// smooth, flatten (toward the plane through the stroke's first hit, perpendicular to the radial up there)
// and stamp (one cube or cylinder per click; 4 again switches the shape). A stroke is one press-to-release;
// every write is first reported to the undo history (planet/density_undo.h). The renderer draws the gizmo.
#pragma once

#include "planet/brushes.h"
#include "planet/density_undo.h"
#include "planet/planet_density.h"

#include <glm/glm.hpp>

#include <string_view>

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
// Fraction per second by which smooth / flatten move a sample at the brush centre toward their target
// (neighbour mean / plane distance); about half a second of holding visibly settles the area.
inline constexpr float kSmoothRate = 6.0f;
inline constexpr float kFlattenRate = 4.0f;
// Stamp half size relative to the brush radius: the cube's faces sit inside the gizmo sphere.
inline constexpr float kStampScale = 0.6f;

enum class BrushMode { Add, Carve };
enum class BrushKind { Sculpt = 0, Smooth = 1, Flatten = 2, Stamp = 3 };

std::string_view brushKindName(BrushKind k);           // "sculpt", "smooth", "flatten", "stamp"
std::string_view stampShapeName(planet::StampShape s); // "cube", "cylinder"

// What the gizmo pass needs: a translucent sphere at position, coloured by kind (sculpt: green add, red
// carve).
struct BrushHit {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  float distance = 0.0f; // along the aim ray
  float radius = kBrushDefaultRadius;
  BrushMode mode = BrushMode::Add;
  BrushKind kind = BrushKind::Sculpt;
  planet::StampShape shape = planet::StampShape::Cube;
  bool planeValid = false; // flatten: the stroke's plane (or the one it would use) is below
  glm::vec3 planePoint{0.0f};
  glm::vec3 planeNormal{0.0f, 1.0f, 0.0f};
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
  BrushKind kind() const { return kind_; }
  planet::StampShape shape() const { return shape_; }
  // Keys 1-4. Selecting Stamp while it is selected toggles cube/cylinder.
  void select(BrushKind k);
  void setKindAndShape(BrushKind k, planet::StampShape s) { kind_ = k, shape_ = s; }

  // Casts the aim ray; with add or carve held applies the brush at the hit (dt scales the rate). If both
  // are held, add wins. The mode sticks to the last button used so the gizmo colour stays meaningful.
  // undo (optional) gets the stroke boundaries and the before-image of every write.
  BrushHit update(planet::PlanetDensity& density, glm::vec3 rayOrigin, glm::vec3 rayDir, bool add, bool carve,
                  float dt, planet::DensityUndo* undo = nullptr);
  const BrushHit& lastHit() const { return hit_; }
  int editCount() const { return edits_; }
  bool strokeActive() const { return stroke_; }

private:
  bool apply(planet::PlanetDensity& density, glm::vec3 at, glm::vec3 rayDir, bool add, float dt,
             planet::DensityUndo* undo);

  float radius_ = kBrushDefaultRadius;
  BrushMode mode_ = BrushMode::Add;
  BrushKind kind_ = BrushKind::Sculpt;
  planet::StampShape shape_ = planet::StampShape::Cube;
  BrushHit hit_;
  int edits_ = 0;
  bool stroke_ = false;   // a button has been held since the stroke began
  bool stamped_ = false;  // this stroke's stamp is placed
  bool planeSet_ = false; // this stroke's flatten plane is fixed
  glm::vec3 planePoint_{0.0f}, planeNormal_{0.0f, 1.0f, 0.0f};
};

} // namespace terranaut::game
