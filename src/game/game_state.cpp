// Simulation step: maps the controls onto controller, camera, brush, sun gate and exposure state.
#include "game/game_state.h"

#include "game/framing.h"

#include <GLFW/glfw3.h>

#include <cmath>
#include <utility>

namespace terranaut::game {

namespace {

nlohmann::json vec3Json(glm::vec3 v) {
  return nlohmann::json::array({v.x, v.y, v.z});
}

// Spawn facing away from the sun's azimuth reference (world X), so the first view is lit from behind.
const glm::vec3 kSpawnHeadingHint{-1.0f, 0.0f, 0.0f};
// ...turned this far left (rad) of it, so the sun comes from behind the right shoulder and the
// astronaut's shadow falls ahead and to the left, in view beside the feet (issue 16).
constexpr float kSpawnSunSide = -0.7f;

} // namespace

Simulation::Simulation(const SimOptions& options)
    : options_(options), seed_(options.seed), density_(options.grid), undo_(options.undoBudget) {
  density_.generate(seed_);
  pristine_ = density_.data();
  exposure_ = options.noExposure ? ExposureMode::Fixed : ExposureMode::Auto;
  respawn();
}

Simulation::Simulation(const SimOptions& options, planet::PlanetDensity&& density)
    : options_(options), seed_(options.seed), density_(std::move(density)), undo_(options.undoBudget) {
  exposure_ = options.noExposure ? ExposureMode::Fixed : ExposureMode::Auto;
  respawn();
}

void Simulation::respawn() {
  SpawnPoint spawn = findSpawn(density_);
  // The first facing and pitch whose crosshair meets open ground ahead, the brush gizmo clear of the
  // astronaut (issue 16: the first click must sculpt, and the default radius-3 gizmo used to enclose
  // the figure at pitch 0.5). Facings: the default, then turns of 45 degrees to either side; pitches
  // low first (more horizon). Failing that, the first facing whose crosshair meets any ground.
  const glm::vec3 up = glm::normalize(spawn.up);
  auto place = [&](int k, float pitch) {
    const float turn =
        kSpawnSunSide + (k % 2 == 1 ? 1.0f : -1.0f) * static_cast<float>((k + 1) / 2) * 0.785398163f;
    controller_.placeAt(density_, spawn.up,
                        rotateAbout(transportTangent(kSpawnHeadingHint, up, {0, 1, 0}), up, turn));
    const ControllerState& s = controller_.state();
    camera_.reset(s.up, s.heading);
    camera_.setYawPitch(0.0f, pitch);
    camera_.update(density_, s.position, s.up, 0.0f);
    return density_.raycast(camera_.position(), camera_.forward(), kBrushMaxDistance);
  };
  for (int k = 0; k < 8; ++k)
    for (float pitch : kSpawnPitches)
      if (auto hit = place(k, pitch);
          hit && spawnAimClear(hit->position, controller_.state(), brush_.radius())) {
        refreshSun();
        return;
      }
  for (int k = 0; k < 8; ++k)
    if (place(k, kCamDefaultPitch)) {
      refreshSun();
      return;
    }
  place(0, kCamDefaultPitch); // nowhere: keep the default facing
  refreshSun();
}

bool spawnAimClear(glm::vec3 hit, const ControllerState& s, float brushRadius) {
  const glm::vec3 toHit = hit - s.position;
  const float ahead = glm::dot(toHit, s.heading);
  return distanceToProxy(hit, astronautProxy(s.position, s.up)) >= brushRadius + kSpawnGizmoMargin &&
         ahead > 0.0f && glm::length(toHit) <= kSpawnAimMaxDistance;
}

void Simulation::regenerate() {
  ++seed_;
  ++regenerations_;
  density_.generate(seed_);
  pristine_ = density_.data();
  undo_.clear();
  ++changes_;
  respawn();
}

void Simulation::restore(std::vector<float>&& data, std::vector<float>&& reference, const RestoredState& st) {
  density_.mutableData() = std::move(data);
  density_.markAllDirty();
  pristine_ = std::move(reference);
  seed_ = st.seed;
  undo_.clear();
  ++changes_;
  ControllerState cs;
  cs.position = st.position;
  cs.up = glm::normalize(st.position);
  cs.heading = transportTangent(st.heading, cs.up, glm::vec3(0.0f, 1.0f, 0.0f));
  controller_.setState(cs);
  camera_.reset(cs.up, st.cameraReference);
  camera_.setYawPitch(st.cameraYaw, st.cameraPitch);
  camera_.setDistance(st.cameraDistance);
  camera_.update(density_, cs.position, cs.up, 0.0f);
  brush_.setKindAndShape(st.brushKind, st.stampShape);
  brush_.setRadius(st.brushRadius);
  refreshSun();
}

bool Simulation::undo() {
  if (!undo_.undo(density_))
    return false;
  ++changes_;
  return true;
}

bool Simulation::redo() {
  if (!undo_.redo(density_))
    return false;
  ++changes_;
  return true;
}

void Simulation::refreshSun() {
  towardSun_ = towardSun(controller_.state().up);
}

void Simulation::step(const platform::InputState& in, float dt) {
  ++frame_;
  if (in.pressed(GLFW_KEY_E))
    exposure_ = exposure_ == ExposureMode::Auto ? ExposureMode::Fixed : ExposureMode::Auto;
  if (in.pressed(GLFW_KEY_R))
    regenerate();
  if (in.pressed(GLFW_KEY_LEFT_BRACKET))
    brush_.shrink();
  if (in.pressed(GLFW_KEY_RIGHT_BRACKET))
    brush_.grow();
  constexpr BrushKind kKeyKinds[] = {BrushKind::Sculpt, BrushKind::Smooth, BrushKind::Flatten,
                                     BrushKind::Stamp};
  for (int k = 0; k < 4; ++k)
    if (in.pressed(GLFW_KEY_1 + k))
      brush_.select(kKeyKinds[k]);
  // Ctrl+Z undoes, Ctrl+Shift+Z and Ctrl+Y redo (one stroke each).
  const bool ctrl = in.down(GLFW_KEY_LEFT_CONTROL) || in.down(GLFW_KEY_RIGHT_CONTROL);
  const bool shift = in.down(GLFW_KEY_LEFT_SHIFT) || in.down(GLFW_KEY_RIGHT_SHIFT);
  if (ctrl && in.pressed(GLFW_KEY_Z))
    shift ? redo() : undo();
  if (ctrl && in.pressed(GLFW_KEY_Y))
    redo();

  const bool live = in.cursorCaptured || options_.scriptDriven;
  if (live)
    camera_.look(in.mouseDelta);
  if (in.wheel != 0.0f)
    camera_.zoom(in.wheel);

  MoveInput move;
  move.forward = (in.down(GLFW_KEY_W) ? 1.0f : 0.0f) - (in.down(GLFW_KEY_S) ? 1.0f : 0.0f);
  move.strafe = (in.down(GLFW_KEY_D) ? 1.0f : 0.0f) - (in.down(GLFW_KEY_A) ? 1.0f : 0.0f);
  move.run = in.down(GLFW_KEY_LEFT_SHIFT) || in.down(GLFW_KEY_RIGHT_SHIFT);
  move.jump = in.pressed(GLFW_KEY_SPACE);

  const glm::vec3 up = controller_.state().up;
  controller_.step(density_, move, camera_.moveForward(up), camera_.moveRight(up), dt);
  const ControllerState& s = controller_.state();
  camera_.update(density_, s.position, s.up, dt);

  const bool add = live && in.button(platform::MouseButton::Left);
  const bool carve = live && in.button(platform::MouseButton::Right);
  brushHit_ = brush_.update(density_, camera_.position(), camera_.forward(), add, carve, dt, &undo_);
  // An edit can grow terrain round the camera: resolve the arm again against the edited field (a tiny
  // dt, so the smoothing does not advance twice in one step).
  if (brushHit_.edited) {
    ++changes_;
    camera_.update(density_, s.position, s.up, 1e-4f);
  }

  refreshSun();
  bakeThisFrame_ = bakeGate_.update(towardSun_);
}

glm::vec2 latitudeLongitudeDegrees(glm::vec3 up) {
  constexpr float kDeg = 57.2957795f;
  glm::vec3 u = glm::normalize(up);
  return {std::asin(glm::clamp(u.y, -1.0f, 1.0f)) * kDeg, std::atan2(u.x, u.z) * kDeg};
}

void writeDumpState(const Simulation& sim, nlohmann::json& out) {
  const ControllerState& s = sim.controller().state();
  const Gait& g = sim.controller().gait();
  const OrbitCamera& cam = sim.camera();
  const BrushHit& hit = sim.brushHit();
  glm::vec2 latLon = latitudeLongitudeDegrees(s.up);
  out["frame"] = sim.frame();
  out["seed"] = sim.seed();
  out["astronaut"] = {
      {"position", vec3Json(s.position)},
      {"up", vec3Json(s.up)},
      {"heading", vec3Json(s.heading)},
      {"velocity", vec3Json(s.velocity)},
      {"grounded", s.grounded},
      {"latitude_deg", latLon.x},
      {"longitude_deg", latLon.y},
      {"gait",
       {{"grounded", g.grounded},
        {"jumping", g.jumping},
        {"ground_speed", g.groundSpeed},
        {"running", g.running}}},
  };
  out["camera"] = {
      {"position", vec3Json(cam.position())},
      {"forward", vec3Json(cam.forward())},
      {"yaw", cam.yaw()},
      {"pitch", cam.pitch()},
      {"distance", cam.distance()},
      {"actual_distance", cam.actualDistance()},
  };
  out["brush"] = {
      {"radius", sim.brush().radius()},
      {"mode", sim.brush().mode() == BrushMode::Add ? "add" : "carve"},
      {"kind", brushKindName(sim.brush().kind())},
      {"stamp_shape", stampShapeName(sim.brush().shape())},
      {"hit_valid", hit.valid},
      {"hit_position", vec3Json(hit.position)},
      {"hit_distance", hit.distance},
  };
  const planet::DensityUndo& u = sim.undoHistory();
  out["undo"] = {
      {"depth", u.undoDepth()}, {"redo_depth", u.redoDepth()},   {"bytes", u.bytes()},
      {"budget", u.budget()},   {"dropped", u.droppedStrokes()}, {"last_stroke_bytes", u.lastEntryBytes()}};
  out["sun"] = {{"direction", vec3Json(sim.sunDirection())}, {"toward_sun", vec3Json(sim.towardSunDir())}};
  out["ibl_bake_count"] = sim.bakeGate().bakeCount();
  out["exposure"] = {{"mode", sim.exposureMode() == ExposureMode::Auto ? "auto" : "fixed"},
                     {"fixed_value", kFixedExposure}};
}

} // namespace terranaut::game
