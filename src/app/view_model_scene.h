// ViewModelScene (--view-model FILE [--clip NAME] [--time T]): one glTF model alone on a ground disc,
// framed from its posed bounds at a 3/4 view under a fixed sun, so users can check their own assets.
// A file that fails to load is an error (the constructor throws; runApp prints one line and exits 3).
#pragma once

#include "app/scene.h"
#include "app/scene_factory.h"
#include "astronaut/model.h"
#include "passes/renderer.h"

#include <memory>
#include <string>

namespace terranaut::astronaut::gpu {
class AstronautRenderer;
class GroundDisc;
} // namespace terranaut::astronaut::gpu

namespace terranaut::app {

struct ModelFraming {
  glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
  glm::vec3 target{0.0f};
  glm::vec3 eye{0.0f, 0.0f, 5.0f};
  float nearPlane = 0.05f;
};

// Camera at a 3/4 front view (the model faces +Z, +Y up as glTF requires) far enough that the
// bounding sphere fits the vertical field of view.
ModelFraming frameBounds(glm::vec3 boundsMin, glm::vec3 boundsMax, float fovY, float aspect);

// The clip index --clip NAME selects (empty NAME: clip 0, or -1 for the rest pose of a model without
// clips). A NAME the model does not have throws UsageError (flag_rules.h) listing the clips it has.
int resolveClip(const astronaut::Model& model, const std::string& clip, const std::string& file);

class ViewModelScene final : public Scene {
public:
  explicit ViewModelScene(const SceneContext& ctx);
  ~ViewModelScene() override;

  void step(const platform::InputState& input, double dt) override;
  void render(glm::ivec2 size) override;
  unsigned outputTexture() const override;
  void dumpState(nlohmann::json& j) const override;
  bool wantsCursorCaptured() const override { return false; }
  void onFramebufferResize(glm::ivec2 size) override { size_ = size; }

  passes::Renderer& renderer() { return *renderer_; }
  astronaut::gpu::AstronautRenderer& drawer() { return *drawer_; }
  const astronaut::Model& model() const { return model_; }
  const ModelFraming& framing() const { return framing_; }
  float animationTime() const;

private:
  passes::FrameInputs frameInputs() const;

  const Options& options_;
  astronaut::Model model_;
  int clip_ = -1;
  std::unique_ptr<passes::Renderer> renderer_;
  std::unique_ptr<astronaut::gpu::AstronautRenderer> drawer_;
  std::unique_ptr<astronaut::gpu::GroundDisc> ground_;
  ModelFraming framing_;
  glm::ivec2 size_;
  double simTime_ = 0.0;
  std::uint64_t frame_ = 0;
};

// For scene_factory.cpp: `--view-model FILE` selects this scene.
std::unique_ptr<Scene> makeViewModelScene(const SceneContext& ctx);

} // namespace terranaut::app
