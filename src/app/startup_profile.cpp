// StartupProfile implementation.
#include "app/startup_profile.h"

#include "gl/gl.h"
#include "gl/program.h"

#include <ctime>

namespace terranaut::app {
namespace {
double processCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}
double msSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}
} // namespace

StartupProfile::StartupProfile()
    : wall0_(std::chrono::steady_clock::now()), stageWall_(wall0_), cpu0_(processCpuMs()), stageCpu_(cpu0_) {}

void StartupProfile::closeStage() {
  if (current_.empty())
    return;
  if (exact_ && glFinish)
    glFinish();
  const double cpu = processCpuMs();
  stages_.push_back({current_, msSince(stageWall_), cpu - stageCpu_});
  stageWall_ = std::chrono::steady_clock::now();
  stageCpu_ = cpu;
  current_.clear();
}

void StartupProfile::mark(const std::string& nextStage) {
  if (finished_)
    return;
  closeStage();
  current_ = nextStage;
}

void StartupProfile::finish() {
  if (finished_)
    return;
  closeStage();
  finished_ = true;
}

double StartupProfile::totalWallMs() const {
  double ms = 0.0;
  for (const auto& s : stages_)
    ms += s.wallMs;
  return ms;
}

nlohmann::json StartupProfile::json() const {
  nlohmann::json j;
  j["item"] = "startup";
  double wall = 0.0, cpu = 0.0;
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& s : stages_) {
    stages.push_back({{"stage", s.name}, {"wall_ms", s.wallMs}, {"cpu_ms", s.cpuMs}});
    wall += s.wallMs;
    cpu += s.cpuMs;
  }
  j["total_wall_ms"] = wall;
  j["total_cpu_ms"] = cpu;
  j["stages"] = stages;
  j["programs"] = gl::programBuildStats().programs;
  j["program_build_ms"] = gl::programBuildStats().ms; // spread over the stages above
  if (!cache_.is_null())
    j["program_cache"] = cache_;
  return j;
}

} // namespace terranaut::app
