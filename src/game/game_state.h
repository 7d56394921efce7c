// Simulation: the engine-free game state (density, controller, camera, sun + IBL gate, brush) advanced
// by fixed steps from an InputState, plus the --dump-state / --trace JSON fields it owns (issue 6).
// Single-threaded; the renderer reads it between steps. Deterministic: same options + inputs, same bytes.
#pragma once

#include "game/orbit_camera.h"
#include "game/planet_controller.h"
#include "game/sun.h"
#include "game/terraform.h"
#include "planet/density_undo.h"
#include "planet/planet_density.h"
#include "platform/input_state.h"

#include <nlohmann/json.hpp>

#include <cstdint>

namespace terranaut::game {

inline constexpr float kFixedExposure = 1.5f;

enum class ExposureMode { Auto, Fixed };

// Spawn framing (issue 16): the camera pitches tried at the spawn, lowest first (more horizon; the
// default 0.5 put the crosshair ~3 units ahead, inside the radius-3 gizmo's reach of the figure), and
// what the aim hit must satisfy: ahead of the astronaut, the brush sphere at least kSpawnGizmoMargin
// clear of its capsule, and no farther than kSpawnAimMaxDistance from its feet.
inline constexpr float kSpawnPitches[] = {0.3f, 0.38f, 0.24f, 0.46f, 0.56f, 0.66f, 0.76f};
inline constexpr float kSpawnGizmoMargin = 0.5f;
inline constexpr float kSpawnAimMaxDistance = 14.0f;
bool spawnAimClear(glm::vec3 hit, const ControllerState& s, float brushRadius);

struct SimOptions {
  int grid = 64; // density samples per axis
  std::uint64_t seed = 1;
  bool noExposure = false; // --noexp: start with the tonemap locked at kFixedExposure
  // Mouse look and brush buttons normally apply only while the cursor is captured (the capturing
  // click must not sculpt); a headless script drives them regardless.
  bool scriptDriven = false;
  std::size_t undoBudget = planet::kDefaultUndoBudget; // bytes of compressed stroke history
};

// Everything a save restores besides the density itself (see game/save_game.h).
struct RestoredState {
  std::uint64_t seed = 0;
  glm::vec3 position{0.0f};
  glm::vec3 heading{0.0f, 1.0f, 0.0f};
  glm::vec3 cameraReference{0.0f, 1.0f, 0.0f};
  float cameraYaw = 0.0f, cameraPitch = 0.0f, cameraDistance = 0.0f;
  BrushKind brushKind = BrushKind::Sculpt;
  planet::StampShape stampShape = planet::StampShape::Cube;
  float brushRadius = kBrushDefaultRadius;
};

class Simulation {
public:
  explicit Simulation(const SimOptions& options);                         // generates the planet
  Simulation(const SimOptions& options, planet::PlanetDensity&& density); // takes a prepared field

  // One fixed step; pass kFixedDt (the app accumulates wall time into whole steps).
  void step(const platform::InputState& input, float dt = kFixedDt);
  void regenerate(); // seed + 1, regenerate the field, respawn; clears the undo history
  void respawn();
  // Replaces the field, seed, astronaut, camera and brush (a loaded save). data must hold grid^3 samples;
  // reference is the seed's generated field (kept for the next save's XOR encoding; may be empty).
  // Clears the undo history.
  void restore(std::vector<float>&& data, std::vector<float>&& reference, const RestoredState& state);
  bool undo();
  bool redo();

  planet::PlanetDensity& density() { return density_; }
  const planet::PlanetDensity& density() const { return density_; }
  const PlanetController& controller() const { return controller_; }
  PlanetController& controller() { return controller_; }
  const OrbitCamera& camera() const { return camera_; }
  OrbitCamera& camera() { return camera_; }
  const Brush& brush() const { return brush_; }
  const planet::DensityUndo& undoHistory() const { return undo_; }
  // The generated field of seed() before any edit (empty when built from a prepared field).
  const std::vector<float>& pristine() const { return pristine_; }
  // Counts every change of the field (edit frames, undo, redo, regenerate, restore): autosave compares it.
  std::uint64_t changeCount() const { return changes_; }
  const BrushHit& brushHit() const { return brushHit_; }
  const IblBakeGate& bakeGate() const { return bakeGate_; }
  bool bakeThisFrame() const { return bakeThisFrame_; }
  glm::vec3 towardSunDir() const { return towardSun_; }
  glm::vec3 sunDirection() const { return -towardSun_; } // light-travel direction
  ExposureMode exposureMode() const { return exposure_; }
  std::uint64_t seed() const { return seed_; }
  std::uint64_t frame() const { return frame_; }
  std::uint64_t regenerations() const { return regenerations_; }

private:
  void refreshSun();

  SimOptions options_;
  std::uint64_t seed_;
  planet::PlanetDensity density_;
  PlanetController controller_;
  OrbitCamera camera_;
  Brush brush_;
  BrushHit brushHit_;
  planet::DensityUndo undo_;
  std::vector<float> pristine_;
  std::uint64_t changes_ = 0;
  IblBakeGate bakeGate_;
  glm::vec3 towardSun_{0.0f, 1.0f, 0.0f};
  bool bakeThisFrame_ = false;
  ExposureMode exposure_ = ExposureMode::Auto;
  std::uint64_t frame_ = 0;
  std::uint64_t regenerations_ = 0;
};

// HUD position: latitude from world +Y (north pole), longitude around Y from +Z toward +X, degrees.
glm::vec2 latitudeLongitudeDegrees(glm::vec3 up);

// Writes the game's dump-state fields into out (the renderer adds march and triangle counts).
void writeDumpState(const Simulation& sim, nlohmann::json& out);

} // namespace terranaut::game
