// What the HUD shows each frame: plain data the game fills in; Hud::render draws it (see hud.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace terranaut::app {

struct HudPassTiming {
  std::string name;
  double gpuMs = 0.0;
  double cpuMs = 0.0;
};

struct HudSplash {
  bool active = false;  // while true only the splash is drawn (planet generating, sky baking)
  float progress = 0.0f; // 0..1, clamped when drawn
  std::string label;     // e.g. "Marching the planet"
};

struct HudData {
  float fps = 0.0f;
  float frameMs = 0.0f;
  float brushRadius = 0.0f;
  bool brushCarve = false; // false: add terrain (left mouse), true: carve (right mouse)
  bool exposureAuto = true;
  float exposureValue = 1.0f; // shown only when exposureAuto is false
  double latitudeDeg = 0.0;
  double longitudeDeg = 0.0;
  std::uint64_t triangleCount = 0;
  int grid = 0;               // density samples per axis; 0 = line omitted
  std::string warning;        // e.g. the terrain pool could not grow; empty = omitted
  std::string renderer;       // backend / GL_RENDERER line
  std::string quality;        // preset name ("low"); empty: not shown
  std::vector<std::string> qualityLines; // what the preset does per pass (help overlay)
  bool showHelp = false;      // F1 toggles it (the app owns the flag)
  std::vector<HudPassTiming> passTimings; // empty: the section is omitted
  bool passTimingsOpen = false; // initial state of the collapsible section; the user may toggle it
  HudSplash splash;
};

} // namespace terranaut::app
