// Saves, undo/redo and brush keys end to end through the terranaut binary: scripted F5 / F9 / Ctrl+Z /
// Ctrl+Y / 1-4, --save / --load round trip, --load refusals (one line naming the file, exit 3, no outputs),
// and the autosave on a clean exit into $XDG_DATA_HOME/terranaut.
#include "common/game_run.h"
#include "common/test_paths.h"
#include "game/save_file.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
namespace tt = terranaut::testing;
using nlohmann::json;

namespace {
fs::path dir(const std::string& name) {
  auto p = tt::outputDir() / "save_e2e" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}
// Runs the game headless with XDG_DATA_HOME inside the test folder; returns the dump-state.
json run(const fs::path& d, const std::string& args, int expectExit = 0, std::string* log = nullptr) {
  return tt::runGame("--size 64x36 --noclouds " + args, d / "state.json", expectExit, log,
                     "XDG_DATA_HOME=" + (d / "xdg").string());
}
std::string densityHash(const json& s) {
  return s["density"]["xxh64"].get<std::string>();
}
} // namespace

TEST(SaveE2E, QuickSaveUndoRedoQuickLoad) {
  const fs::path d = dir("quick");
  const json last = run(d, "--frames 62 --script " + tt::scriptPath("save_undo.txt") + " --trace " +
                               (d / "t.jsonl").string());
  ASSERT_FALSE(last.is_null());
  const auto t = tt::readJsonLines(d / "t.jsonl");
  ASSERT_EQ(t.size(), 62u);
  const json& clean = t[1];
  const json& first = t[24];  // stroke 1 done, F5 pressed at 24
  const json& second = t[44]; // stroke 2 done
  const json& undone = t[50]; // Ctrl+Z at 49
  const json& redone = t[56]; // Ctrl+Y at 55
  const json& loaded = t[61]; // F9 at 60
  EXPECT_NE(densityHash(clean), densityHash(first));
  EXPECT_NE(densityHash(first), densityHash(second));
  EXPECT_EQ(densityHash(undone), densityHash(first)) << "Ctrl+Z restores the field byte for byte";
  EXPECT_EQ(densityHash(redone), densityHash(second)) << "Ctrl+Y reapplies it";
  EXPECT_EQ(densityHash(loaded), densityHash(first)) << "F9 loads what F5 saved";
  EXPECT_EQ(second["undo"]["depth"], 2);
  EXPECT_EQ(undone["undo"]["depth"], 1);
  EXPECT_EQ(undone["undo"]["redo_depth"], 1);
  EXPECT_EQ(loaded["undo"]["depth"], 0) << "a load clears the history";
  const std::string slot = (d / "xdg" / "terranaut" / "quicksave.tnsave").string();
  EXPECT_EQ(first["save"]["last_save_path"], slot);
  EXPECT_EQ(loaded["save"]["last_load_path"], slot);
  EXPECT_EQ(loaded["save"]["last_load_checksum"], first["save"]["last_save_checksum"]);
  EXPECT_EQ(loaded["save"]["last_save_checksum"].get<std::string>().size(), 16u);
  EXPECT_FALSE(fs::exists(d / "xdg" / "terranaut" / "autosave.tnsave"))
      << "headless runs autosave only when asked";
  EXPECT_EQ(last["gl_debug_errors"], 0);
}

TEST(SaveE2E, SaveFlagThenLoadFlagRestoresTheGame) {
  const fs::path d = dir("flags");
  const std::string file = (d / "a.tnsave").string();
  const json saved = run(d, "--frames 45 --script " + tt::scriptPath("save_undo.txt") + " --save " + file);
  ASSERT_FALSE(saved.is_null());
  EXPECT_EQ(saved["save"]["last_save_path"], file);
  const json loaded = run(d, "--frames 1 --seed 99 --load " + file);
  ASSERT_FALSE(loaded.is_null());
  EXPECT_EQ(densityHash(loaded), densityHash(saved));
  EXPECT_EQ(loaded["seed"], saved["seed"]) << "the save's seed replaces --seed";
  EXPECT_EQ(loaded["save"]["last_load_checksum"], saved["save"]["last_save_checksum"]);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(loaded["astronaut"]["position"][i].get<float>(),
                saved["astronaut"]["position"][i].get<float>(), 0.05f);
}

TEST(SaveE2E, BadLoadFilesExitThreeWithOneLineAndNoOutputs) {
  const fs::path d = dir("bad");
  std::ofstream(d / "junk.tnsave") << "this is not a save";
  const std::string good = (d / "g.tnsave").string();
  ASSERT_FALSE(run(d, "--frames 1 --grid 32 --save " + good).is_null());
  struct Case {
    std::string file, args, reason;
  };
  for (const Case& c :
       {Case{(d / "junk.tnsave").string(), "", "not a Terranaut save (bad magic)"},
        Case{(d / "missing.tnsave").string(), "", "No such file or directory"},
        Case{good, "--grid 64", "save is grid 32, this game runs grid 64 (start with --grid 32)"}}) {
    std::string log;
    run(d, "--frames 1 " + c.args + " --load " + c.file, 3, &log);
    EXPECT_NE(log.find("terranaut: cannot load " + c.file + ": " + c.reason + "\n"), std::string::npos)
        << log;
    EXPECT_FALSE(fs::exists(d / "state.json"));
  }
}

TEST(SaveE2E, BrushKeysSelectKindsAndAutosaveRunsOnExit) {
  const fs::path d = dir("brushes");
  const json all = run(d, "--frames 52 --autosave on --script " + tt::scriptPath("brush_keys.txt") +
                              " --trace " + (d / "t.jsonl").string());
  ASSERT_FALSE(all.is_null());
  const auto t = tt::readJsonLines(d / "t.jsonl");
  ASSERT_EQ(t.size(), 52u);
  const json& stamped = t[8];
  EXPECT_EQ(stamped["brush"]["kind"], "stamp");
  EXPECT_EQ(stamped["brush"]["stamp_shape"], "cube");
  EXPECT_EQ(stamped["undo"]["depth"], 1) << "one click, one stamp, one stroke";
  EXPECT_NE(densityHash(stamped), densityHash(t[4]));
  EXPECT_EQ(t[19]["brush"]["kind"], "smooth");
  EXPECT_EQ(all["brush"]["kind"], "flatten");
  EXPECT_EQ(all["brush"]["stamp_shape"], "cylinder");
  EXPECT_EQ(all["undo"]["depth"], 4) << "cube, cylinder, smooth, flatten";
  const fs::path autosave = d / "xdg" / "terranaut" / "autosave.tnsave";
  EXPECT_EQ(all["save"]["last_save_path"], autosave.string());
  EXPECT_TRUE(fs::exists(autosave));
  // Without edits there is nothing to autosave.
  fs::remove(autosave);
  ASSERT_FALSE(run(d, "--frames 2 --autosave on").is_null());
  EXPECT_FALSE(fs::exists(autosave));
}
