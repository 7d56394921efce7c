// libFuzzer harness for the command-line parser: the input is split on NUL bytes into arguments
// (at most 64) and parsed, then the flag-combination rules (app/flag_rules.h) run on what parsed, as
// runApp does; an error from either must be one printable line naming a flag or argument.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/flag_rules.h"
#include "app/options.h"

using namespace terranaut::app;

namespace {
// One printable line of bounded length (empty only where "no error" is a valid answer).
void checkMessage(const std::string& msg, bool emptyOk) {
  bool bad = (msg.empty() && !emptyOk) || msg.size() > 512;
  for (unsigned char c : msg)
    bad |= c < 0x20 || c == 0x7f;
  if (bad) {
    std::fprintf(stderr, "bad error message (%zu bytes)\n", msg.size());
    std::abort();
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      if (args.size() >= 64)
        break;
      args.emplace_back();
    } else {
      args.back().push_back(static_cast<char>(data[i]));
    }
  }
  const OptionsResult r = parseOptions(args);
  if (!r.ok()) {
    checkMessage(r.error, false);
    return 0;
  }
  if (r.options.size && (r.options.size->width < 1 || r.options.size->height < 1))
    std::abort();
  checkMessage(checkFlagCombinations(r.options), true);
  return 0;
}
