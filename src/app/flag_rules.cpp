// checkFlagCombinations: each rule names both flags, so the user sees what to drop or add.
#include "app/flag_rules.h"

namespace terranaut::app {

std::string checkFlagCombinations(const Options& o) {
  const bool viewModel = !o.viewModel.empty();
  // These used to be ignored silently: the game ran and the flag did nothing.
  if (!o.clip.empty() && !viewModel)
    return "--clip needs --view-model FILE (it picks an animation clip of that model)";
  if (o.time && !viewModel)
    return "--time needs --view-model FILE (it poses that model at T seconds)";
  // --bench times the game's scripted scene (planet march, edits, the frame graph); the model viewer
  // and the pattern scene have none of it, and used to print an empty report ({}).
  if (o.bench && viewModel)
    return "--bench runs the game's benchmark scene; it cannot be combined with --view-model";
  if (o.bench && o.scene == SceneKind::Pattern)
    return "--bench runs the game's benchmark scene; it cannot be combined with --scene pattern";
  // --timedemo replays a recording of the game scene: the viewer and the pattern scene have no game to
  // replay (it used to run them and time nothing), --bench is a timed game run of its own, and the
  // timedemo file already is the script.
  if (!o.timedemo.empty()) {
    if (viewModel)
      return "--timedemo replays a game session; it cannot be combined with --view-model";
    if (o.scene == SceneKind::Pattern)
      return "--timedemo replays a game session; it cannot be combined with --scene pattern";
    if (o.bench)
      return "--timedemo and --bench are two different timed runs; give one of them";
    if (!o.script.empty())
      return "--timedemo FILE replays FILE; do not give --script too";
  }
  return {};
}

} // namespace terranaut::app
