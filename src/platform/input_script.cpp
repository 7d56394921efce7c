// Input script parser and player. Errors name the source and line so a bad replay is fixed at once.
#include "platform/input_script.h"

#include "io/message_text.h"
#include "io/safe_read.h"
#include "platform/key_names.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

namespace terranaut::platform {
namespace {

std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i])))
      ++i;
    size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i])))
      ++i;
    if (i > start)
      words.push_back(line.substr(start, i - start));
  }
  return words;
}

std::optional<float> parseFloat(std::string_view s) {
  float v = 0.0f;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

std::optional<bool> parseDownUp(std::string_view s) {
  if (s == "down")
    return true;
  if (s == "up")
    return false;
  return std::nullopt;
}

using io::quoteToken;

// Parses one non-empty, comment-free line; returns an error text without the "file:line: " prefix.
std::string parseLine(const std::vector<std::string_view>& w, ScriptEvent& ev) {
  long long frame = 0;
  auto [ptr, ec] = std::from_chars(w[0].data(), w[0].data() + w[0].size(), frame);
  if (ec == std::errc::result_out_of_range)
    return "frame number out of range " + quoteToken(w[0]);
  if (ec != std::errc() || ptr != w[0].data() + w[0].size())
    return "bad frame number " + quoteToken(w[0]) + " (expected a non-negative integer)";
  if (frame < 0)
    return "negative frame " + quoteToken(w[0]);
  ev.frame = static_cast<std::uint64_t>(frame);
  if (w.size() < 2)
    return "missing event after the frame (expected key, mouse, button or wheel)";

  auto expectCount = [&](size_t n, const char* usage) -> std::string {
    if (w.size() < n)
      return std::string("too few fields, expected '") + usage + "'";
    if (w.size() > n)
      return "unexpected trailing text " + quoteToken(w[n]) + ", expected '" + usage + "'";
    return {};
  };
  const std::string_view kind = w[1];
  if (kind == "key") {
    if (auto e = expectCount(4, "<frame> key <NAME> down|up"); !e.empty())
      return e;
    auto key = keyFromName(w[2]);
    if (!key)
      return "unknown key name " + quoteToken(w[2]) +
             " (GLFW names without GLFW_KEY_, e.g. W, SPACE, LEFT_SHIFT)";
    auto d = parseDownUp(w[3]);
    if (!d)
      return "expected down or up, got " + quoteToken(w[3]);
    ev.type = ScriptEventType::Key;
    ev.key = *key;
    ev.down = *d;
  } else if (kind == "mouse") {
    if (auto e = expectCount(4, "<frame> mouse <dx> <dy>"); !e.empty())
      return e;
    auto dx = parseFloat(w[2]);
    if (!dx)
      return "bad number " + quoteToken(w[2]) + " for mouse dx";
    auto dy = parseFloat(w[3]);
    if (!dy)
      return "bad number " + quoteToken(w[3]) + " for mouse dy";
    ev.type = ScriptEventType::Mouse;
    ev.delta = glm::vec2(*dx, *dy);
  } else if (kind == "button") {
    if (auto e = expectCount(4, "<frame> button left|right down|up"); !e.empty())
      return e;
    if (w[2] == "left")
      ev.button = MouseButton::Left;
    else if (w[2] == "right")
      ev.button = MouseButton::Right;
    else
      return "unknown button " + quoteToken(w[2]) + " (expected left or right)";
    auto d = parseDownUp(w[3]);
    if (!d)
      return "expected down or up, got " + quoteToken(w[3]);
    ev.type = ScriptEventType::Button;
    ev.down = *d;
  } else if (kind == "wheel") {
    if (auto e = expectCount(3, "<frame> wheel <steps>"); !e.empty())
      return e;
    auto steps = parseFloat(w[2]);
    if (!steps)
      return "bad number " + quoteToken(w[2]) + " for wheel steps";
    ev.type = ScriptEventType::Wheel;
    ev.wheel = *steps;
  } else {
    return "unknown event " + quoteToken(kind) + " (expected key, mouse, button or wheel)";
  }
  return {};
}

} // namespace

InputScriptResult parseInputScript(std::string_view text, std::string_view sourceName) {
  InputScriptResult result;
  result.script.source = std::string(sourceName);
  int lineNo = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos)
      end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++lineNo;
    if (size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    auto words = splitWords(line);
    if (words.empty())
      continue;
    ScriptEvent ev;
    ev.line = lineNo;
    if (std::string e = parseLine(words, ev); !e.empty()) {
      result.error = std::string(sourceName) + ":" + std::to_string(lineNo) + ": " + e;
      result.script.events.clear();
      return result;
    }
    result.script.events.push_back(ev);
  }
  std::stable_sort(result.script.events.begin(), result.script.events.end(),
                   [](const ScriptEvent& a, const ScriptEvent& b) { return a.frame < b.frame; });
  return result;
}

InputScriptResult loadInputScript(const std::filesystem::path& path) {
  std::string text;
  const io::ReadOutcome read = io::readRegularFile(path, kMaxInputScriptBytes, text);
  if (!read.ok()) {
    InputScriptResult r;
    r.script.source = path.string();
    r.error = io::printable(path.string()) + ": cannot read input script: " + read.problem;
    return r;
  }
  return parseInputScript(text, io::printable(path.string()));
}

std::size_t ScriptPlayer::apply(std::uint64_t frame, InputState& state) {
  std::size_t applied = 0;
  while (next_ < script_.events.size() && script_.events[next_].frame <= frame) {
    const ScriptEvent& ev = script_.events[next_++];
    switch (ev.type) {
    case ScriptEventType::Key:
      state.setKey(ev.key, ev.down);
      break;
    case ScriptEventType::Button:
      state.setButton(ev.button, ev.down);
      break;
    case ScriptEventType::Mouse:
      state.mouseDelta += ev.delta;
      break;
    case ScriptEventType::Wheel:
      state.wheel += ev.wheel;
      break;
    }
    ++applied;
  }
  return applied;
}

} // namespace terranaut::platform
