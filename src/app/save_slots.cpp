// Save/load on disk, the quick slot, autosave and the HUD notice (see save_slots.h).
#include "app/save_slots.h"

#include "app/atomic_file.h"
#include "game/save_game.h"

#include <GLFW/glfw3.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace terranaut::app {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string sizeText(std::size_t bytes) {
  char buf[32];
  if (bytes < 10 * 1024)
    std::snprintf(buf, sizeof buf, "%zu B", bytes);
  else
    std::snprintf(buf, sizeof buf, "%.0f KB", static_cast<double>(bytes) / 1024.0);
  return buf;
}

// Whole file into memory; refuses anything larger than a save can be before allocating for it.
std::string readFile(const std::filesystem::path& path, std::vector<std::byte>& out) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    return std::strerror(errno);
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    return std::strerror(e);
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return "not a regular file";
  }
  if (static_cast<std::uint64_t>(st.st_size) > game::kMaxSaveBytes) {
    ::close(fd);
    return "file is " + std::to_string(st.st_size) + " bytes, larger than any save (" +
           std::to_string(game::kMaxSaveBytes) + ")";
  }
  out.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  while (got < out.size()) {
    const ssize_t n = ::read(fd, out.data() + got, out.size() - got);
    if (n < 0 && errno == EINTR)
      continue;
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      return std::strerror(e);
    }
    if (n == 0)
      break; // shrank under us: parse what is there (it will say truncated)
    got += static_cast<std::size_t>(n);
  }
  out.resize(got);
  ::close(fd);
  return {};
}

} // namespace

std::filesystem::path defaultDataDirectory(const char* (*getenvFn)(const char*)) {
  auto env = [&](const char* name) -> const char* { return getenvFn ? getenvFn(name) : std::getenv(name); };
  // XDG Base Directory: a relative value is invalid and must be ignored.
  if (const char* xdg = env("XDG_DATA_HOME"); xdg && xdg[0] == '/')
    return std::filesystem::path(xdg) / "terranaut";
  if (const char* home = env("HOME"); home && home[0] == '/')
    return std::filesystem::path(home) / ".local/share/terranaut";
  return {};
}

SaveOutcome saveGameFile(const game::Simulation& sim, const std::filesystem::path& path,
                         bool createDirectory) {
  SaveOutcome o;
  const auto t0 = Clock::now();
  if (createDirectory && !path.parent_path().empty()) {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) {
      o.message = "cannot write " + path.string() + ": create directory: " + ec.message();
      return o;
    }
  }
  const std::vector<std::byte> bytes = game::buildSave(sim);
  std::string err;
  if (!writeFileDurable(path, bytes, &err)) {
    o.message = err;
    return o;
  }
  o.ok = true;
  o.bytes = bytes.size();
  o.checksum = game::storedChecksum(bytes);
  o.ms = msSince(t0);
  o.message = "saved " + path.string() + " (" + sizeText(o.bytes) + ")";
  return o;
}

SaveOutcome loadGameFile(game::Simulation& sim, const std::filesystem::path& path) {
  SaveOutcome o;
  const auto t0 = Clock::now();
  std::vector<std::byte> bytes;
  std::string err = readFile(path, bytes);
  game::SaveParseResult parsed;
  if (err.empty()) {
    parsed = game::parseSave(bytes);
    err = parsed.error;
  }
  if (err.empty())
    err = game::restoreSave(sim, parsed.data);
  if (!err.empty()) {
    o.message = "cannot load " + path.string() + ": " + err;
    return o;
  }
  o.ok = true;
  o.bytes = bytes.size();
  o.checksum = parsed.data.checksum;
  o.ms = msSince(t0);
  o.message = "loaded " + path.string();
  return o;
}

bool AutosaveTimer::step(std::uint64_t changeCount, double dt) {
  if (!unsaved(changeCount)) {
    editing_ = 0.0;
    return false;
  }
  editing_ += dt;
  return editing_ >= kAutosaveInterval;
}

