// Playtest contact sheet: replays the sessions through the real GameScene headless and renders a few
// keyframes of each (plus the spawn view of every seed) into one PNG grid.
#pragma once

#include "sessions.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace terranaut::playtest {

struct SheetOptions {
  std::string path;
  int tileW = 320, tileH = 180;
  int grid = 64;
  std::uint64_t firstSeed = 1, lastSeed = 20; // spawn views
  std::uint64_t sessionSeed = 1;              // the seed the sessions' keyframes come from
  int keyframes = 4;
  bool quick = false;
  bool sessions = true;
};

// Returns false with a one-line message (no file written). `layout` lists what each tile shows.
bool renderSheet(const SheetOptions& o, nlohmann::json& layout, std::string& error);

} // namespace terranaut::playtest
