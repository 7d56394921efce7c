// Flag combinations that parse but cannot mean anything (--clip without --view-model, --bench with a
// scene that has no benchmark): checked after parsing and before any GL work, one line and exit 2.
// UsageError is the same kind of mistake found later, once a file is loaded (a --clip the model does
// not have): runApp turns it into one line and exit 2, before any output is written.
#pragma once

#include "app/options.h"

#include <stdexcept>
#include <string>

namespace terranaut::app {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One line naming the flags and why they do not go together, or empty when the combination is fine.
std::string checkFlagCombinations(const Options& o);

} // namespace terranaut::app