SaveSlots::SaveSlots(std::filesystem::path dataDir, bool autosave, std::uint64_t initialChange)
    : dataDir_(std::move(dataDir)), autosave_(autosave) {
  timer_.saved(initialChange);
}

void SaveSlots::report(const SaveOutcome& o, bool quiet) {
  notice_ = o.message;
  noticeError_ = !o.ok;
  noticeLeft_ = kNoticeSeconds;
  if (!o.ok)
    ++failures_;
  if (!o.ok || !quiet)
    std::fprintf(stderr, "terranaut: %s\n", o.message.c_str());
}

void SaveSlots::recordSave(const SaveOutcome& o, const std::filesystem::path& path, std::uint64_t change) {
  if (!o.ok)
    return;
  ++saves_;
  lastSavePath_ = path.string();
  lastSaveChecksum_ = o.checksum;
  lastSaveBytes_ = o.bytes;
  lastSaveMs_ = o.ms;
  timer_.saved(change);
}

void SaveSlots::noteLoad(const SaveOutcome& o, const std::filesystem::path& path, std::uint64_t change) {
  report(o, true);
  if (!o.ok)
    return;
  ++loads_;
  lastLoadPath_ = path.string();
  lastLoadChecksum_ = o.checksum;
  lastLoadMs_ = o.ms;
  timer_.saved(change); // a freshly loaded game has nothing unsaved
}

void SaveSlots::step(game::Simulation& sim, const platform::InputState& in, double dt) {
  if (noticeLeft_ > 0.0 && (noticeLeft_ -= dt) <= 0.0)
    notice_.clear();
  const bool save = in.pressed(GLFW_KEY_F5), load = in.pressed(GLFW_KEY_F9);
  if ((save || load) && dataDir_.empty()) {
    report({false, "no data directory: set XDG_DATA_HOME or HOME (or pass --data-dir)"});
    return;
  }
  if (save) {
    const auto path = dataDir_ / kQuickSlotName;
    const SaveOutcome o = saveGameFile(sim, path, true);
    report(o);
    recordSave(o, path, sim.changeCount());
  } else if (load) {
    const auto path = dataDir_ / kQuickSlotName;
    noteLoad(loadGameFile(sim, path), path, sim.changeCount());
  }
  if (autosave_ && !dataDir_.empty() && timer_.step(sim.changeCount(), dt)) {
    const auto path = dataDir_ / kAutosaveName;
    const SaveOutcome o = saveGameFile(sim, path, true);
    report(o);
    recordSave(o, path, sim.changeCount());
    if (!o.ok)
      timer_.saved(sim.changeCount()); // retry after another interval, not every frame
  }
}

bool SaveSlots::onExit(const game::Simulation& sim, const std::string& savePath, std::string& error) {
  if (!savePath.empty()) {
    const SaveOutcome o = saveGameFile(sim, savePath, false);
    if (!o.ok) {
      error = o.message;
      return false;
    }
    recordSave(o, savePath, sim.changeCount());
  }
  if (autosave_ && !dataDir_.empty() && timer_.unsaved(sim.changeCount())) {
    const auto path = dataDir_ / kAutosaveName;
    const SaveOutcome o = saveGameFile(sim, path, true);
    report(o);
    recordSave(o, path, sim.changeCount());
  }
  return true;
}

void SaveSlots::dumpState(nlohmann::json& j) const {
  j["save"] = {{"data_dir", dataDir_.string()},
               {"autosave", autosave_},
               {"saves", saves_},
               {"loads", loads_},
               {"failures", failures_},
               {"last_save_path", lastSavePath_},
               {"last_save_checksum", lastSavePath_.empty() ? "" : game::checksumHex(lastSaveChecksum_)},
               {"last_save_bytes", lastSaveBytes_},
               {"last_save_ms", lastSaveMs_},
               {"last_load_path", lastLoadPath_},
               {"last_load_checksum", lastLoadPath_.empty() ? "" : game::checksumHex(lastLoadChecksum_)},
               {"last_load_ms", lastLoadMs_},
               {"notice", notice_}};
}

} // namespace terranaut::app
