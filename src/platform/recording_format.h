// Session recordings (--record, F6): an ordinary input script (input_script.h) framed by a '#' header
// that names what the session ran with and a closing '# end:' line. Comments keep the file a valid
// script for older builds; the header lets a replay warn about a different build, grid or seed, and
// the end line lets it refuse a truncated file with file:line. Engine-free, so tests need no GL.
//
//   # terranaut recording 1
//   # build: 3f48702-dirty
//   # seed: 1
//   # grid: 64
//   # size: 1280x720
//   12 key W down
//   ...
//   # end: frames 600 events 57 state_hash 9a0c4e1f2b3d4c5e
#pragma once

#include "platform/input_script.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace terranaut::platform {

inline constexpr std::string_view kRecordingMarker = "# terranaut recording 1";

// Header fields in file order ("build", "seed", "grid", "quality", "size", "backend", "rec_from"...).
using RecordingHeader = std::vector<std::pair<std::string, std::string>>;

struct RecordingEnd {
  std::uint64_t frames = 0; // simulation steps the session ran: replay with --frames <frames>
  std::uint64_t events = 0; // event lines above, a check against a cut or edited file
  std::string stateHash;    // game state hash after the last frame (dump-state "state_hash")
};

// What a script file says about itself. A file without the marker is a plain script (isRecording
// false, nothing else checked).
struct RecordingInfo {
  bool isRecording = false;
  RecordingHeader header;
  RecordingEnd end;
  std::string error; // "<source>:<line>: truncated recording ..." (empty: fine)
  bool ok() const { return error.empty(); }
  std::optional<std::string> field(std::string_view key) const;
};

// `eventCount` is the number of events the script parser found in the same text.
RecordingInfo parseRecordingInfo(std::string_view text, std::string_view source, std::size_t eventCount);

// One script line for an event, no newline ("12 key W down", "12 mouse 0.5 -3"); numbers are printed
// shortest-round-trip, so parsing the line gives back the same float bits.
std::string formatEventLine(const ScriptEvent& ev);
std::string formatHeader(const RecordingHeader& header); // marker + "# key: value" lines
std::string formatEnd(const RecordingEnd& end);          // "# end: ..." line with newline

// "grid 128 (this run 64)" for every key present in both with different values, in `recorded` order.
std::vector<std::string> headerDifferences(const RecordingHeader& recorded, const RecordingHeader& current);

} // namespace terranaut::platform
