// Saving and loading the game on disk: the user's data directory, the quick slot (F5 / F9), autosave
// (every 60 s of editing and on a clean exit), --save / --load, the HUD notice that confirms each for
// two seconds, and the "save" fields of --dump-state. File bytes come from game/save_game.h and go to disk
// through app/atomic_file.h, so a crash mid-save leaves the previous file intact.
#pragma once

#include "game/game_state.h"
#include "platform/input_state.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>

namespace terranaut::app {

inline constexpr double kAutosaveInterval = 60.0; // seconds of editing between autosaves
inline constexpr double kNoticeSeconds = 2.0;
inline constexpr const char* kQuickSlotName = "quicksave.tnsave";
inline constexpr const char* kAutosaveName = "autosave.tnsave";

// $XDG_DATA_HOME/terranaut when that is set and absolute, else $HOME/.local/share/terranaut; empty when
// neither is usable. getenv is injectable for tests.
std::filesystem::path defaultDataDirectory(const char* (*getenvFn)(const char*) = nullptr);

struct SaveOutcome {
  bool ok = false;
  std::string message; // one line: "saved PATH (123 KB)" or "cannot load PATH: reason"
  std::uint64_t checksum = 0;
  std::size_t bytes = 0;
  double ms = 0.0; // wall time (reported, never fed to the simulation)
};

// createDirectory: make the data directory if missing (slots); --save FILE never creates directories.
SaveOutcome saveGameFile(const game::Simulation& sim, const std::filesystem::path& path,
                         bool createDirectory);
// The game is untouched unless the whole file is valid and fits this game (grid, generator).
SaveOutcome loadGameFile(game::Simulation& sim, const std::filesystem::path& path);

// Counts simulated editing time since the last save: due() once kAutosaveInterval has passed with
// unsaved changes. Pure logic, so the 60 s rule is tested without running 3600 frames.
class AutosaveTimer {
public:
  // Call once per step with the simulation's change counter.
  bool step(std::uint64_t changeCount, double dt);
  void saved(std::uint64_t changeCount) { savedChange_ = changeCount, editing_ = 0.0; }
  bool unsaved(std::uint64_t changeCount) const { return changeCount != savedChange_; }

private:
  std::uint64_t savedChange_ = 0;
  double editing_ = 0.0;
};

class SaveSlots {
public:
  // dataDir may be empty (no home): slot keys then report that on the HUD. autosave: whether the
  // periodic and exit autosaves run (off by default headless, so test runs never write to $HOME).
  SaveSlots(std::filesystem::path dataDir, bool autosave, std::uint64_t initialChange);

  // F5 saves the quick slot, F9 loads it, the autosave timer runs; also ages the HUD notice.
  void step(game::Simulation& sim, const platform::InputState& input, double dt);
  // End of a clean run: --save FILE (error -> false + message) and the exit autosave (errors only printed).
  bool onExit(const game::Simulation& sim, const std::string& savePath, std::string& error);
  // Records a --load at start-up so --dump-state reports it.
  void noteLoad(const SaveOutcome& o, const std::filesystem::path& path, std::uint64_t change);

  const std::string& notice() const { return notice_; } // empty when nothing to show
  bool noticeIsError() const { return noticeError_; }
  void dumpState(nlohmann::json& j) const;

private:
  void report(const SaveOutcome& o, bool quiet = false);
  void recordSave(const SaveOutcome& o, const std::filesystem::path& path, std::uint64_t change);

  std::filesystem::path dataDir_;
  bool autosave_;
  AutosaveTimer timer_;
  std::string notice_;
  bool noticeError_ = false;
  double noticeLeft_ = 0.0;
  std::string lastSavePath_, lastLoadPath_;
  std::uint64_t lastSaveChecksum_ = 0, lastLoadChecksum_ = 0;
  std::size_t lastSaveBytes_ = 0;
  double lastSaveMs_ = 0.0, lastLoadMs_ = 0.0;
  int saves_ = 0, loads_ = 0, failures_ = 0;
};

} // namespace terranaut::app
