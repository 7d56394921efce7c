// Loading the script a run replays (--script, --timedemo): the input events plus, for a recording
// (--record), its header and end line. A recording from another build/grid/seed/size replays with one
// warning line naming each difference; a truncated one is refused with file:line (exit 3).
#pragma once

#include "app/options.h"
#include "platform/input_script.h"
#include "platform/recording_format.h"

#include <glm/glm.hpp>

#include <optional>
#include <string>

namespace terranaut::app {

struct ReplayScript {
  platform::InputScript script;
  platform::RecordingInfo info; // info.isRecording false for a hand-written script
};

// The header this run would write (and compares a replayed recording against); `grid` and `quality`
// are the resolved density size and preset (--grid / --quality, else by machine).
platform::RecordingHeader currentHeader(const Options& opt, glm::ivec2 size, int grid,
                                        const std::string& quality);

// One stderr warning line naming every header field of a replayed recording that differs from this run.
void warnHeaderDifferences(const ReplayScript& replay, const platform::RecordingHeader& current);

// nullopt + `error` ("file:line: ...") when the file is unreadable, malformed or a truncated recording.
std::optional<ReplayScript> loadReplayScript(const std::string& path, std::string& error);

} // namespace terranaut::app
