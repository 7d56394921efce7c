// Golden-image assertions: compare a rendered image with tests/golden/<name>.png under a tolerance;
// on failure leave <name>.actual.png, <name>.diff.png and <name>.renderer.txt for a person to look
// at, then promote with tools/promote-goldens.sh (see its header).
#pragma once

#include "app/image_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace terranaut::testing {

// Default: at most 0.1% of pixels may have a channel off by more than 5/255 (Filament renderdiff).
struct GoldenTolerance {
  int threshold = 5;
  double maxFraction = 0.001;
  int maxAbs = 255; // optional hard cap on any channel difference (255 = none)
  bool ignoreAlpha = false;
};

// The renderer that produced the actual image (e.g. "GL_RENDERER | GL_VERSION"), written with the
// CPU vendor into <name>.renderer.txt beside the actual, so the promoted golden records both. Resolution
// order: the argument of matchesGolden, then setGoldenRenderer(), then $TERRANAUT_GL_RENDERER, then
// "unknown".
void setGoldenRenderer(std::string renderer);

// tests/golden/ in the source tree, and <outputDir()>/golden/ for actual and diff images.
std::filesystem::path goldenDir();
std::filesystem::path goldenOutputDir();
// For the helper's own tests: redirect both folders (empty paths restore the defaults).
void overrideGoldenDirs(std::filesystem::path golden, std::filesystem::path output);

// Passes when tests/golden/<name>.png exists, has the same size and is within `tol`. Otherwise fails
// with the metrics and the paths written. A pass removes stale actual/diff files for `name`.
::testing::AssertionResult matchesGolden(const std::string& name, const app::Image& actual,
                                         GoldenTolerance tol = {}, const std::string& renderer = {});

} // namespace terranaut::testing
