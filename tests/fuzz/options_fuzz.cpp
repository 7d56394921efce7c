// libFuzzer harness for the command-line parser: the input is split on NUL bytes into arguments
// (at most 64) and parsed; an error must be one printable line naming a flag or argument.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/options.h"

using namespace terranaut::app;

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
    bool bad = r.error.empty() || r.error.size() > 512;
    for (unsigned char c : r.error)
      bad |= c < 0x20 || c == 0x7f;
    if (bad) {
      std::fprintf(stderr, "bad error message (%zu bytes)\n", r.error.size());
      std::abort();
    }
  } else if (r.options.size && (r.options.size->width < 1 || r.options.size->height < 1)) {
    std::abort();
  }
  return 0;
}
