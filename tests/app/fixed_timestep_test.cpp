// FixedTimestep: render-rate independence of the 60 Hz simulation.
#include "app/fixed_timestep.h"

#include <gtest/gtest.h>

using terranaut::app::FixedTimestep;

TEST(FixedTimestep, StepCountIndependentOfRenderRate) {
  for (double fps : {30.0, 59.0, 60.0, 144.0, 240.0}) {
    FixedTimestep t;
    long steps = 0;
    const int frames = static_cast<int>(fps * 10);
    for (int i = 0; i < frames; ++i)
      steps += t.advance(1.0 / fps);
    EXPECT_NEAR(static_cast<double>(steps), 600.0, 1.0) << fps;
  }
}

TEST(FixedTimestep, StallIsCappedNotReplayed) {
  FixedTimestep t;
  EXPECT_EQ(t.advance(5.0), FixedTimestep::kMaxStepsPerFrame);
  EXPECT_EQ(t.advance(0.0), 0);
  EXPECT_EQ(t.advance(-1.0), 0);
}
