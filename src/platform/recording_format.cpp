// Recording header/end parsing and event-line formatting (see recording_format.h).
#include "platform/recording_format.h"

#include "platform/key_names.h"

#include <algorithm>
#include <charconv>
#include <sstream>

namespace terranaut::platform {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::string number(float v) {
  char buf[32];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v); // shortest form that parses back exactly
  return ec == std::errc() ? std::string(buf, ptr) : std::string("0");
}

bool parseU64(std::string_view s, std::uint64_t& out) {
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

// "frames 600 events 57 state_hash abc" -> fields; false when a field is missing or malformed.
bool parseEnd(std::string_view body, RecordingEnd& end) {
  std::istringstream in{std::string(body)};
  std::string k, v;
  bool frames = false, events = false, hash = false;
  while (in >> k >> v) {
    if (k == "frames")
      frames = parseU64(v, end.frames);
    else if (k == "events")
      events = parseU64(v, end.events);
    else if (k == "state_hash")
      hash = (end.stateHash = v).size() == 16;
  }
  return frames && events && hash;
}

} // namespace

std::optional<std::string> RecordingInfo::field(std::string_view key) const {
  for (const auto& [k, v] : header)
    if (k == key)
      return v;
  return std::nullopt;
}

RecordingInfo parseRecordingInfo(std::string_view text, std::string_view source, std::size_t eventCount) {
  RecordingInfo info;
  const std::string where = std::string(source) + ":";
  int lineNo = 0, lastLine = 0, endLine = 0;
  bool first = true, inHeader = true, sawEnd = false;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view line =
        trim(text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos));
    pos = nl == std::string_view::npos ? text.size() : nl + 1;
    ++lineNo;
    if (line.empty())
      continue;
    lastLine = lineNo;
    if (first) { // only a file that opens with the marker is a recording
      first = false;
      if (line != kRecordingMarker)
        return info;
      info.isRecording = true;
      continue;
    }
    if (sawEnd) {
      info.error = where + std::to_string(lineNo) + ": text after the recording's '# end:' line";
      return info;
    }
    if (line.substr(0, 6) == "# end:") {
      sawEnd = true;
      endLine = lineNo;
      if (!parseEnd(line.substr(6), info.end)) {
        info.error = where + std::to_string(lineNo) + ": truncated recording (incomplete '# end:' line)";
        return info;
      }
    } else if (line[0] != '#') {
      inHeader = false;
    } else if (inHeader) {
      const std::string_view body = trim(line.substr(1));
      const std::size_t colon = body.find(':');
      if (colon != std::string_view::npos)
        info.header.emplace_back(std::string(trim(body.substr(0, colon))),
                                 std::string(trim(body.substr(colon + 1))));
    }
  }
  if (!info.isRecording)
    return info;
  if (!sawEnd) {
    info.error =
        where + std::to_string(std::max(lastLine, 1)) +
        ": truncated recording (no '# end:' line; the session was cut off or the file copied in part)";
  } else if (text.empty() || text.back() != '\n') {
    info.error = where + std::to_string(endLine) + ": truncated recording (the '# end:' line has no newline)";
  } else if (info.end.events != eventCount) {
    info.error = where + std::to_string(endLine) + ": recording has " + std::to_string(eventCount) +
                 " events, its '# end:' line says " + std::to_string(info.end.events);
  }
  return info;
}

std::string formatEventLine(const ScriptEvent& ev) {
  std::string s = std::to_string(ev.frame) + " ";
  switch (ev.type) {
  case ScriptEventType::Key:
    s += "key " + std::string(keyName(ev.key)) + (ev.down ? " down" : " up");
    break;
  case ScriptEventType::Button:
    s += std::string("button ") + (ev.button == MouseButton::Left ? "left" : "right") +
         (ev.down ? " down" : " up");
    break;
  case ScriptEventType::Mouse:
    s += "mouse " + number(ev.delta.x) + " " + number(ev.delta.y);
    break;
  case ScriptEventType::Wheel:
    s += "wheel " + number(ev.wheel);
    break;
  }
  return s;
}

std::string formatHeader(const RecordingHeader& header) {
  std::string s = std::string(kRecordingMarker) + "\n";
  for (const auto& [k, v] : header)
    s += "# " + k + ": " + v + "\n";
  return s;
}

std::string formatEnd(const RecordingEnd& end) {
  return "# end: frames " + std::to_string(end.frames) + " events " + std::to_string(end.events) +
         " state_hash " + end.stateHash + "\n";
}

std::vector<std::string> headerDifferences(const RecordingHeader& recorded, const RecordingHeader& current) {
  std::vector<std::string> out;
  for (const auto& [k, v] : recorded)
    for (const auto& [ck, cv] : current)
      if (k == ck && v != cv)
        out.push_back(k + " " + v + " (this run " + cv + ")");
  return out;
}

} // namespace terranaut::platform
