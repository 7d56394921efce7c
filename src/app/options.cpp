// Command-line parsing over one flag table (name, value name, help, setter); --help prints the table.
#include "app/options.h"

#include "io/message_text.h"
#include "terranaut_paths.h"

#include <array>
#include <charconv>
#include <limits>
#include <utility>

namespace terranaut::app {

std::string defaultShaderDir() {
  return TERRANAUT_SOURCE_DIR "/glsl";
}

namespace {

// A setter returns an error text (without the flag name) or empty on success.
using Setter = std::string (*)(Options&, std::string_view);

struct FlagSpec {
  std::string_view name;    // without the leading "--"
  std::string_view metavar; // empty for a switch that takes no value
  std::string_view help;
  Setter set;
  // Flags with two values ("--screenshot-every N DIR") get them joined by kValueSeparator.
  bool twoValues = false;
};
constexpr char kValueSeparator = '\x1f';

template <typename T> std::string parseInt(std::string_view s, T& out, T lo, T hi) {
  T v{};
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range)
    return "number out of range " + io::quoteToken(s);
  if (ec != std::errc() || ptr != s.data() + s.size())
    return "expected an integer, got " + io::quoteToken(s);
  if (v < lo || v > hi)
    return io::quoteToken(s) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi);
  out = v;
  return {};
}

template <typename E, size_t N>
std::string parseEnum(std::string_view s, E& out,
                      const std::array<std::pair<std::string_view, E>, N>& names) {
  std::string choices;
  for (const auto& [n, e] : names) {
    if (n == s) {
      out = e;
      return {};
    }
    choices += (choices.empty() ? "" : "|") + std::string(n);
  }
  return "expected " + choices + ", got " + io::quoteToken(s);
}

std::string nonEmpty(std::string& out, std::string_view s) {
  if (s.empty())
    return "expected a file name";
  out = std::string(s);
  return {};
}

constexpr std::array<std::pair<std::string_view, Backend>, 4> kBackends{
    {{"auto", Backend::Auto}, {"glfw", Backend::Glfw}, {"egl", Backend::Egl}, {"osmesa", Backend::OSMesa}}};
constexpr std::array<std::pair<std::string_view, DebugView>, 10> kViews{{{"albedo", DebugView::Albedo},
                                                                         {"normal", DebugView::Normal},
                                                                         {"depth", DebugView::Depth},
                                                                         {"shadow", DebugView::Shadow},
                                                                         {"cascades", DebugView::Cascades},
                                                                         {"sky", DebugView::Sky},
                                                                         {"lit", DebugView::Lit},
                                                                         {"final", DebugView::Final},
                                                                         {"ao", DebugView::Ao},
                                                                         {"motion", DebugView::Motion}}};
constexpr std::array<std::pair<std::string_view, SceneKind>, 2> kScenes{
    {{"game", SceneKind::Game}, {"pattern", SceneKind::Pattern}}};
constexpr std::array<std::pair<std::string_view, bool>, 2> kOnOff{{{"on", true}, {"off", false}}};
constexpr std::array<std::pair<std::string_view, QualityLevel>, 3> kQualities{
    {{"low", QualityLevel::Low}, {"medium", QualityLevel::Medium}, {"high", QualityLevel::High}}};
constexpr std::array<std::pair<std::string_view, AstronautFix>, 2> kFixes{
    {{"none", AstronautFix::None}, {"fbx2gltf", AstronautFix::Fbx2Gltf}}};

std::string parseSize(Options& o, std::string_view s) {
  const std::string bad =
      "expected WxH with 1.." + std::to_string(kMaxImageSize) + " each, got " + io::quoteToken(s);
  size_t x = s.find('x');
  if (x == std::string_view::npos)
    return bad;
  Size size;
  if (!parseInt(s.substr(0, x), size.width, 1, kMaxImageSize).empty())
    return bad;
  if (!parseInt(s.substr(x + 1), size.height, 1, kMaxImageSize).empty())
    return bad;
  // Each side may be up to 16384, but not both: 16384x16384 needs tens of GB of render targets.
  if (std::int64_t(size.width) * size.height > kMaxPixels)
    return io::quoteToken(s) + " is " + std::to_string(std::int64_t(size.width) * size.height) +
           " pixels, more than the limit of " + std::to_string(kMaxPixels) + " (7680x4320)";
  o.size = size;
  return {};
}

