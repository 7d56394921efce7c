// Checks every output path of a run before it starts (exit 2 at once instead of a failure after the
// whole run): the directory exists and a file can be created in it, the path is not a directory or a
// device, no two outputs name one file, and no output is one of the run's inputs.
// (--save may name its own --load file: see output_check.cpp.)
#pragma once

#include <string>
#include <vector>

#include "app/options.h"

namespace terranaut::app {

struct NamedPath {
  std::string flag; // e.g. "--screenshot"
  std::string path; // empty: not given
};

// The run's outputs and inputs as given on the command line.
std::vector<NamedPath> outputPaths(const Options& o);
std::vector<NamedPath> inputPaths(const Options& o);

// One line naming the flag, the path and the problem, or empty when every output is fine.
std::string checkOutputPaths(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs);

} // namespace terranaut::app
