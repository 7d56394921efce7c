// playtest: scripted headless play sessions over seeds (issue 16). Metrics run on the engine-free
// Simulation (fast, no GL); --sheet also renders a contact sheet through the real GameScene.
// Exit codes: 0 ok, 1 a --check threshold failed, 2 usage, 4 GL (sheet only).
#include "sessions.h"
#include "sheet.h"

#include "app/atomic_file.h"
#include "game/orbit_camera.h"
#include "passes/clouds.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

namespace {

using namespace terranaut;

struct Args {
  std::uint64_t firstSeed = 1, lastSeed = 20;
  bool quick = false, check = false, checkCamera = true, fade = true;
  int grid = 64;
  double minHeadDistance = 1.5;  // the goal table's camera-to-helmet floor
  std::string json, sheet, only; // only: run just this session (debugging)
  playtest::SheetOptions sheetOptions;
};

const char* kUsage =
    "usage: playtest [--seeds A-B] [--quick] [--check | --check-movement] [--json OUT] [--sheet OUT.png "
    "[--tile WxH]\n"
    "                [--sheet-seeds A-B] [--keyframes N]] [--grid N] [--no-fade] [--session NAME]\n";

bool parseRange(const char* s, std::uint64_t& a, std::uint64_t& b) {
  char* end = nullptr;
  a = std::strtoull(s, &end, 10);
  b = a;
  if (end == s)
    return false;
  if (*end == '-') {
    const char* t = end + 1;
    b = std::strtoull(t, &end, 10);
    if (end == t)
      return false;
  }
  return *end == '\0' && a >= 1 && b >= a && b - a < 1000;
}

bool parse(int argc, char** argv, Args& a, std::string& err) {
  bool sheetSeedsGiven = false;
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc)
        return nullptr;
      return argv[++i];
    };
    const char* v = nullptr;
    if (f == "--quick")
      a.quick = true;
    else if (f == "--check")
      a.check = true;
    else if (f == "--check-movement")
      a.check = true, a.checkCamera = false;
    else if (f == "--no-fade")
      a.fade = false;
    else if (f == "--seeds" || f == "--sheet-seeds") {
      std::uint64_t x, y;
      if (!(v = value()) || !parseRange(v, x, y))
        return err = f + " wants A or A-B", false;
      if (f == "--seeds")
        a.firstSeed = x, a.lastSeed = y;
      else
        a.sheetOptions.firstSeed = x, a.sheetOptions.lastSeed = y, sheetSeedsGiven = true;
    } else if (f == "--session") {
      if (!(v = value()))
        return err = "--session wants a name", false;
      a.only = v;
    } else if (f == "--json") {
      if (!(v = value()))
        return err = "--json wants a path", false;
      a.json = v;
    } else if (f == "--sheet") {
      if (!(v = value()))
        return err = "--sheet wants a path", false;
      a.sheet = v;
    } else if (f == "--tile") {
      int w = 0, h = 0;
      if (!(v = value()) || std::sscanf(v, "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 4096 || h > 4096)
        return err = "--tile wants WxH (16..4096)", false;
      a.sheetOptions.tileW = w, a.sheetOptions.tileH = h;
    } else if (f == "--keyframes") {
      if (!(v = value()) || (a.sheetOptions.keyframes = std::atoi(v)) < 1 || a.sheetOptions.keyframes > 16)
        return err = "--keyframes wants 1..16", false;
    } else if (f == "--min-head-distance") {
      char* end = nullptr;
      if (!(v = value()) || (a.minHeadDistance = std::strtod(v, &end), *end != '\0') ||
          !(a.minHeadDistance >= 0.0) || a.minHeadDistance > 100.0)
        return err = "--min-head-distance wants 0..100", false;
    } else if (f == "--grid") {
      if (!(v = value()) || (a.grid = std::atoi(v)) < 32 || a.grid > 256)
        return err = "--grid wants 32..256", false;
    } else {
      return err = "unknown flag " + f, false;
    }
  }
  if (!sheetSeedsGiven)
    a.sheetOptions.firstSeed = a.firstSeed, a.sheetOptions.lastSeed = a.lastSeed;
  a.sheetOptions.sessionSeed = a.firstSeed;
  a.sheetOptions.grid = a.grid;
  a.sheetOptions.quick = a.quick;
  a.sheetOptions.path = a.sheet;
  return true;
}

