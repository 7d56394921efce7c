// Playtest sessions: what a new player does in the first minutes (walk, run, walls, a trench, the
// poles, jumps, zoom and pitch sweeps) as input functions of the frame and the simulation state.
#include "sessions.h"

#include "game/framing.h"
#include "game/orbit_camera.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>

namespace terranaut::playtest {

namespace {

using platform::InputState;
using platform::MouseButton;

constexpr float kPi = 3.14159265f;

InputState keys(std::initializer_list<int> held) {
  InputState in;
  in.cursorCaptured = true;
  for (int k : held)
    in.keysDown[static_cast<std::size_t>(k)] = true;
  return in;
}

// Mouse x pixels that turn the view by angle radians (positive = to the left, counter-clockwise).
float turnPixels(float angle) {
  return -angle / game::kMouseSensitivity;
}

InputState spawnIdle(int, const game::Simulation&) {
  return keys({});
}
InputState walk(int, const game::Simulation&) {
  return keys({GLFW_KEY_W});
}
InputState run(int, const game::Simulation&) {
  return keys({GLFW_KEY_W, GLFW_KEY_LEFT_SHIFT});
}

// Three times: look a little further ahead, raise a mound there (1.5 s of add), look back down, walk
// into it for 6 s, turn 120 degrees.
InputState walls(int f, const game::Simulation&) {
  const int phase = f % 480;
  if (phase < 90) {
    InputState in = keys({});
    in.buttonDown[static_cast<int>(MouseButton::Left)] = phase >= 1 && phase < 89;
    if (phase == 0)
      in.mouseDelta.y = -80.0f; // 0.2 rad: the crosshair moves out to ~8 units
    if (phase == 89)
      in.mouseDelta.y = 80.0f;
    return in;
  }
  if (phase < 450)
    return keys({GLFW_KEY_W});
  InputState in = keys({});
  in.mouseDelta.x = turnPixels(2.0f * kPi / 3.0f) / 30.0f;
  return in;
}

// Carve while walking for 4 s (a trench along the path), turn round, walk back through it for 8 s.
InputState trench(int f, const game::Simulation&) {
  if (f < 240) {
    InputState in = keys({GLFW_KEY_W});
    in.buttonDown[static_cast<int>(MouseButton::Right)] = true;
    return in;
  }
  if (f < 270) {
    InputState in = keys({});
    in.mouseDelta.x = turnPixels(kPi) / 30.0f;
    return in;
  }
  return keys({GLFW_KEY_W});
}

// Face north (the tangent toward world +Y) and run: over the north pole, round to the south pole.
InputState poles(int f, const game::Simulation& sim) {
  InputState in = keys({GLFW_KEY_W, GLFW_KEY_LEFT_SHIFT});
  if (f == 0) {
    const glm::vec3 up = sim.controller().state().up;
    const glm::vec3 fwd = sim.camera().moveForward(up);
    glm::vec3 north = glm::vec3(0, 1, 0) - up * up.y;
    if (glm::length(north) < 1e-4f)
      north = fwd;
    north = glm::normalize(north);
    const float angle = std::atan2(glm::dot(glm::cross(fwd, north), up), glm::dot(fwd, north));
    in.mouseDelta.x = turnPixels(angle);
  }
  return in;
}

// Walk and jump every 0.8 s; the landings hit slopes of every kind.
InputState slopeJump(int f, const game::Simulation&) {
  InputState in = keys({GLFW_KEY_W});
  if (f % 48 == 0)
    in.keysPressed[GLFW_KEY_SPACE] = true, in.keysDown[GLFW_KEY_SPACE] = true;
  return in;
}

// Walk while zooming fully in, sweeping the pitch to both limits, then zooming fully out.
InputState zoom(int f, const game::Simulation&) {
  InputState in = keys({GLFW_KEY_W});
  if (f < 120 && f % 10 == 0)
    in.wheel = 1.0f;
  if (f >= 120 && f < 180)
    in.mouseDelta.y = -8.0f; // camera down, looking up
  if (f >= 240 && f < 330)
    in.mouseDelta.y = 10.0f; // camera up, looking down
  if (f >= 360 && f < 600 && f % 10 == 0)
    in.wheel = -1.0f;
  if (f >= 600 && f < 660)
    in.mouseDelta.y = -6.0f;
  return in;
}

} // namespace

std::vector<Session> sessions(bool quick) {
  const int minute = quick ? 20 * 60 : 60 * 60;
  return {
      {"spawn", 120, spawnIdle},
      {"walk", minute, walk},
      {"run", minute, run},
      {"walls", quick ? 480 : 3 * 480, walls},
      {"trench", quick ? 600 : 750, trench},
      {"poles", quick ? 20 * 60 : 45 * 60, poles},
      {"slope_jump", quick ? 10 * 60 : 20 * 60, slopeJump},
      {"zoom", 720, zoom},
  };
}

FrameSample measure(const game::Simulation& sim, const InputState& input, glm::vec3 prevFoot, bool useFade) {
  FrameSample s;
  const auto& st = sim.controller().state();
  const auto& cam = sim.camera();
  s.moveHeld =
      input.down(GLFW_KEY_W) || input.down(GLFW_KEY_A) || input.down(GLFW_KEY_S) || input.down(GLFW_KEY_D);
  glm::vec3 d = st.position - prevFoot;
  d -= glm::dot(d, st.up) * st.up;
  s.tangentSpeed = glm::length(d) / game::kFixedDt;
  s.aimHit = sim.brushHit().valid;
  s.headDistance = glm::length(cam.position() - (st.position + st.up * game::kLookHeight)); // the real helmet
  game::ViewRays v{cam.position(), cam.forward(), cam.right(), cam.up(), game::kCamFovY, 16.0f / 9.0f};
  const float fade = useFade ? cam.astronautFade() : 0.0f;
  s.coverage = game::screenCoverage(v, game::astronautProxy(st.position, st.up)) * (1.0f - fade);
  s.cameraInTerrain = sim.density().sampleDensity(cam.position()) < 0.0f;
  s.latitude = game::latitudeLongitudeDegrees(st.up).x;
  return s;
}

nlohmann::json spawnGizmoFigures(const game::Simulation& sim) {
  const auto& st = sim.controller().state();
  const game::BrushHit& hit = sim.brushHit();
  if (!hit.valid)
    return {{"gizmo_clearance", -1e3}, {"aim_from_feet", 0.0}};
  const float gap =
      game::distanceToProxy(hit.position, game::astronautProxy(st.position, st.up)) - sim.brush().radius();
  return {{"gizmo_clearance", gap}, {"aim_from_feet", glm::length(hit.position - st.position)}};
}

void SessionStats::add(const FrameSample& s) {
  ++frames;
  if (s.moveHeld) {
    movingSeconds += game::kFixedDt;
    if (s.tangentSpeed < 0.1f * game::kWalkSpeed)
      stuckSeconds += game::kFixedDt;
  }
  if (s.aimHit)
    ++aimHits;
  if (s.coverage > 0.3f)
    ++coverageFramesOver30;
  if (s.cameraInTerrain)
    ++cameraInTerrainFrames;
  minHeadDistance = std::min(minHeadDistance, s.headDistance);
  maxCoverage = std::max(maxCoverage, s.coverage);
  maxLatitude = std::max(maxLatitude, s.latitude);
  minLatitude = std::min(minLatitude, s.latitude);
}

nlohmann::json SessionStats::json() const {
  return {{"frames", frames},
          {"stuck_s", stuckSeconds},
          {"moving_s", movingSeconds},
          {"aim_hit_fraction", frames ? static_cast<double>(aimHits) / frames : 0.0},
          {"camera_min_head_distance", minHeadDistance},
          {"coverage_frames_over_30", coverageFramesOver30},
          {"max_coverage", maxCoverage},
          {"camera_in_terrain_frames", cameraInTerrainFrames},
          {"latitude_range", {minLatitude, maxLatitude}}};
}

} // namespace terranaut::playtest
