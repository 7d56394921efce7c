// The README's frame table (between the frame-passes markers) against the frame the game really
// runs: the pass order `--dump-graph` writes must follow the table, and every pass the table marks
// "every frame" must be there.
#include "common/test_paths.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace tt = terranaut::testing;
namespace fs = std::filesystem;

namespace {

struct ReadmePass {
  std::string name;
  bool everyFrame;
};

// Rows "| `Name` | when |" between <!-- frame-passes --> and <!-- /frame-passes -->.
std::vector<ReadmePass> readmePasses() {
  std::ifstream f(tt::sourceDir() / "README.md");
  std::vector<ReadmePass> out;
  bool inside = false;
  for (std::string line; std::getline(f, line);) {
    if (line.find("<!-- frame-passes -->") != std::string::npos)
      inside = true;
    else if (line.find("<!-- /frame-passes -->") != std::string::npos)
      inside = false;
    else if (inside && line.rfind("| `", 0) == 0) {
      const std::size_t a = 3, b = line.find('`', a);
      const std::size_t when = line.find('|', b);
      out.push_back({line.substr(a, b - a), line.find("every frame", when) != std::string::npos});
    }
  }
  return out;
}

std::vector<std::string> dumpedOrder(const fs::path& dot) {
  std::ifstream f(dot);
  std::vector<std::string> order;
  for (std::string line; std::getline(f, line);) {
    const std::size_t at = line.find("// order ");
    if (at == std::string::npos)
      continue;
    order.push_back(line.substr(line.find(": ", at) + 2));
  }
  return order;
}

} // namespace

TEST(PassOrder, ReadmeTableMatchesTheDumpedFrame) {
  const std::vector<ReadmePass> table = readmePasses();
  ASSERT_GT(table.size(), 10u) << "README frame table not found";
  const fs::path dir = tt::outputDir() / "pass_order";
  fs::create_directories(dir);
  // Frame 1 (first march, IBL bake, LUT build) and a later clean frame with the brush in view.
  for (const int frames : {1, 40}) {
    const fs::path dot = dir / ("frame" + std::to_string(frames) + ".dot");
    std::string out;
    ASSERT_EQ(tt::runCommand(tt::terranautBinary() + " --headless --size 160x90 --frames " +
                                 std::to_string(frames) + " --script " +
                                 (tt::sourceDir() / "assets/scripts/demo.txt").string() + " --dump-graph " +
                                 dot.string(),
                             &out),
              0)
        << out;
    const std::vector<std::string> order = dumpedOrder(dot);
    ASSERT_FALSE(order.empty()) << dot;
    std::size_t row = 0;
    for (const std::string& pass : order) {
      while (row < table.size() && table[row].name != pass) {
        EXPECT_FALSE(table[row].everyFrame)
            << "frame " << frames << ": '" << table[row].name
            << "' is marked every frame but did not run before '" << pass << "'";
        ++row;
      }
      ASSERT_LT(row, table.size()) << "frame " << frames << ": '" << pass
                                   << "' is missing from the README table or out of its order";
      ++row;
    }
    for (; row < table.size(); ++row)
      EXPECT_FALSE(table[row].everyFrame) << table[row].name << " did not run";
  }
}
