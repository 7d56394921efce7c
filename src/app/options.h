// Command-line options for the terranaut binary: one table of flags drives both parsing and --help,
// so a flag cannot be accepted without being documented.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace terranaut::app {

// <this checkout>/glsl. Defined in options.cpp: the generated absolute path stays out of this header, so
// the files that include it compile to the same text in every checkout (ccache hits across worktrees).
std::string defaultShaderDir();

enum class Backend { Auto, Glfw, Egl, OSMesa };
enum class AstronautFix { None, Fbx2Gltf };
enum class DebugView { Final, Albedo, Normal, Depth, Shadow, Cascades, Sky, Lit, Ao, Motion };
enum class SceneKind { Game, Pattern };
enum class QualityLevel { Low, Medium, High }; // mirrors passes::Quality (src/passes/quality.h)

inline constexpr int kMaxImageSize = 16384;
inline constexpr std::int64_t kMaxPixels = 7680 * 4320; // width * height (8K UHD)
inline constexpr int kMinGrid = 32;
inline constexpr int kMaxGrid = 256;
inline constexpr int kDefaultGrid = 0; // 0: by machine (planet::defaultGrid: 64 on llvmpipe, 128 on a GPU)
inline constexpr std::uint64_t kDefaultSeed = 1;

struct Size {
  int width = 0;
  int height = 0;
  bool operator==(const Size&) const = default;
};

// Empty strings and unset optionals mean "not given"; callers choose their own defaults there
// (e.g. a window size versus a headless size).
struct Options {
  bool help = false;
  Backend backend = Backend::Auto;
  bool headless = false;
  std::optional<Size> size;
  std::optional<std::uint64_t> frames;
  std::string script;
  std::string screenshot;
  std::string dumpState;
  std::string trace;
  std::uint64_t seed = kDefaultSeed;
  bool seedGiven = false;
  bool glInfo = false;
  int grid = kDefaultGrid;
  std::string exportMesh;
  std::string exportDensity;
  bool bench = false;
  std::string dumpGraph;
  std::string astronaut;
  AstronautFix astronautFix = AstronautFix::None;
  std::string viewModel;
  std::string clip;
  std::optional<float> time;
  bool noExposure = false; // --noexp: exposure starts locked
  bool noClouds = false;
  bool noHud = false;
  bool noTaa = false;
  DebugView view = DebugView::Final;
  SceneKind scene = SceneKind::Game;
  std::string shaderDir = defaultShaderDir(); // <source>/glsl (options.cpp, so this header is checkout-free)
  bool noDebug = false;                       // --no-debug: no KHR_debug context
  std::optional<QualityLevel> quality;        // unset: low on a software renderer, high on a GPU
  std::optional<float> renderScale;           // --render-scale S: overrides the preset's internal resolution
  std::string save;                           // --save FILE: write the game there at the end of the run
  std::string load;                           // --load FILE: start from this save
  std::string dataDir;          // --data-dir DIR: quick slot and autosave folder (default: app/save_slots.h)
  std::optional<bool> autosave; // --autosave on|off; unset: on in a window, off headless
  // Issue 18: session recording, periodic screenshots, timedemo, profiler overlay.
  std::string record;                // --record FILE: write the session's input script
  std::uint64_t screenshotEvery = 0; // --screenshot-every N DIR (0: off)
  std::string screenshotDir;
  std::string timedemo;     // --timedemo FILE: replay headless as fast as possible, report timings
  bool hudProfiler = false; // --hud-profiler: draw the F3 profiler in headless images too
};

// Either options or a one-line usage error naming the flag; the caller prints it and exits 2.
struct OptionsResult {
  Options options;
  std::string error;
  bool ok() const { return error.empty(); }
};

// argv[0] is the program name and is skipped. Accepts "--flag value" and "--flag=value"; a
// repeated flag keeps its last value.
OptionsResult parseOptions(int argc, const char* const* argv);
// Same, over the arguments after the program name.
OptionsResult parseOptions(const std::vector<std::string>& args);

// Usage line plus one line per flag.
std::string helpText();

std::string_view backendName(Backend b);
std::string_view debugViewName(DebugView v);
std::string_view sceneName(SceneKind s);
std::string_view astronautFixName(AstronautFix f);
std::string_view qualityLevelName(QualityLevel q);

} // namespace terranaut::app
