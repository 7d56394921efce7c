// Implementation of the shared test path helpers.
#include "common/test_paths.h"
#include "terranaut_paths.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>

namespace terranaut::testing {

std::filesystem::path sourceDir() {
  return TERRANAUT_SOURCE_DIR;
}

std::filesystem::path outputDir() {
  std::filesystem::path p = TERRANAUT_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(p);
  return p;
}

std::string terranautBinary() {
  if (const char* env = std::getenv("TERRANAUT_BIN"); env && *env)
    return env;
  return std::string(TERRANAUT_BINARY_DIR) + "/terranaut";
}

int runCommand(const std::string& cmd, std::string* output) {
  // The game processes the tests start run every pass under the bind check too (gl_test_context.cpp).
  setenv("TERRANAUT_GRAPH_GUARD", "1", 0);
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe)
    return -1;
  std::array<char, 4096> buf{};
  std::string out;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0)
    out.append(buf.data(), n);
  int status = pclose(pipe);
  if (output)
    *output = out;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace terranaut::testing
