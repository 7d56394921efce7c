// Paths the tests use: the source tree (glsl/, assets/, tests/golden/), the test output folder,
// and the terranaut binary under test (for end-to-end command-line tests).
#pragma once
#include <filesystem>
#include <string>

namespace terranaut::testing {
std::filesystem::path sourceDir();
std::filesystem::path outputDir(); // created on first use
std::string terranautBinary();     // $TERRANAUT_BIN or <build>/terranaut
// Runs a shell command, returns its exit status (0..255) and captures stdout+stderr.
int runCommand(const std::string& cmd, std::string* output = nullptr);
} // namespace terranaut::testing