std::string parseScreenshotEvery(Options& o, std::string_view v) {
  const std::size_t sep = v.find(kValueSeparator);
  if (sep == std::string_view::npos)
    return "expected N DIR";
  if (auto e = parseInt<std::uint64_t>(v.substr(0, sep), o.screenshotEvery, 1, UINT64_MAX); !e.empty())
    return e;
  if (v.size() == sep + 1)
    return "expected a directory";
  return nonEmpty(o.screenshotDir, v.substr(sep + 1));
}

// The whole token is a number in [lo, hi] (NaN and infinities are outside every range).
bool parseFloatIn(std::string_view s, float& out, float lo, float hi) {
  float v = 0.0f;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || !(v >= lo && v <= hi))
    return false;
  out = v;
  return true;
}

std::string parseTime(Options& o, std::string_view s) {
  float t = 0.0f;
  if (!parseFloatIn(s, t, 0.0f, std::numeric_limits<float>::max()))
    return "expected a non-negative number of seconds, got " + io::quoteToken(s);
  o.time = t;
  return {};
}

std::string parseRenderScale(Options& o, std::string_view s) {
  float v = 0.0f;
  if (!parseFloatIn(s, v, 0.25f, 1.0f))
    return "expected a scale from 0.25 to 1, got " + io::quoteToken(s);
  o.renderScale = v;
  return {};
}

