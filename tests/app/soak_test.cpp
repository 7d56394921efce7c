// Soak (issue 17): the game scene replays tests/data/scripts/soak_cycle.txt (walk, jump, run, sculpt
// with every brush, brush size, exposure toggles, zoom, regenerate) cycle after cycle at 64x36,
// as runHeadless does (step, render, HUD), and asserts: resident memory after the warm-up cycles
// grows at most 5 MB, the live GL objects of every kind (gl/object_label.h) are the same at the
// start of every cycle after the warm-up and back at their baseline once the scene is destroyed,
// and no GL debug error. CI runs 1,500 frames; TERRANAUT_SOAK_FRAMES=10000 runs the long one.
// tools/sanitized-e2e.sh runs it again under ASan + LSan.
#include "app/fixed_timestep.h"
#include "app/game_scene.h"
#include "common/gl_test_context.h"
#include "common/test_paths.h"
#include "gl/debug_output.h"
#include "gl/object_label.h"
#include "platform/input_script.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <malloc.h>
#include <string>
#include <unistd.h>

namespace terranaut::testing {
namespace {

constexpr glm::ivec2 kSize{64, 36};
constexpr std::uint64_t kCycle = 300;      // frames per replay of the script (its last event is 291)
constexpr std::uint64_t kWarmupCycles = 2; // first marches, IBL bakes, pools, allocator arenas
constexpr long kMaxGrowthKb = 5 * 1024;
// Under AddressSanitizer (tools/sanitized-e2e.sh) freed memory sits in ASan's quarantine, so RSS grows
// by design; LeakSanitizer checks leaks there instead, at exit, and the GL object counts still apply.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kRssBounded = false;
#else
constexpr bool kRssBounded = true;
#endif

long residentKb() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

// Bytes malloc has handed out and not had back: tells a leak (grows) from RSS the allocator keeps.
long heapInUseKb() {
  return static_cast<long>(mallinfo2().uordblks / 1024);
}

// TERRANAUT_SOAK_SCRIPT=FILE replays another cycle (to find which action a growth comes from).
std::filesystem::path soakScript() {
  const char* env = std::getenv("TERRANAUT_SOAK_SCRIPT");
  return env ? std::filesystem::path(env) : sourceDir() / "tests/data/scripts/soak_cycle.txt";
}

std::uint64_t soakFrames() {
  const char* env = std::getenv("TERRANAUT_SOAK_FRAMES");
  const std::uint64_t n = env ? std::strtoull(env, nullptr, 10) : 1500;
  return std::max<std::uint64_t>(n, (kWarmupCycles + 1) * kCycle);
}

std::string countsText(const std::array<int, gl::kObjectKinds>& c) {
  std::string s;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i])
      s += std::string(s.empty() ? "" : " ") + std::string(gl::objectKindName(gl::ObjectKind(i))) + "=" +
           std::to_string(c[i]);
  return s;
}

} // namespace

