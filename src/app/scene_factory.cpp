// Scene selection.
#include "app/scene_factory.h"

#include "app/game_scene.h"
#include "app/pattern_scene_adapter.h"
#include "app/view_model_scene.h"

namespace terranaut::app {

std::unique_ptr<Scene> makeScene(const SceneContext& ctx) {
  if (!ctx.options.viewModel.empty())
    return makeViewModelScene(ctx);
  switch (ctx.options.scene) {
  case SceneKind::Pattern:
    return std::make_unique<PatternSceneAdapter>(ctx.shaders, ctx.size);
  case SceneKind::Game:
    return std::make_unique<GameScene>(ctx);
  }
  return nullptr;
}

} // namespace terranaut::app