// clang-format off
const std::array kFlags = {
  FlagSpec{"help", "", "print this help and exit",
    [](Options& o, std::string_view) { o.help = true; return std::string(); }},
  FlagSpec{"backend", "auto|glfw|egl|osmesa", "GL context backend (auto: window if a display exists, else egl, else osmesa)",
    [](Options& o, std::string_view v) { return parseEnum(v, o.backend, kBackends); }},
  FlagSpec{"headless", "", "render offscreen, no window",
    [](Options& o, std::string_view) { o.headless = true; return std::string(); }},
  FlagSpec{"size", "WxH", "framebuffer size in pixels, 1..16384 each",
    [](Options& o, std::string_view v) { return parseSize(o, v); }},
  FlagSpec{"frames", "N", "run N frames (N >= 1) and exit",
    [](Options& o, std::string_view v) {
      std::uint64_t n = 0;
      auto e = parseInt<std::uint64_t>(v, n, 1, UINT64_MAX);
      if (e.empty()) o.frames = n;
      return e; }},
  FlagSpec{"script", "FILE", "replay an input script (see README: '<frame> key W down' ...)",
    [](Options& o, std::string_view v) { return nonEmpty(o.script, v); }},
  FlagSpec{"screenshot", "FILE.png", "write the last frame as an 8-bit sRGB PNG",
    [](Options& o, std::string_view v) { return nonEmpty(o.screenshot, v); }},
  FlagSpec{"dump-state", "FILE.json", "write the final game state as JSON",
    [](Options& o, std::string_view v) { return nonEmpty(o.dumpState, v); }},
  FlagSpec{"trace", "FILE.jsonl", "write the game state every frame, one JSON line per frame",
    [](Options& o, std::string_view v) { return nonEmpty(o.trace, v); }},
  FlagSpec{"seed", "N", "world seed (unsigned 64-bit integer)",
    [](Options& o, std::string_view v) {
      auto e = parseInt<std::uint64_t>(v, o.seed, 0, UINT64_MAX);
      if (e.empty()) o.seedGiven = true;
      return e; }},
  FlagSpec{"gl-info", "", "print the GL context and detected features as JSON and exit",
    [](Options& o, std::string_view) { o.glInfo = true; return std::string(); }},
  FlagSpec{"grid", "N", "density grid resolution N^3, 32..256 (default: 128 on a hardware GPU, 64 on llvmpipe)",
    [](Options& o, std::string_view v) { return parseInt(v, o.grid, kMinGrid, kMaxGrid); }},
  FlagSpec{"export-mesh", "FILE.ply", "write the GPU terrain mesh as binary PLY after the run",
    [](Options& o, std::string_view v) { return nonEmpty(o.exportMesh, v); }},
  FlagSpec{"export-density", "FILE.npy", "write the density volume as float32 .npy, shape (N,N,N), [z][y][x]",
    [](Options& o, std::string_view v) { return nonEmpty(o.exportDensity, v); }},
  FlagSpec{"bench", "", "run the scripted benchmark scene and print per-pass timings as JSON",
    [](Options& o, std::string_view) { o.bench = true; return std::string(); }},
  FlagSpec{"dump-graph", "FILE.dot", "write the compiled render graph as Graphviz",
    [](Options& o, std::string_view v) { return nonEmpty(o.dumpGraph, v); }},
  FlagSpec{"astronaut", "FILE", "use this skinned glTF/glb model for the player",
    [](Options& o, std::string_view v) { return nonEmpty(o.astronaut, v); }},
  FlagSpec{"astronaut-fix", "none|fbx2gltf", "armature fix for the model (fbx2gltf: rotX(pi/2)*scale(0.01) on the skin root)",
    [](Options& o, std::string_view v) { return parseEnum(v, o.astronautFix, kFixes); }},
  FlagSpec{"view-model", "FILE", "render one glTF/glb model alone, framed and lit",
    [](Options& o, std::string_view v) { return nonEmpty(o.viewModel, v); }},
  FlagSpec{"clip", "NAME", "animation clip to play with --view-model",
    [](Options& o, std::string_view v) {
      if (v.empty()) return std::string("expected a clip name");
      o.clip = std::string(v);
      return std::string(); }},
  FlagSpec{"time", "T", "clip time in seconds with --view-model",
    [](Options& o, std::string_view v) { return parseTime(o, v); }},
  FlagSpec{"noexp", "", "start with auto-exposure locked (fixed 1.5)",
    [](Options& o, std::string_view) { o.noExposure = true; return std::string(); }},
  FlagSpec{"nohud", "", "no HUD overlay (crosshair, panel) in the image",
    [](Options& o, std::string_view) { o.noHud = true; return std::string(); }},
  FlagSpec{"noclouds", "", "turn clouds off",
    [](Options& o, std::string_view) { o.noClouds = true; return std::string(); }},
  FlagSpec{"notaa", "", "turn temporal anti-aliasing off",
    [](Options& o, std::string_view) { o.noTaa = true; return std::string(); }},
  FlagSpec{"view", "albedo|normal|depth|shadow|cascades|sky|lit|final|ao|motion", "debug view to present (default final)",
    [](Options& o, std::string_view v) { return parseEnum(v, o.view, kViews); }},
  FlagSpec{"scene", "game|pattern", "scene to run (pattern: compute + triangle GL test scene)",
    [](Options& o, std::string_view v) { return parseEnum(v, o.scene, kScenes); }},
  FlagSpec{"shader-dir", "DIR", "GLSL source directory (default <source>/glsl)",
    [](Options& o, std::string_view v) {
      if (v.empty()) return std::string("expected a directory");
      o.shaderDir = std::string(v);
      return std::string(); }},
  FlagSpec{"render-scale", "S", "render at S x the output size (0.25..1) and upsample; default: the quality preset's",
    [](Options& o, std::string_view v) { return parseRenderScale(o, v); }},
  FlagSpec{"quality", "low|medium|high", "render quality preset (default low on a software renderer such as llvmpipe, high on a GPU)",
    [](Options& o, std::string_view v) { QualityLevel q{}; auto e = parseEnum(v, q, kQualities); if (e.empty()) o.quality = q; return e; }},
  FlagSpec{"no-debug", "", "do not request a KHR_debug context",
    [](Options& o, std::string_view) { o.noDebug = true; return std::string(); }},
  FlagSpec{"save", "FILE", "save the game to FILE at the end of the run (atomic: temp file, fsync, rename)",
    [](Options& o, std::string_view v) { return nonEmpty(o.save, v); }},
  FlagSpec{"load", "FILE", "start from a save (a bad file: one line naming it and the reason, exit 3)",
    [](Options& o, std::string_view v) { return nonEmpty(o.load, v); }},
  FlagSpec{"data-dir", "DIR", "quick slot (F5/F9) and autosave folder (default $XDG_DATA_HOME/terranaut)",
    [](Options& o, std::string_view v) { return nonEmpty(o.dataDir, v); }},
  FlagSpec{"autosave", "on|off", "autosave every 60 s of editing and on exit (default: on in a window, off headless)",
    [](Options& o, std::string_view v) {
      bool on = false;
      auto e = parseEnum(v, on, kOnOff);
      if (e.empty()) o.autosave = on;
      return e; }},
  FlagSpec{"record", "FILE", "record the session's input as a replayable script (F6 toggles in the window)",
    [](Options& o, std::string_view v) { return nonEmpty(o.record, v); }},
  FlagSpec{"screenshot-every", "N DIR", "write every Nth frame as DIR/frame_NNNNNN.png",
    [](Options& o, std::string_view v) { return parseScreenshotEvery(o, v); }, true},
  FlagSpec{"timedemo", "FILE", "replay a script headless as fast as possible; print frame and pass timings",
    [](Options& o, std::string_view v) { return nonEmpty(o.timedemo, v); }},
  FlagSpec{"hud-profiler", "", "draw the F3 profiler overlay in headless images too",
    [](Options& o, std::string_view) { o.hudProfiler = true; return std::string(); }},
};
// clang-format on

