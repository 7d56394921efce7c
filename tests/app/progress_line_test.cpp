// Progress line text (frame i/N, fps, ETA from the mean rate) and that redirected stderr gets none.
#include "app/progress_line.h"
#include "common/test_paths.h"

#include <gtest/gtest.h>

using namespace terranaut;
namespace tt = terranaut::testing;

TEST(ProgressLine, FormatsFrameRateAndEta) {
  EXPECT_EQ(app::formatProgress(0, 240, 0.0), "frame 0/240");
  EXPECT_EQ(app::formatProgress(60, 240, 20.0), "frame 60/240  3.0 fps  ETA 60 s");
  EXPECT_EQ(app::formatProgress(240, 240, 80.0), "frame 240/240  3.0 fps  ETA 0 s");
}

TEST(ProgressLine, NothingWhenStderrIsNotATerminal) {
  std::string out;
  ASSERT_EQ(
      tt::runCommand(tt::terranautBinary() + " --headless --scene pattern --size 32x32 --frames 3", &out), 0)
      << out;
  EXPECT_EQ(out.find("frame 1/3"), std::string::npos) << out;
}
