// SessionTools implementation (see session_tools.h).
#include "app/session_tools.h"

#include "app/atomic_file.h"
#include "app/bench_report.h"
#include "app/image_io.h"
#include "gl/readback.h"
#include "render_graph/render_graph.h"

#include <GLFW/glfw3.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <unistd.h>

namespace terranaut::app {
namespace {

namespace fs = std::filesystem;
constexpr int kMessageFrames = 240; // how long an on-screen message stays (rendered frames)

// A directory we can create files in: checked by creating and removing a probe file, because
// is_directory says nothing about permissions or a read-only mount.
bool probeDirectory(const fs::path& dir, std::string& why) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    why = "output directory does not exist: " + dir.string();
    return false;
  }
  const fs::path probe = dir / (".terranaut-probe-" + std::to_string(::getpid()));
  bool ok = static_cast<bool>(std::ofstream(probe));
  fs::remove(probe, ec);
  if (!ok)
    why = "cannot write into " + dir.string();
  return ok;
}

fs::path parentOf(const std::string& path) {
  fs::path p = fs::path(path).parent_path();
  return p.empty() ? fs::path(".") : p;
}

double percentile(std::vector<double> v, double q) { // nearest rank
  if (v.empty())
    return 0.0;
  std::sort(v.begin(), v.end());
  std::size_t rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

} // namespace

bool SessionTools::checkOutputs(const Options& opt, std::string& why) {
  if (!opt.record.empty() && !probeDirectory(parentOf(opt.record), why)) {
    why = "--record: " + why;
    return false;
  }
  if (opt.screenshotEvery > 0 && !probeDirectory(opt.screenshotDir, why)) {
    why = "--screenshot-every: " + why;
    return false;
  }
  return true;
}

SessionTools::SessionTools(const Options& opt, glm::ivec2 size, int grid, std::string quality,
                           std::string backend, std::string renderer, std::string timing)
    : opt_(opt), size_(size), grid_(grid), quality_(std::move(quality)), backend_(std::move(backend)),
      renderer_(std::move(renderer)), timing_(std::move(timing)), recorder_({GLFW_KEY_F6}) {
  std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::gmtime(&now));
  defaultBase_ = std::string("terranaut-rec-") + stamp + ".txt";
  if (!opt.record.empty()) {
    recording_ = true; // probed by checkOutputs
    recFrom_ = 0;
    status_.recording = true;
  }
  start_ = last_ = Clock::now();
}

void SessionTools::setReplay(const ReplayScript* replay) {
  replay_ = replay;
  if (replay_)
    warnHeaderDifferences(*replay_, currentHeader(opt_, size_, grid_, quality_));
}

std::optional<std::uint64_t> SessionTools::defaultFrames() const {
  if (!replay_)
    return std::nullopt;
  if (replay_->info.isRecording)
    return replay_->info.end.frames;
  if (!opt_.timedemo.empty())
    return replay_->script.lastFrame() + 1;
  return std::nullopt;
}

std::string SessionTools::nextRecordPath() const {
  const fs::path base = opt_.record.empty() ? fs::path(defaultBase_) : fs::path(opt_.record);
  if (recordings_ == 0)
    return base.string();
  fs::path p = base;
  p.replace_filename(base.stem().string() + "-" + std::to_string(recordings_ + 1) +
                     base.extension().string());
  return p.string();
}

void SessionTools::say(const std::string& message) {
  std::fprintf(stderr, "terranaut: %s\n", message.c_str());
  status_.message = message;
  messageFrames_ = kMessageFrames;
}

bool SessionTools::startRecording(std::uint64_t frame, std::string& why) {
  if (!probeDirectory(parentOf(nextRecordPath()), why))
    return false;
  recording_ = true;
  recFrom_ = frame;
  status_.recording = true;
  return true;
}

bool SessionTools::stopRecording(std::uint64_t frames, const Scene& scene, std::string& error) {
  const std::string path = nextRecordPath();
  platform::RecordingHeader header = currentHeader(opt_, size_, grid_, quality_);
  header.emplace_back("backend", backend_);
  // rec_from: where REC went on (F6); the file still holds every step from 0, which a replay needs.
  header.emplace_back("rec_from", std::to_string(recFrom_));
  header.emplace_back("replay", "terranaut --headless --script " + fs::path(path).filename().string() +
                                    " --seed " + std::to_string(opt_.seed) + " --grid " +
                                    std::to_string(grid_) + " --quality " + quality_ + " --size " +
                                    std::to_string(size_.x) + "x" + std::to_string(size_.y));
  std::string text = platform::formatHeader(header);
  std::uint64_t events = 0;
  for (const platform::ScriptEvent& ev : recorder_.events()) {
    if (ev.frame >= frames)
      break;
    text += platform::formatEventLine(ev) + "\n";
    ++events;
  }
  text += platform::formatEnd({frames, events, scene.stateHash()});
  recording_ = false;
  status_.recording = false;
  if (!writeFileAtomic(path, text, &error))
    return false;
  ++recordings_;
  say("recorded " + std::to_string(frames) + " frames to " + path);
  return true;
}

