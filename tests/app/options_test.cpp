// Command-line parsing: every flag in both spellings, defaults, and the usage errors.
#include "app/options.h"
#include "terranaut_paths.h"

#include <gtest/gtest.h>

using namespace terranaut::app;

namespace {

Options parseOk(std::vector<std::string> args) {
  auto r = parseOptions(args);
  EXPECT_TRUE(r.ok()) << r.error;
  return r.options;
}

std::string parseError(std::vector<std::string> args) {
  auto r = parseOptions(args);
  EXPECT_FALSE(r.ok());
  return r.error;
}

} // namespace

TEST(Options, Defaults) {
  Options o = parseOk({});
  EXPECT_FALSE(o.help);
  EXPECT_EQ(o.backend, Backend::Auto);
  EXPECT_FALSE(o.headless);
  EXPECT_FALSE(o.size);
  EXPECT_FALSE(o.frames);
  EXPECT_EQ(o.seed, kDefaultSeed);
  EXPECT_FALSE(o.seedGiven);
  EXPECT_EQ(o.grid, 0) << "0: the grid follows the machine (planet::resolveGrid)";
  EXPECT_EQ(o.view, DebugView::Final);
  EXPECT_EQ(o.scene, SceneKind::Game);
  EXPECT_EQ(o.astronautFix, AstronautFix::None);
  EXPECT_EQ(o.shaderDir, std::string(TERRANAUT_SOURCE_DIR) + "/glsl");
  EXPECT_FALSE(o.noDebug || o.glInfo || o.bench || o.noExposure || o.noClouds || o.noTaa);
  EXPECT_TRUE(o.script.empty() && o.screenshot.empty() && o.dumpState.empty() && o.trace.empty());
  EXPECT_FALSE(o.time);
}

TEST(Options, EveryFlagSeparateValue) {
  Options o = parseOk({"--help",          "--backend",    "osmesa",
                       "--headless",      "--size",       "640x360",
                       "--frames",        "30",           "--script",
                       "walk.txt",        "--screenshot", "out.png",
                       "--dump-state",    "s.json",       "--trace",
                       "t.jsonl",         "--seed",       "18446744073709551615",
                       "--gl-info",       "--grid",       "128",
                       "--export-mesh",   "m.ply",        "--export-density",
                       "d.npy",           "--bench",      "--dump-graph",
                       "g.dot",           "--astronaut",  "a.glb",
                       "--astronaut-fix", "fbx2gltf",     "--view-model",
                       "v.gltf",          "--clip",       "Walk",
                       "--time",          "0.75",         "--noexp",
                       "--noclouds",      "--notaa",      "--view",
                       "cascades",        "--scene",      "pattern",
                       "--shader-dir",    "/tmp/glsl",    "--no-debug"});
  EXPECT_TRUE(o.help);
  EXPECT_EQ(o.backend, Backend::OSMesa);
  EXPECT_TRUE(o.headless);
  ASSERT_TRUE(o.size);
  EXPECT_EQ(*o.size, (Size{640, 360}));
  EXPECT_EQ(o.frames, 30u);
  EXPECT_EQ(o.script, "walk.txt");
  EXPECT_EQ(o.screenshot, "out.png");
  EXPECT_EQ(o.dumpState, "s.json");
  EXPECT_EQ(o.trace, "t.jsonl");
  EXPECT_EQ(o.seed, 18446744073709551615ull);
  EXPECT_TRUE(o.seedGiven);
  EXPECT_TRUE(o.glInfo);
  EXPECT_EQ(o.grid, 128);
  EXPECT_EQ(o.exportMesh, "m.ply");
  EXPECT_EQ(o.exportDensity, "d.npy");
  EXPECT_TRUE(o.bench);
  EXPECT_EQ(o.dumpGraph, "g.dot");
  EXPECT_EQ(o.astronaut, "a.glb");
  EXPECT_EQ(o.astronautFix, AstronautFix::Fbx2Gltf);
  EXPECT_EQ(o.viewModel, "v.gltf");
  EXPECT_EQ(o.clip, "Walk");
  ASSERT_TRUE(o.time);
  EXPECT_FLOAT_EQ(*o.time, 0.75f);
  EXPECT_TRUE(o.noExposure);
  EXPECT_TRUE(o.noClouds);
  EXPECT_TRUE(o.noTaa);
  EXPECT_EQ(o.view, DebugView::Cascades);
  EXPECT_EQ(o.scene, SceneKind::Pattern);
  EXPECT_EQ(o.shaderDir, "/tmp/glsl");
  EXPECT_TRUE(o.noDebug);
}

