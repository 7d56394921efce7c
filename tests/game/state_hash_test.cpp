// State hashes (recordings' end line, dump-state): equal for equal runs, and any moved astronaut,
// turned camera or edited density sample changes them.
#include "game/state_hash.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

namespace terranaut::game {
namespace {

SimOptions small() {
  SimOptions o;
  o.grid = 32;
  o.scriptDriven = true;
  return o;
}

TEST(StateHash, SameRunsSameHashAndEveryChangeShows) {
  Simulation a(small()), b(small());
  EXPECT_EQ(stateHash(a), stateHash(b));
  EXPECT_EQ(densityHash(a.density()), densityHash(b.density()));
  EXPECT_EQ(hashHex(stateHash(a)).size(), 16u);

  platform::InputState walk;
  walk.setKey(GLFW_KEY_W, true);
  a.step(walk);
  b.step(walk);
  EXPECT_EQ(stateHash(a), stateHash(b));
  const std::uint64_t walked = stateHash(a);

  platform::InputState look;
  look.mouseDelta = {3.0f, 0.0f};
  a.step(look);
  b.step(platform::InputState{});
  EXPECT_NE(stateHash(a), stateHash(b)) << "a turned camera changes the hash";
  EXPECT_NE(stateHash(b), walked) << "frame and position move on";

  Simulation c(small());
  const std::uint64_t before = densityHash(c.density()), stateBefore = stateHash(c);
  c.density().mutableData()[123] += 0.001f;
  EXPECT_NE(densityHash(c.density()), before);
  EXPECT_NE(stateHash(c), stateBefore);
}

} // namespace
} // namespace terranaut::game
