// The game binary's program cache end to end: a run stores binaries in $TERRANAUT_CACHE_DIR and a
// later run with a damaged file still starts and rewrites it.
#include "common/test_paths.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace terranaut;
namespace tt = terranaut::testing;

TEST(ProgramCacheE2e, SecondRunLoadsBinariesAndSurvivesACorruptOne) {
  const auto dir = tt::outputDir() / "progress_line" / "cache";
  std::filesystem::remove_all(dir);
  const std::string cmd = "TERRANAUT_CACHE_DIR=" + dir.string() + " " + tt::terranautBinary() +
                          " --headless --scene pattern --size 32x32 --frames 1";
  std::string out;
  ASSERT_EQ(tt::runCommand(cmd, &out), 0) << out;
  std::vector<std::filesystem::path> bins;
  if (std::filesystem::is_directory(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir))
      bins.push_back(e.path());
  if (bins.empty())
    GTEST_SKIP() << "driver offers no program binary formats";
  for (const auto& b : bins)
    EXPECT_EQ(b.extension(), ".bin") << b;
  std::filesystem::resize_file(bins[0], 5); // truncated by a crash or a full disk
  ASSERT_EQ(tt::runCommand(cmd, &out), 0) << out;
  EXPECT_GT(std::filesystem::file_size(bins[0]), 5u) << "rewritten";
}
