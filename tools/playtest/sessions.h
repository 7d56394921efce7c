// Playtest sessions: scripted input generators over the engine-free Simulation, and the per-frame
// measures the playtest summary is built from (issue 16). A session only produces InputState from the
// simulation it reads, so the same session drives a bare Simulation (metrics) or the GameScene (sheet).
#pragma once

#include "game/game_state.h"
#include "platform/input_state.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace terranaut::playtest {

struct Session {
  std::string name;
  int frames = 0;
  // Input for frame f (0-based) given the state before that step.
  platform::InputState (*input)(int f, const game::Simulation& sim) = nullptr;
};

// spawn, walk, run, walls, trench, poles, slope_jump, zoom. quick = shorter sessions (CI).
std::vector<Session> sessions(bool quick);

struct FrameSample {
  bool moveHeld = false;
  float tangentSpeed = 0.0f; // u/s actually moved along the surface this step
  bool aimHit = false;
  float headDistance = 0.0f; // camera to the helmet (foot + up * kLookHeight, not the smoothed pivot)
  float coverage = 0.0f;     // screen fraction the drawn astronaut covers (capsule proxy x (1 - fade))
  bool cameraInTerrain = false;
  float latitude = 0.0f;
};

// Measures one step: call after sim.step(input). prevFoot = foot position before the step.
FrameSample measure(const game::Simulation& sim, const platform::InputState& input, glm::vec3 prevFoot,
                    bool useFade);

// The brush gizmo at the aim hit against the astronaut (issue 16): "gizmo_clearance" = gap between the
// brush sphere and the capsule proxy (negative = they overlap; -1e3 when the aim hits nothing) and
// "aim_from_feet" = hit distance from the feet.
nlohmann::json spawnGizmoFigures(const game::Simulation& sim);

struct SessionStats {
  double stuckSeconds = 0.0;  // move key held, tangent speed < 10% of walk speed
  double movingSeconds = 0.0; // move key held
  int frames = 0, aimHits = 0, coverageFramesOver30 = 0, cameraInTerrainFrames = 0;
  float minHeadDistance = 1e9f, maxCoverage = 0.0f, maxLatitude = -90.0f, minLatitude = 90.0f;
  void add(const FrameSample& s);
  nlohmann::json json() const;
};

} // namespace terranaut::playtest