// Thresholds of the goal table; each failure is one line on stderr.
int checkSeed(const nlohmann::json& seed, bool camera, double minHeadDistance, std::string& report) {
  int fails = 0;
  auto fail = [&](const std::string& what) {
    report += "seed " + std::to_string(seed["seed"].get<int>()) + ": " + what + "\n";
    ++fails;
  };
  for (const auto& [name, s] : seed["sessions"].items()) {
    if ((name == "walk" || name == "run") && s["stuck_s"].get<double>() > 0.0)
      fail(name + " stuck " + std::to_string(s["stuck_s"].get<double>()) + " s (want 0)");
    if (s["coverage_frames_over_30"].get<int>() > 0)
      fail(name + " astronaut > 30% of the screen in " +
           std::to_string(s["coverage_frames_over_30"].get<int>()) + " frames");
    if (camera && s["camera_min_head_distance"].get<double>() < minHeadDistance)
      fail(name + " camera " + std::to_string(s["camera_min_head_distance"].get<double>()) +
           " from the head (want >= " + std::to_string(minHeadDistance) + ")");
    if (camera && s["camera_in_terrain_frames"].get<int>() > 0)
      fail(name + " camera inside terrain in " + std::to_string(s["camera_in_terrain_frames"].get<int>()) +
           " frames");
  }
  if (seed["sessions"]["spawn"]["aim_hit_fraction"].get<double>() < 1.0)
    fail("spawn aim hits terrain in " +
         std::to_string(seed["sessions"]["spawn"]["aim_hit_fraction"].get<double>()) +
         " of the frames (want 1)");
  if (seed["spawn"]["gizmo_clearance"].get<double>() < 0.0)
    fail("spawn brush gizmo overlaps the astronaut (clearance " +
         std::to_string(seed["spawn"]["gizmo_clearance"].get<double>()) + ")");
  if (!seed["spawn"]["camera_below_cloud_base"].get<bool>())
    fail("spawn camera not below the cloud base");
  return fails;
}

} // namespace

int main(int argc, char** argv) {
  Args a;
  std::string err;
  if (!parse(argc, argv, a, err)) {
    std::fprintf(stderr, "playtest: %s\n%s", err.c_str(), kUsage);
    return 2;
  }
  const float cloudBase = passes::CloudSettings{}.baseAltitude;
  nlohmann::json out{
      {"seeds", nlohmann::json::array()}, {"quick", a.quick}, {"fade", a.fade}, {"grid", a.grid}};
  std::string report;
  int fails = 0;
  for (std::uint64_t seed = a.firstSeed; seed <= a.lastSeed; ++seed) {
    planet::PlanetDensity pristine(a.grid);
    pristine.generate(seed);
    nlohmann::json sj{{"seed", seed}, {"sessions", nlohmann::json::object()}};
    game::SimOptions so;
    so.grid = a.grid;
    so.seed = seed;
    so.scriptDriven = true;
    for (const playtest::Session& s : playtest::sessions(a.quick)) {
      if (!a.only.empty() && s.name != a.only && s.name != "spawn")
        continue;
      game::Simulation sim(so, planet::PlanetDensity(pristine));
      if (s.name == "spawn") {
        const auto& st = sim.controller().state();
        const float ground = glm::length(st.position) - planet::kPlanetRadius;
        const float camAlt = glm::length(sim.camera().position()) - planet::kPlanetRadius;
        sj["spawn"] = {{"ground_altitude", ground},
                       {"camera_altitude", camAlt},
                       {"cloud_base", cloudBase},
                       {"camera_below_cloud_base", camAlt < cloudBase - 1.0f},
                       {"latitude_deg", game::latitudeLongitudeDegrees(st.up).x}};
      }
      playtest::SessionStats stats;
      for (int f = 0; f < s.frames; ++f) {
        const platform::InputState in = s.input(f, sim);
        const glm::vec3 prev = sim.controller().state().position;
        sim.step(in);
        stats.add(playtest::measure(sim, in, prev, a.fade));
      }
      sj["sessions"][s.name] = stats.json();
      if (s.name == "spawn")
        sj["spawn"].update(playtest::spawnGizmoFigures(sim));
    }
    if (a.check)
      fails += checkSeed(sj, a.checkCamera, a.minHeadDistance, report);
    out["seeds"].push_back(sj);
  }
  // The goal table: worst case over the seeds.
  double worstStuck = 0.0, minSpawnAim = 1.0, minDist = 1e9, minGizmo = 1e9;
  int coverageFrames = 0;
  for (const auto& sj : out["seeds"]) {
    for (const char* n : {"walk", "run"})
      if (sj["sessions"].contains(n))
        worstStuck = std::max(worstStuck, sj["sessions"][n]["stuck_s"].get<double>());
    minSpawnAim = std::min(minSpawnAim, sj["sessions"]["spawn"]["aim_hit_fraction"].get<double>());
    minGizmo = std::min(minGizmo, sj["spawn"]["gizmo_clearance"].get<double>());
    for (const auto& [name, s] : sj["sessions"].items()) {
      coverageFrames += s["coverage_frames_over_30"].get<int>();
      minDist = std::min(minDist, s["camera_min_head_distance"].get<double>());
    }
  }
  out["goal"] = {{"worst_stuck_s_per_60s", worstStuck},
                 {"min_spawn_aim_hit_fraction", minSpawnAim},
                 {"coverage_frames_over_30", coverageFrames},
                 {"min_camera_head_distance", minDist},
                 {"min_spawn_gizmo_clearance", minGizmo}};
  if (!a.sheet.empty()) {
    nlohmann::json layout;
    if (!playtest::renderSheet(a.sheetOptions, layout, err)) {
      std::fprintf(stderr, "playtest: sheet: %s\n", err.c_str());
      return 4;
    }
    out["sheet"] = {{"path", a.sheet}, {"tiles", layout}};
  }
  if (!a.json.empty() && !app::writeFileAtomic(a.json, out.dump(2) + "\n", &err)) {
    std::fprintf(stderr, "playtest: %s\n", err.c_str());
    return 2;
  }
  std::cout << out["goal"].dump() << "\n";
  if (fails > 0) {
    std::fprintf(stderr, "%splaytest: %d check(s) failed\n", report.c_str(), fails);
    return 1;
  }
  return 0;
}