TEST(Options, EqualsForm) {
  Options o = parseOk({"--backend=egl", "--size=1920x1080", "--frames=2", "--seed=0", "--grid=32",
                       "--screenshot=a=b.png", "--view=motion", "--time=3", "--clip=Run"});
  EXPECT_EQ(o.backend, Backend::Egl);
  EXPECT_EQ(*o.size, (Size{1920, 1080}));
  EXPECT_EQ(o.frames, 2u);
  EXPECT_EQ(o.seed, 0u);
  EXPECT_TRUE(o.seedGiven);
  EXPECT_EQ(o.grid, 32);
  EXPECT_EQ(o.screenshot, "a=b.png"); // only the first '=' splits
  EXPECT_EQ(o.view, DebugView::Motion);
  EXPECT_FLOAT_EQ(*o.time, 3.0f);
  EXPECT_EQ(o.clip, "Run");
}

TEST(Options, EnumValuesAndNames) {
  const std::pair<const char*, DebugView> views[] = {
      {"albedo", DebugView::Albedo}, {"normal", DebugView::Normal},     {"depth", DebugView::Depth},
      {"shadow", DebugView::Shadow}, {"cascades", DebugView::Cascades}, {"sky", DebugView::Sky},
      {"lit", DebugView::Lit},       {"final", DebugView::Final},       {"ao", DebugView::Ao},
      {"motion", DebugView::Motion}};
  for (auto [name, v] : views) {
    EXPECT_EQ(parseOk({"--view", name}).view, v) << name;
    EXPECT_EQ(debugViewName(v), name);
  }
  const std::pair<const char*, Backend> backends[] = {
      {"auto", Backend::Auto}, {"glfw", Backend::Glfw}, {"egl", Backend::Egl}, {"osmesa", Backend::OSMesa}};
  for (auto [name, b] : backends) {
    EXPECT_EQ(parseOk({"--backend", name}).backend, b) << name;
    EXPECT_EQ(backendName(b), name);
  }
  EXPECT_EQ(parseOk({"--scene", "game"}).scene, SceneKind::Game);
  EXPECT_EQ(sceneName(SceneKind::Pattern), "pattern");
  EXPECT_EQ(parseOk({"--astronaut-fix", "none"}).astronautFix, AstronautFix::None);
  EXPECT_EQ(astronautFixName(AstronautFix::Fbx2Gltf), "fbx2gltf");
}

TEST(Options, ArgcArgvAndLastValueWins) {
  const char* argv[] = {"terranaut", "--grid", "40", "--grid=50", "--headless"};
  auto r = parseOptions(5, argv);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.options.grid, 50);
  EXPECT_TRUE(r.options.headless);
}

TEST(Options, SizeParsing) {
  EXPECT_EQ(*parseOk({"--size", "1x1"}).size, (Size{1, 1}));
  EXPECT_EQ(*parseOk({"--size", "16384x2025"}).size, (Size{16384, 2025}));
  EXPECT_EQ(*parseOk({"--size", "7680x4320"}).size, (Size{7680, 4320}));
  // 16384x16384 used to end in GL_OUT_OF_MEMORY and an uncaught bad_alloc.
  EXPECT_EQ(parseError({"--size", "16384x16384"}),
            "--size: '16384x16384' is 268435456 pixels, more than the limit of 33177600 (7680x4320)");
  for (const char* bad : {"0x10", "10x0", "16385x10", "10x16385", "-5x10", "640", "640x", "x360", "640x360x2",
                          "640X360", "6a0x360", "640 x360", "", "99999999999x1"}) {
    std::string e = parseError({"--size", bad});
    EXPECT_EQ(e.rfind("--size: ", 0), 0u) << bad << " -> " << e;
    EXPECT_NE(e.find(std::string("'") + bad + "'"), std::string::npos) << e;
  }
}