const FlagSpec* findFlag(std::string_view name) {
  for (const FlagSpec& f : kFlags)
    if (f.name == name)
      return &f;
  return nullptr;
}

} // namespace

OptionsResult parseOptions(const std::vector<std::string>& args) {
  OptionsResult r;
  auto fail = [&](std::string msg) {
    r.error = std::move(msg);
    return r;
  };
  for (size_t i = 0; i < args.size(); ++i) {
    std::string_view arg = args[i];
    if (arg.size() < 3 || arg.substr(0, 2) != "--")
      return fail("unexpected argument " + io::quoteToken(arg));
    std::string_view body = arg.substr(2);
    std::optional<std::string_view> inlineValue;
    if (size_t eq = body.find('='); eq != std::string_view::npos) {
      inlineValue = body.substr(eq + 1);
      body = body.substr(0, eq);
    }
    const FlagSpec* flag = findFlag(body);
    if (!flag)
      return fail("unknown flag " + io::quoteToken("--" + std::string(body)));
    const std::string flagName = "--" + std::string(flag->name);
    std::string_view value;
    if (flag->metavar.empty()) {
      if (inlineValue)
        return fail(flagName + " takes no value");
    } else if (inlineValue) {
      value = *inlineValue;
    } else {
      if (i + 1 >= args.size())
        return fail(flagName + ": missing value " + std::string(flag->metavar));
      value = args[++i];
    }
    std::string joined;
    if (flag->twoValues) {
      if (i + 1 >= args.size())
        return fail(flagName + ": missing value " + std::string(flag->metavar));
      joined = std::string(value) + kValueSeparator + args[++i];
      value = joined;
    }
    if (std::string e = flag->set(r.options, value); !e.empty())
      return fail(flagName + ": " + e);
  }
  return r;
}

OptionsResult parseOptions(int argc, const char* const* argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i)
    args.emplace_back(argv[i] ? argv[i] : "");
  return parseOptions(args);
}

std::string helpText() {
  std::string out = "usage: terranaut [flags]\n"
                    "exit codes: 0 ok, 2 usage, 3 bad asset or input file, 4 GL or context\n";
  for (const FlagSpec& f : kFlags) {
    std::string left = "  --" + std::string(f.name);
    if (!f.metavar.empty())
      left += " " + std::string(f.metavar);
    if (left.size() < 28)
      left.resize(28, ' ');
    else
      left += "\n" + std::string(28, ' ');
    out += left + std::string(f.help) + "\n";
  }
  return out;
}

template <typename E, size_t N>
static std::string_view nameOf(E e, const std::array<std::pair<std::string_view, E>, N>& names) {
  for (const auto& [n, v] : names)
    if (v == e)
      return n;
  return "?";
}

std::string_view backendName(Backend b) {
  return nameOf(b, kBackends);
}
std::string_view debugViewName(DebugView v) {
  return nameOf(v, kViews);
}
std::string_view sceneName(SceneKind s) {
  return nameOf(s, kScenes);
}
std::string_view astronautFixName(AstronautFix f) {
  return nameOf(f, kFixes);
}
std::string_view qualityLevelName(QualityLevel q) {
  return nameOf(q, kQualities);
}

} // namespace terranaut::app