TEST(Soak, ScriptedSessionHoldsMemoryAndGlObjects) {
  REQUIRE_GL();
  const platform::InputScriptResult loaded = platform::loadInputScript(soakScript());
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  ASSERT_LT(loaded.script.lastFrame(), kCycle);
  const std::uint64_t frames = soakFrames();
  const auto baseline = gl::liveObjectCounts();
  long warmKb = 0, peakKb = 0, endKb = 0, warmHeapKb = 0, endHeapKb = 0;
  std::array<int, gl::kObjectKinds> warmCounts{}, inScene{};
  std::uint64_t regenerations = 0;
  {
    app::Options options;
    auto scene = std::make_unique<app::GameScene>(
        app::SceneContext{options, shaderLoader(), glEnv()->caps, glEnv()->backend, kSize, false});
    platform::ScriptPlayer player(loaded.script);
    platform::InputState input;
    input.cursorCaptured = true; // scripted mouse deltas steer, as in runHeadless
    for (std::uint64_t f = 0; f < frames; ++f) {
      const std::uint64_t inCycle = f % kCycle;
      if (inCycle == 0) {
        player.rewind();
        glFinish();
        const long kb = residentKb();
        const std::uint64_t cycle = f / kCycle;
        if (cycle == kWarmupCycles) {
          warmKb = peakKb = kb;
          warmHeapKb = heapInUseKb();
          warmCounts = gl::liveObjectCounts();
        } else if (cycle > kWarmupCycles) {
          peakKb = std::max(peakKb, kb);
          // Same point of the same session: every transient pool and remesh buffer is reused.
          EXPECT_EQ(countsText(gl::liveObjectCounts()), countsText(warmCounts)) << "cycle " << cycle;
        }
      }
      player.apply(inCycle, input);
      scene->step(input, app::FixedTimestep::kDt);
      input.endFrame();
      scene->render(kSize);
      scene->drawHud(0.0);
    }
    glFinish();
    endKb = residentKb();
    endHeapKb = heapInUseKb();
    peakKb = std::max(peakKb, endKb);
    inScene = gl::liveObjectCounts();
    regenerations = scene->simulation().regenerations();
    scene.reset();
  }
  glFinish();
  const auto after = gl::liveObjectCounts();
  int inSceneTotal = 0;
  for (int c : inScene)
    inSceneTotal += c;
  std::printf(
      "soak: %llu frames at %dx%d, %llu regenerations; RSS after warm-up %ld KB, end %ld KB, peak %ld KB "
      "(growth %+ld KB, peak %+ld KB); malloc heap in use %ld -> %ld KB (%+ld KB); live GL objects in the "
      "scene %d (%s), baseline %s, after %s; "
      "GL errors %d\n",
      static_cast<unsigned long long>(frames), kSize.x, kSize.y,
      static_cast<unsigned long long>(regenerations), warmKb, endKb, peakKb, endKb - warmKb, peakKb - warmKb,
      warmHeapKb, endHeapKb, endHeapKb - warmHeapKb, inSceneTotal, countsText(inScene).c_str(),
      countsText(baseline).c_str(), countsText(after).c_str(), gl::debugErrorCount());
  RecordProperty("rss_growth_kb", static_cast<int>(endKb - warmKb));
  RecordProperty("heap_growth_kb", static_cast<int>(endHeapKb - warmHeapKb));
  RecordProperty("rss_peak_growth_kb", static_cast<int>(peakKb - warmKb));
  RecordProperty("gl_objects_in_scene", inSceneTotal);
  if (!std::getenv("TERRANAUT_SOAK_SCRIPT")) {
    EXPECT_GE(regenerations, frames / kCycle); // the session really regenerated once per cycle
  }
  EXPECT_GT(inSceneTotal, 50); // the counters see the scene's objects
  if (kRssBounded) {
    EXPECT_LE(peakKb - warmKb, kMaxGrowthKb);
  }
  EXPECT_EQ(countsText(after), countsText(baseline));
  EXPECT_NO_GL_ERRORS();
}

// The same counters from the game binary: --dump-state has "gl_live_objects" (per kind and the total,
// while the scene is alive) and "rss_kb", so a long run of the real binary can be watched too.
TEST(Soak, DumpStateReportsLiveGlObjectsAndRss) {
  const std::filesystem::path state = outputDir() / "soak_dump_state.json";
  std::filesystem::remove(state);
  std::string log;
  ASSERT_EQ(runCommand(terranautBinary() + " --headless --backend egl --size 64x36 --frames 2 --dump-state " +
                           state.string(),
                       &log),
            0)
      << log;
  std::ifstream f(state);
  const nlohmann::json j = nlohmann::json::parse(f);
  const nlohmann::json& live = j.at("gl_live_objects");
  int sum = 0;
  for (std::size_t k = 0; k < gl::kObjectKinds; ++k)
    sum += live.at(std::string(gl::objectKindName(gl::ObjectKind(k)))).get<int>();
  EXPECT_EQ(live.at("total").get<int>(), sum);
  EXPECT_GT(live.at("texture").get<int>(), 0);
  EXPECT_GT(live.at("program").get<int>(), 0);
  EXPECT_EQ(live.at("shader").get<int>(), 0); // deleted once linked
  EXPECT_GT(j.at("rss_kb").get<long>(), 10 * 1024);
}

} // namespace terranaut::testing