TEST(Options, GridRange) {
  EXPECT_EQ(parseOk({"--grid", "32"}).grid, 32);
  EXPECT_EQ(parseOk({"--grid", "256"}).grid, 256);
  EXPECT_EQ(parseError({"--grid", "31"}), "--grid: '31' is outside 32..256");
  EXPECT_EQ(parseError({"--grid", "257"}), "--grid: '257' is outside 32..256");
  EXPECT_EQ(parseError({"--grid", "64.0"}), "--grid: expected an integer, got '64.0'");
}

TEST(Options, Errors) {
  EXPECT_EQ(parseError({"--frobnicate"}), "unknown flag '--frobnicate'");
  EXPECT_EQ(parseError({"--frobnicate=3"}), "unknown flag '--frobnicate'");
  EXPECT_EQ(parseError({"frames"}), "unexpected argument 'frames'");
  EXPECT_EQ(parseError({"-h"}), "unexpected argument '-h'");
  EXPECT_EQ(parseError({"--frames"}), "--frames: missing value N");
  EXPECT_EQ(parseError({"--headless", "--screenshot"}), "--screenshot: missing value FILE.png");
  EXPECT_EQ(parseError({"--frames", "abc"}), "--frames: expected an integer, got 'abc'");
  EXPECT_EQ(parseError({"--frames", "0"}), "--frames: '0' is outside 1..18446744073709551615");
  EXPECT_EQ(parseError({"--frames", "-2"}), "--frames: expected an integer, got '-2'");
  EXPECT_EQ(parseError({"--seed", "-1"}), "--seed: expected an integer, got '-1'");
  EXPECT_EQ(parseError({"--seed", "18446744073709551616"}),
            "--seed: number out of range '18446744073709551616'");
  EXPECT_EQ(parseError({"--backend", "vulkan"}), "--backend: expected auto|glfw|egl|osmesa, got 'vulkan'");
  EXPECT_EQ(parseError({"--view", "wireframe"}),
            "--view: expected albedo|normal|depth|shadow|cascades|sky|lit|final|ao|motion, got 'wireframe'");
  EXPECT_EQ(parseError({"--scene", "menu"}), "--scene: expected game|pattern, got 'menu'");
  EXPECT_EQ(parseError({"--astronaut-fix", "blender"}),
            "--astronaut-fix: expected none|fbx2gltf, got 'blender'");
  EXPECT_EQ(parseError({"--time", "-1"}), "--time: expected a non-negative number of seconds, got '-1'");
  EXPECT_EQ(parseError({"--time", "nan"}), "--time: expected a non-negative number of seconds, got 'nan'");
  EXPECT_EQ(parseError({"--headless=yes"}), "--headless takes no value");
  EXPECT_EQ(parseError({"--screenshot="}), "--screenshot: expected a file name");
  EXPECT_EQ(parseError({"--shader-dir="}), "--shader-dir: expected a directory");
  // The first error is reported and parsing stops there.
  EXPECT_EQ(parseError({"--grid", "8", "--bogus"}), "--grid: '8' is outside 32..256");
}

TEST(Options, SaveFlags) {
  auto r =
      parseOptions(std::vector<std::string>{"--save", "a.tnsave", "--load=b.tnsave", "--data-dir", "/d"});
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.options.save, "a.tnsave");
  EXPECT_EQ(r.options.load, "b.tnsave");
  EXPECT_EQ(r.options.dataDir, "/d");
  EXPECT_FALSE(r.options.autosave.has_value());
  EXPECT_EQ(parseOptions(std::vector<std::string>{"--autosave", "off"}).options.autosave, false);
  EXPECT_EQ(parseOptions(std::vector<std::string>{"--autosave=on"}).options.autosave, true);
  EXPECT_EQ(parseError({"--autosave", "yes"}), "--autosave: expected on|off, got 'yes'");
  EXPECT_EQ(parseError({"--load="}), "--load: expected a file name");
}

