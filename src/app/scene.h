// Scene: what the app loop drives. step() advances the fixed-timestep simulation, render() draws
// one frame into an RGBA8 output texture (sRGB-encoded) that the loop presents or reads back.
#pragma once

#include "platform/input_state.h"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <string>

namespace terranaut::render_graph {
class PassStatsTable;
}

namespace terranaut::app {

// What the app loop shows over the scene (session_tools.cpp): REC while recording, a short message.
struct AppStatus {
  bool recording = false;
  std::string message; // empty: none
};

class Scene {
public:
  virtual ~Scene() = default;
  virtual void step(const platform::InputState& input, double dt) = 0;
  virtual void render(glm::ivec2 size) = 0;
  virtual unsigned outputTexture() const = 0; // GLuint of an RGBA8 texture of the last render size
  virtual void dumpState(nlohmann::json& j) const { (void)j; }
  virtual void traceFrame(nlohmann::json& j) const { dumpState(j); }
  virtual bool wantsCursorCaptured() const { return true; }
  virtual void onFramebufferResize(glm::ivec2) {}
  // Draws the HUD onto the output texture (after render, before present/read-back). frameMs is the
  // wall time of the frame in a window, 0 headless (the HUD then shows no fps: images stay deterministic).
  virtual void drawHud(double frameMs) { (void)frameMs; }
  // Writes the run's extra outputs (--export-mesh, --export-density, --dump-graph); false + message.
  virtual bool writeExports(std::string& error) {
    (void)error;
    return true;
  }
  // --bench: JSON lines (per measured item, then the per-pass frame report as one object).
  virtual std::string benchReport(long frames) {
    (void)frames;
    return "{}\n";
  }
  // Recordings and --timedemo (session_tools.h): the simulation's state hash (16 hex digits, empty
  // for scenes without one), the render graph's pass timings, the REC / message line.
  virtual std::string stateHash() const { return {}; }
  virtual const render_graph::PassStatsTable* passStats() const { return nullptr; }
  virtual void setAppStatus(const AppStatus& status) { (void)status; }
};

} // namespace terranaut::app
