// End-to-end test helpers shared by the tests that drive the terranaut binary (tests/app, tests/game):
// per-test output files, the committed scripts, JSON and JSON-lines dumps, and one headless game run
// that returns its --dump-state.
#pragma once
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace terranaut::testing {
// <test output>/<folder>/<name>, the folder created.
std::filesystem::path outputFile(const std::string& folder, const std::string& name);
// tests/data/scripts/<name> in the source tree.
std::string scriptPath(const std::string& name);
std::string readFile(const std::filesystem::path& p); // the whole file, binary
nlohmann::json readJson(const std::filesystem::path& p);
std::vector<nlohmann::json> readJsonLines(const std::filesystem::path& p); // one document a line (--trace)
// Runs `<env> terranaut --headless --backend egl <args> --dump-state <state>` and expects exit
// expectedExit (a failed expectation carries the output); returns the dumped state, or {} on a
// non-zero exit. log, when given, receives stdout + stderr.
nlohmann::json runGame(const std::string& args, const std::filesystem::path& state, int expectedExit = 0,
                       std::string* log = nullptr, const std::string& env = "");
} // namespace terranaut::testing
