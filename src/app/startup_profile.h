// StartupProfile: what the first frame waited for, stage by stage (context, planet generation,
// renderer and shader builds, astronaut glTF, atmosphere, clouds noise, the first frame itself with
// its LUT and IBL bakes). Stages are marked by the same calls that drive the loading splash; each
// records wall and process CPU time (llvmpipe's worker threads included). --bench prints it.
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <string>
#include <vector>

namespace terranaut::app {

class StartupProfile {
public:
  StartupProfile(); // the clock starts here (runApp's first line)
  // glFinish before each mark, so GPU work is charged to the stage that issued it (bench only:
  // elsewhere it would only slow the start).
  void setExact(bool exact) { exact_ = exact; }
  void mark(const std::string& nextStage); // ends the current stage, if any, and starts the next
  void finish();                           // ends the current stage (after the first frame)
  bool finished() const { return finished_; }
  double totalWallMs() const;
  // {"item":"startup","total_wall_ms","total_cpu_ms","stages":[{"stage","wall_ms","cpu_ms"}...],
  //  "programs","program_build_ms","program_cache":{...},"parallel_compile"}
  nlohmann::json json() const;
  void setCacheInfo(nlohmann::json info) { cache_ = std::move(info); }

private:
  struct Stage {
    std::string name;
    double wallMs = 0.0, cpuMs = 0.0;
  };
  void closeStage();
  std::chrono::steady_clock::time_point wall0_, stageWall_;
  double cpu0_ = 0.0, stageCpu_ = 0.0;
  std::string current_;
  std::vector<Stage> stages_;
  nlohmann::json cache_;
  bool exact_ = false, finished_ = false;
};

} // namespace terranaut::app
