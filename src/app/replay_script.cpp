// loadReplayScript: one read of the file, the script parser, then the recording checks.
#include "app/replay_script.h"

#include "app/build_info.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace terranaut::app {

platform::RecordingHeader currentHeader(const Options& opt, glm::ivec2 size) {
  return {{"build", buildVersion()},
          {"seed", std::to_string(opt.seed)},
          {"grid", std::to_string(opt.grid)},
          {"size", std::to_string(size.x) + "x" + std::to_string(size.y)}};
}

std::optional<ReplayScript> loadReplayScript(const std::string& path, const Options& opt, glm::ivec2 size,
                                             std::string& error) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(path, ec)) {
    error = path + ": cannot read input script";
    return std::nullopt;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  auto parsed = platform::parseInputScript(text, path);
  if (!parsed.ok()) {
    error = parsed.error;
    return std::nullopt;
  }
  const std::size_t events = parsed.script.events.size();
  ReplayScript r{std::move(parsed.script), platform::parseRecordingInfo(text, path, events)};
  if (!r.info.ok()) {
    error = r.info.error;
    return std::nullopt;
  }
  if (r.info.isRecording) {
    const auto diffs = platform::headerDifferences(r.info.header, currentHeader(opt, size));
    if (!diffs.empty()) {
      std::string line;
      for (const auto& d : diffs)
        line += (line.empty() ? "" : ", ") + d;
      std::fprintf(stderr, "terranaut: warning: %s was recorded with %s; the replay may differ\n",
                   path.c_str(), line.c_str());
    }
  }
  return r;
}

} // namespace terranaut::app
