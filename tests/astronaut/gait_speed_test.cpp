// The controller's walk and run speeds stay inside the state machine's playback-rate range for the
// shipped astronaut, so the played clip's feet move at ground speed (no sliding).
#include "astronaut/animation_state_machine.h"
#include "astronaut/gltf_model.h"
#include "common/test_paths.h"
#include "game/planet_controller.h"

#include <gtest/gtest.h>

using namespace terranaut;

TEST(GaitSpeed, ControllerSpeedsPlayClipsWithoutSliding) {
  const auto model =
      astronaut::loadModel((terranaut::testing::sourceDir() / "assets/astronaut.glb").string(), {});
  for (bool running : {false, true}) {
    astronaut::AnimationStateMachine sm(model);
    const float speed = running ? game::kRunSpeed : game::kWalkSpeed;
    for (int i = 0; i < 120; ++i)
      sm.update({true, false, speed, running}, game::kFixedDt);
    const auto state = running ? astronaut::GaitState::Run : astronaut::GaitState::Walk;
    ASSERT_EQ(sm.state(), state);
    EXPECT_NEAR(sm.playbackRate() * sm.naturalSpeed(state), speed, 0.01f * speed)
        << "clip rate clamped: the feet would slide";
  }
}