void SessionTools::beforeStep(std::uint64_t frame, const platform::InputState& input, bool live,
                              Scene& scene) {
  if (input.pressed(GLFW_KEY_F6)) {
    std::string why;
    if (recording_) {
      if (!stopRecording(frame, scene, why))
        say("REC failed: " + why);
    } else if (!startRecording(frame, why)) {
      say("REC not started: " + why);
    }
  }
  recorder_.observe(frame, input, live);
}

bool SessionTools::afterFrame(std::uint64_t frames, Scene& scene, glm::ivec2 size, std::string& error) {
  const Clock::time_point now = Clock::now();
  if (!opt_.timedemo.empty())
    frameMs_.push_back(std::chrono::duration<double, std::milli>(now - last_).count());
  last_ = now;
  if (messageFrames_ > 0 && --messageFrames_ == 0)
    status_.message.clear();
  scene.setAppStatus(status_);
  // A real-time window may run several steps per frame: shoot when a multiple of N was crossed.
  if (opt_.screenshotEvery > 0 && frames / opt_.screenshotEvery > shotFrames_ / opt_.screenshotEvery) {
    shotFrames_ = frames;
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06llu.png", static_cast<unsigned long long>(frames));
    auto pixels = gl::readTextureRgba8TopFirst(scene.outputTexture(), size.x, size.y);
    if (!writePng(fs::path(opt_.screenshotDir) / name, size.x, size.y, pixels, &error))
      return false;
  }
  return true;
}

bool SessionTools::finish(std::uint64_t frames, Scene& scene, std::string& error) {
  if (recording_ && !stopRecording(frames, scene, error))
    return false;
  if (!opt_.timedemo.empty())
    timedemoReport(frames, scene);
  if (replay_ && replay_->info.isRecording && replay_->info.end.frames == frames) {
    const std::string hash = scene.stateHash();
    if (hash == replay_->info.end.stateHash)
      std::fprintf(stderr, "terranaut: replay matches the recording (state_hash %s)\n", hash.c_str());
    else
      std::fprintf(stderr,
                   "terranaut: warning: replay diverged from the recording: state_hash %s, recorded %s\n",
                   hash.c_str(), replay_->info.end.stateHash.c_str());
  }
  return true;
}

// One summary line and one JSON object on stdout (the way --bench prints), per-pass figures included.
void SessionTools::timedemoReport(std::uint64_t frames, Scene& scene) const {
  const double totalS = std::chrono::duration<double>(last_ - start_).count();
  const double median = percentile(frameMs_, 0.5), p95 = percentile(frameMs_, 0.95);
  std::vector<std::pair<std::string, double>> slowest;
  nlohmann::json j;
  if (const render_graph::PassStatsTable* stats = scene.passStats()) {
    for (const std::string& name : stats->names())
      if (name != render_graph::GraphRuntime::kFrameStatsName)
        slowest.emplace_back(name, stats->summary(name).gpu.medianMs);
    j = benchReport(*stats,
                    BenchInfo{backend_, renderer_, timing_, size_.x, size_.y, static_cast<long>(frames)});
    j.erase("triangles");
    j.erase("marches");
  }
  std::sort(slowest.begin(), slowest.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  slowest.resize(std::min<std::size_t>(slowest.size(), 5));
  std::string line = "timedemo: " + std::to_string(frames) + " frames in " + fixed(totalS, 3) + " s (" +
                     fixed(totalS > 0 ? static_cast<double>(frames) / totalS : 0.0, 1) +
                     " fps), frame ms median " + fixed(median, 2) + " p95 " + fixed(p95, 2) +
                     "; slowest passes (" + timing_ + " ms):";
  nlohmann::json slow = nlohmann::json::array();
  for (const auto& [name, ms] : slowest) {
    line += " " + name + " " + fixed(ms, 2);
    slow.push_back({{"name", name}, {"ms_median", ms}});
  }
  j["timedemo"] = replay_ ? replay_->script.source : opt_.timedemo;
  j["total_s"] = totalS;
  j["fps"] = totalS > 0 ? static_cast<double>(frames) / totalS : 0.0;
  j["frame_ms"] = {
      {"median", median}, {"p95", p95}, {"max", percentile(frameMs_, 1.0)}, {"samples", frameMs_.size()}};
  j["slowest_passes"] = slow;
  std::cout << line << "\n" << j.dump() << "\n" << std::flush;
}

} // namespace terranaut::app
