// loadReplayScript: one read of the file, the script parser, then the recording checks.
#include "app/replay_script.h"

#include "app/build_info.h"
#include "io/message_text.h"
#include "io/safe_read.h"

#include <cstdio>

namespace terranaut::app {

platform::RecordingHeader currentHeader(const Options& opt, glm::ivec2 size, int grid,
                                        const std::string& quality) {
  return {{"build", buildVersion()},
          {"seed", std::to_string(opt.seed)},
          {"grid", std::to_string(grid)},
          {"quality", quality},
          {"size", std::to_string(size.x) + "x" + std::to_string(size.y)}};
}

std::optional<ReplayScript> loadReplayScript(const std::string& path, std::string& error) {
  // The same bounded read and message as platform::loadInputScript, keeping the text for the header.
  std::string text;
  const std::string name = io::printable(path);
  if (const io::ReadOutcome read = io::readRegularFile(path, platform::kMaxInputScriptBytes, text);
      !read.ok()) {
    error = name + ": cannot read input script: " + read.problem;
    return std::nullopt;
  }
  auto parsed = platform::parseInputScript(text, name);
  if (!parsed.ok()) {
    error = parsed.error;
    return std::nullopt;
  }
  const std::size_t events = parsed.script.events.size();
  ReplayScript r{std::move(parsed.script), platform::parseRecordingInfo(text, name, events)};
  if (!r.info.ok()) {
    error = r.info.error;
    return std::nullopt;
  }
  return r;
}

void warnHeaderDifferences(const ReplayScript& replay, const platform::RecordingHeader& current) {
  if (!replay.info.isRecording)
    return;
  const auto diffs = platform::headerDifferences(replay.info.header, current);
  if (diffs.empty())
    return;
  std::string line;
  for (const auto& d : diffs)
    line += (line.empty() ? "" : ", ") + d;
  std::fprintf(stderr, "terranaut: warning: %s was recorded with %s; the replay may differ\n",
               replay.script.source.c_str(), io::printable(line).c_str());
}

} // namespace terranaut::app
