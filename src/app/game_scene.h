// GameScene: the game itself. Owns the simulation (CPU truth), the planet's GPU mirror, the astronaut
// and the renderer (every feature on), and turns each simulation state into one FrameInputs.
#pragma once

#include "app/scene.h"
#include "app/scene_factory.h"
#include "game/game_state.h"
#include "passes/quality.h"
#include "passes/renderer.h"

#include <memory>
#include <string>

namespace terranaut::planet {
class PlanetGpu;
}
namespace terranaut::astronaut {
struct Model;
class AnimationStateMachine;
namespace gpu {
class AstronautRenderer;
}
} // namespace terranaut::astronaut

namespace terranaut::app {

class Hud;
class SaveSlots;

class GameScene final : public Scene {
public:
  explicit GameScene(const SceneContext& ctx);
  ~GameScene() override;

  void step(const platform::InputState& input, double dt) override;
  void render(glm::ivec2 size) override;
  unsigned outputTexture() const override;
  void dumpState(nlohmann::json& j) const override;
  void onFramebufferResize(glm::ivec2 size) override;
  void drawHud(double frameMs) override;

  bool writeExports(std::string& error) override;
  std::string benchReport(long frames) override; // --export-mesh, --export-density, --dump-graph
  std::string stateHash() const override;
  const render_graph::PassStatsTable* passStats() const override;
  void setAppStatus(const AppStatus& status) override { status_ = status; }
  passes::Renderer& renderer() { return *renderer_; }
  const game::Simulation& simulation() const { return sim_; }

private:
  passes::FrameInputs frameInputs() const;
  void loadAstronaut(const gl::ShaderLoader& shaders);
  void startSaves(bool windowed);

  const Options& options_;
  game::Simulation sim_;
  // Declared before the renderer, which holds pointers to them as drawers.
  std::unique_ptr<planet::PlanetGpu> planet_;
  std::unique_ptr<astronaut::gpu::AstronautRenderer> astronautGpu_;
  std::unique_ptr<passes::Renderer> renderer_;
  std::uint64_t regenerationsSeen_ = 0;
  std::unique_ptr<Hud> hud_;
  std::unique_ptr<SaveSlots> saves_;
  std::unique_ptr<astronaut::Model> model_;
  std::unique_ptr<astronaut::AnimationStateMachine> animation_;
  glm::ivec2 size_;
  bool windowed_;
  std::string backend_, rendererName_;
  const gl::ShaderLoader& shaders_;
  bool software_ = false;
  bool bakePending_ = true; // OR of the sun gate over the steps since the last render
  double simTime_ = 0.0;
  double dtSinceRender_ = 0.0;
  std::uint64_t frames_ = 0;
  bool showHelp_ = false;
  passes::QualitySettings quality_;
  // F3 profiler overlay (app/hud_profiler.h): shown in the window on F3, headless with --hud-profiler.
  void setProfiler(bool on);
  bool profiler_ = false;
  double hudMs_ = 0.0;       // the HUD's own last draw, shown by the overlay
  double lastHudWall_ = 0.0; // steady-clock ms of the previous drawHud (headless CPU frame time)
  AppStatus status_;
};

} // namespace terranaut::app