TEST(Options, HelpListsEveryFlag) {
  const std::string help = helpText();
  const char* flags[] = {"--help",
                         "--backend",
                         "--headless",
                         "--size",
                         "--frames",
                         "--script",
                         "--screenshot",
                         "--dump-state",
                         "--trace",
                         "--seed",
                         "--gl-info",
                         "--grid",
                         "--export-mesh",
                         "--export-density",
                         "--bench",
                         "--dump-graph",
                         "--astronaut",
                         "--astronaut-fix",
                         "--view-model",
                         "--clip",
                         "--time",
                         "--noexp",
                         "--nohud",
                         "--noclouds",
                         "--notaa",
                         "--view",
                         "--scene",
                         "--shader-dir",
                         "--no-debug",
                         "--quality",
                         "--save",
                         "--load",
                         "--data-dir",
                         "--autosave",
                         "--render-scale",
                         "--record",
                         "--screenshot-every",
                         "--timedemo",
                         "--hud-profiler"};
  for (const char* f : flags) {
    EXPECT_NE(help.find(std::string("\n  ") + f + " "), std::string::npos) << f;
    // Every flag listed in help must also parse (switches alone, others with a value).
    auto r = parseOptions(std::vector<std::string>{f});
    if (!r.ok()) {
      EXPECT_EQ(r.error.rfind(std::string(f) + ": missing value ", 0), 0u) << r.error;
    }
  }
  // One line per flag after the two header lines.
  size_t lines = 0;
  for (char c : help)
    lines += c == '\n';
  size_t wrapped = 0;
  for (size_t p = help.find("\n    "); p != std::string::npos; p = help.find("\n    ", p + 1))
    ++wrapped;
  EXPECT_EQ(lines - wrapped, 2 + std::size(flags));
}

TEST(Options, SessionToolFlags) {
  Options o = parseOk({"--record", "bug.txt", "--screenshot-every", "30", "frames dir", "--timedemo=demo.txt",
                       "--hud-profiler"});
  EXPECT_EQ(o.record, "bug.txt");
  EXPECT_EQ(o.screenshotEvery, 30u);
  EXPECT_EQ(o.screenshotDir, "frames dir");
  EXPECT_EQ(o.timedemo, "demo.txt");
  EXPECT_TRUE(o.hudProfiler);
  o = parseOk({"--screenshot-every=5", "out"}); // the first value inline, the second after it
  EXPECT_EQ(o.screenshotEvery, 5u);
  EXPECT_EQ(o.screenshotDir, "out");
  EXPECT_EQ(parseError({"--screenshot-every", "30"}), "--screenshot-every: missing value N DIR");
  EXPECT_EQ(parseError({"--screenshot-every", "0", "d"}),
            "--screenshot-every: '0' is outside 1..18446744073709551615");
  EXPECT_EQ(parseError({"--screenshot-every", "x", "d"}), "--screenshot-every: expected an integer, got 'x'");
  EXPECT_EQ(parseError({"--screenshot-every", "3", ""}), "--screenshot-every: expected a directory");
  EXPECT_EQ(parseError({"--record"}), "--record: missing value FILE");
}

// Hostile argument text is escaped and cut in the one-line error (found by fuzz_options).
TEST(Options, ErrorsQuoteHostileTextSafely) {
  EXPECT_EQ(parseError({"--view-model", "m.glb", std::string("--c--dump-grap\x01", 15)}),
            "unknown flag '--c--dump-grap\\x01'");
  const std::string e = parseError({"--size", std::string(100000, '9')});
  EXPECT_LT(e.size(), 200u) << e.substr(0, 200);
  EXPECT_NE(e.find("... (100000 bytes)"), std::string::npos) << e;
}

TEST(Options, RenderScale) {
  EXPECT_FALSE(parseOk({}).renderScale);
  EXPECT_FLOAT_EQ(parseOk({"--render-scale", "0.5"}).renderScale.value(), 0.5f);
  EXPECT_FLOAT_EQ(parseOk({"--render-scale=1"}).renderScale.value(), 1.0f);
  for (const char* bad : {"0", "0.2", "1.01", "-1", "nan", "half", ""})
    EXPECT_NE(parseError({"--render-scale", bad}).find("render-scale"), std::string::npos) << bad;
}
