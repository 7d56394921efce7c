// The simulation at every grid size (32..256): spawn raycast and grounding, and the brush, whose radius
// is in world units so an edit reaches the same distance whatever the cell size.
#include "game/game_state.h"
#include "game/terraform.h"
#include "game_test_util.h"

#include <gtest/gtest.h>

#include <vector>

namespace terranaut::game {
namespace {

using namespace testutil;

TEST(EveryGrid, SpawnGroundingAndTheBrushInWorldUnits) {
  std::vector<float> centreChange;
  for (int grid : {32, 64, 128, 256}) {
    SimOptions o;
    o.grid = grid;
    o.scriptDriven = true;
    Simulation sim(o);
    Frame idle;
    for (int i = 0; i < 20; ++i)
      sim.step(idle.state);
    const ControllerState& s = sim.controller().state();
    ASSERT_TRUE(s.grounded) << "grid " << grid;
    planet::PlanetDensity d = sim.density();
    EXPECT_LT(d.sampleDensity(s.position - s.up * 0.5f), 0.0f) << "grid " << grid;
    EXPECT_GT(d.sampleDensity(s.position + s.up * 1.0f), 0.0f) << "grid " << grid;

    // Aim steeply from above and behind at the ground just ahead (spawn is a hilltop: a shallow ray can
    // pass over the far slope).
    const glm::vec3 eye = s.position + s.up * 3.0f - s.heading * 1.0f;
    const glm::vec3 target = s.position + s.heading * 1.0f;
    Brush brush;
    const planet::PlanetDensity before = d;
    const BrushHit hit = brush.update(d, eye, glm::normalize(target - eye), true, false, 0.1f);
    ASSERT_TRUE(hit.valid && hit.edited) << "grid " << grid;
    EXPECT_EQ(hit.radius, kBrushDefaultRadius);
    // The centre change compares like with like only where the brush spans at least two cells; at grid
    // 32 (2.06-unit cells, radius 3) the trilinear sample at the hit mixes corners up to 2 units away.
    if (hit.radius >= 2.0f * d.cellSize())
      centreChange.push_back(d.sampleDensity(hit.position) - before.sampleDensity(hit.position));
    // Past the radius (plus a cell of trilinear reach) nothing moved; inside, the field went down.
    for (const glm::vec3 dir : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)}) {
      const glm::vec3 far = hit.position + dir * (hit.radius + d.cellSize() * 1.01f);
      EXPECT_EQ(d.sampleDensity(far), before.sampleDensity(far)) << "grid " << grid;
      const glm::vec3 near = hit.position + dir * (0.5f * hit.radius);
      EXPECT_LT(d.sampleDensity(near), before.sampleDensity(near)) << "grid " << grid;
    }
  }
  ASSERT_EQ(centreChange.size(), 3u); // grids 64, 128, 256
  for (size_t i = 0; i < centreChange.size(); ++i)
    EXPECT_NEAR(centreChange[i], centreChange[0], 0.25f * std::abs(centreChange[0]))
        << "same stroke, any grid: #" << i;
}

} // namespace
} // namespace terranaut::game
