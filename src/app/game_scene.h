// GameScene: the game itself. Owns the simulation (CPU truth), the planet's GPU mirror, the sky and
// the renderer, and turns each simulation state into one FrameInputs for the renderer.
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
namespace terranaut::passes {
class Atmosphere;
class DynamicSky;
class PlanetClouds;
class Gtao;
class Taa;
class Bloom;
}

namespace terranaut::app {

class Hud;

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
  passes::Renderer& renderer() { return *renderer_; }
  const game::Simulation& simulation() const { return sim_; }

private:
  passes::FrameInputs frameInputs() const;
  void addSkyHooks();
  void loadAstronaut(const gl::ShaderLoader& shaders);

  const Options& options_;
  game::Simulation sim_;
  std::unique_ptr<passes::Renderer> renderer_;
  std::unique_ptr<planet::PlanetGpu> planet_;
  std::unique_ptr<passes::Atmosphere> atmosphere_;
  std::unique_ptr<passes::DynamicSky> sky_;
  std::unique_ptr<passes::PlanetClouds> clouds_;
  std::unique_ptr<passes::Gtao> gtao_;
  std::unique_ptr<passes::Taa> taa_;
  std::unique_ptr<passes::Bloom> bloom_;
  std::uint64_t regenerationsSeen_ = 0;
  std::unique_ptr<Hud> hud_;
  std::unique_ptr<astronaut::Model> model_;
  std::unique_ptr<astronaut::AnimationStateMachine> animation_;
  std::unique_ptr<astronaut::gpu::AstronautRenderer> astronautGpu_;
  glm::ivec2 size_;
  bool windowed_;
  std::string backend_, rendererName_;
  const gl::ShaderLoader& shaders_;
  bool software_ = false;
  bool bakePending_ = true;  // OR of the sun gate over the steps since the last render
  double simTime_ = 0.0;
  double dtSinceRender_ = 0.0;
  std::uint64_t frames_ = 0;
  bool showHelp_ = false;
  passes::QualitySettings quality_;
};

} // namespace terranaut::app
