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
  bool active = false;   // while true only the splash is drawn (planet generating, sky baking)
  float progress = 0.0f; // 0..1, clamped when drawn
  std::string label;     // e.g. "Marching the planet"
};

// The F3 profiler overlay (app/hud_profiler.h builds it from the render graph's pass statistics).
struct HudProfiler {
  bool visible = false;
  std::string timing;                // "gpu-queries" or "finish-cpu" (llvmpipe: glFinish + CPU clock)
  std::vector<HudPassTiming> passes; // per-frame passes, median ms, most expensive first
  double frameGpuMs = 0.0;           // median of the whole graph (GPU, or finish-cpu)
  double graphCpuMs = 0.0;           // median CPU time of recording the graph
  double cpuFrameMs = 0.0;           // wall time of the last whole frame (window; 0 headless)
  double marchMs = -1.0;             // last PlanetMC march (+ indirect) cost, -1: none yet
  double bakeMs = -1.0;              // last DynamicSkyBake cost, -1: none yet
  double overlayMs = 0.0;            // the HUD's own last draw (CPU, + glFinish under finish-cpu)
};

struct HudData {
  float fps = 0.0f;
  float frameMs = 0.0f;
  float brushRadius = 0.0f;
  bool brushCarve = false; // false: add terrain (left mouse), true: carve (right mouse)
  std::string brushKind;   // empty or "sculpt": the add/carve line; else e.g. "smooth", "stamp cube"
  std::size_t undoDepth = 0, redoDepth = 0; // the undo line shows when either is non-zero
  std::string notice;                       // save/load confirmation or error, shown for two seconds
  bool noticeError = false;
  bool exposureAuto = true;
  float exposureValue = 1.0f; // shown only when exposureAuto is false
  double latitudeDeg = 0.0;
  double longitudeDeg = 0.0;
  std::uint64_t triangleCount = 0;
  int grid = 0;                           // density samples per axis; 0 = line omitted
  std::string warning;                    // e.g. the terrain pool could not grow; empty = omitted
  std::string renderer;                   // backend / GL_RENDERER line
  std::string quality;                    // preset name ("low"); empty: not shown
  std::vector<std::string> qualityLines;  // what the preset does per pass (help overlay)
  bool showHelp = false;                  // F1 toggles it (the app owns the flag)
  std::vector<HudPassTiming> passTimings; // empty: the section is omitted
  bool passTimingsOpen = false;           // initial state of the collapsible section; the user may toggle it
  HudSplash splash;
  HudProfiler profiler;
  bool recording = false; // F6 / --record: "REC" in the corner
  std::string message;    // a short app message line (recording saved, output unwritable)
};

} // namespace terranaut::app
