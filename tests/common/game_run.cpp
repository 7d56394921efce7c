// Implementation of the end-to-end test helpers (common/game_run.h).
#include "common/game_run.h"
#include "common/test_paths.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace terranaut::testing {

std::filesystem::path outputFile(const std::string& folder, const std::string& name) {
  const auto dir = outputDir() / folder;
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::string scriptPath(const std::string& name) {
  return (sourceDir() / "tests/data/scripts" / name).string();
}

std::string readFile(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

nlohmann::json readJson(const std::filesystem::path& p) {
  return nlohmann::json::parse(readFile(p));
}

std::vector<nlohmann::json> readJsonLines(const std::filesystem::path& p) {
  std::vector<nlohmann::json> v;
  std::ifstream f(p);
  std::string line;
  while (std::getline(f, line))
    v.push_back(nlohmann::json::parse(line));
  return v;
}

nlohmann::json runGame(const std::string& args, const std::filesystem::path& state, int expectedExit,
                       std::string* log, const std::string& env) {
  std::filesystem::remove(state);
  std::string out;
  const int rc = runCommand(env + (env.empty() ? "" : " ") + terranautBinary() +
                                " --headless --backend egl " + args + " --dump-state " + state.string(),
                            &out);
  if (log)
    *log = out;
  EXPECT_EQ(rc, expectedExit) << out;
  if (rc != 0)
    return {};
  return readJson(state);
}

} // namespace terranaut::testing
