// Recordings: the recorder's events rebuild every step's InputState exactly (held state, edges, sums),
// the header/end line round-trip, and truncated or edited recordings are refused with file:line.
#include "platform/input_recorder.h"
#include "platform/recording_format.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

using namespace terranaut::platform;

namespace {

void expectSame(const InputState& a, const InputState& b, int step) {
  EXPECT_EQ(a.keysDown, b.keysDown) << "step " << step;
  EXPECT_EQ(a.keysPressed, b.keysPressed) << "step " << step;
  EXPECT_EQ(a.keysReleased, b.keysReleased) << "step " << step;
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(a.buttonDown[i], b.buttonDown[i]) << "step " << step;
    EXPECT_EQ(a.buttonPressed[i], b.buttonPressed[i]) << "step " << step;
  }
  EXPECT_EQ(a.mouseDelta, b.mouseDelta) << "step " << step; // bit-exact, not near
  EXPECT_EQ(a.wheel, b.wheel) << "step " << step;
}

std::string record(const InputRecorder& rec, std::uint64_t frames) {
  std::string text = formatHeader({{"build", "test"}, {"grid", "64"}});
  for (const auto& ev : rec.events())
    text += formatEventLine(ev) + "\n";
  return text + formatEnd({frames, rec.events().size(), "0123456789abcdef"});
}

} // namespace

// Drives a live InputState through awkward steps (taps inside a step, up+down in one step, odd
// floats), records it, replays the text through the script player and compares every step.
TEST(InputRecorder, ReplayRebuildsEveryStepExactly) {
  using Step = void (*)(InputState&);
  const std::vector<Step> steps = {
      [](InputState& s) {
        s.setKey(GLFW_KEY_W, true);
        s.mouseDelta = {0.1f, -1e-7f};
      },
      [](InputState&) {},
      [](InputState& s) {
        s.setKey(GLFW_KEY_E, true);
        s.setKey(GLFW_KEY_E, false);
        s.wheel = -1.25f;
      },
      [](InputState& s) {
        s.setKey(GLFW_KEY_W, false);
        s.setKey(GLFW_KEY_W, true);
      }, // up + down
      [](InputState& s) {
        s.setButton(MouseButton::Right, true);
        s.mouseDelta = {333.333f, 1.0f / 3.0f};
      },
      [](InputState& s) {
        s.setKey(GLFW_KEY_W, false);
        s.setKey(GLFW_KEY_W, true);
        s.setKey(GLFW_KEY_W, false);
      },
      [](InputState& s) {
        s.setButton(MouseButton::Right, false);
        s.setKey(GLFW_KEY_F6, true);
      },
      [](InputState& s) {
        s.setKey(GLFW_KEY_F6, false);
        s.setKey(GLFW_KEY_LEFT_SHIFT, true);
      },
  };
  InputRecorder rec({GLFW_KEY_F6});
  InputState live;
  std::vector<InputState> seen;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    steps[i](live);
    rec.observe(i, live, true);
    InputState without = live; // what the replay must rebuild: everything but the ignored F6
    without.keysDown[GLFW_KEY_F6] = without.keysPressed[GLFW_KEY_F6] = without.keysReleased[GLFW_KEY_F6] =
        false;
    seen.push_back(without);
    live.endFrame();
  }
  const std::string text = record(rec, steps.size());
  auto parsed = parseInputScript(text, "rec.txt");
  ASSERT_TRUE(parsed.ok()) << parsed.error;
  EXPECT_TRUE(parseRecordingInfo(text, "rec.txt", parsed.script.events.size()).ok());
  ScriptPlayer player(parsed.script);
  InputState replay;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    player.apply(i, replay);
    expectSame(seen[i], replay, static_cast<int>(i));
    replay.endFrame();
  }
  EXPECT_EQ(text.find("F6"), std::string::npos) << "the recorder's own key is never written";
}

TEST(InputRecorder, NotLiveStepsRecordWhatTheSimulationSaw) {
  InputRecorder rec;
  InputState s;
  s.setButton(MouseButton::Left, true);
  s.mouseDelta = {5.0f, 5.0f};
  rec.observe(0, s, false); // cursor not captured: no look, no brush
  s.endFrame();
  rec.observe(1, s, true); // captured again with the button still held
  ASSERT_EQ(rec.events().size(), 1u);
  EXPECT_EQ(formatEventLine(rec.events()[0]), "1 button left down");
}

TEST(RecordingFormat, HeaderAndEndRoundTrip) {
  InputRecorder rec;
  InputState s;
  s.setKey(GLFW_KEY_SPACE, true);
  rec.observe(3, s, true);
  const std::string text = record(rec, 10);
  RecordingInfo info = parseRecordingInfo(text, "r.txt", 1);
  ASSERT_TRUE(info.ok()) << info.error;
  EXPECT_TRUE(info.isRecording);
  EXPECT_EQ(info.field("grid"), "64");
  EXPECT_EQ(info.field("build"), "test");
  EXPECT_EQ(info.end.frames, 10u);
  EXPECT_EQ(info.end.events, 1u);
  EXPECT_EQ(info.end.stateHash, "0123456789abcdef");
  EXPECT_FALSE(parseRecordingInfo("0 key W down\n", "plain.txt", 1).isRecording);
  const auto diffs = headerDifferences(info.header, {{"grid", "128"}, {"build", "test"}, {"seed", "3"}});
  ASSERT_EQ(diffs.size(), 1u);
  EXPECT_EQ(diffs[0], "grid 64 (this run 128)");
}

TEST(RecordingFormat, TruncatedOrEditedRecordingsAreRefusedWithFileAndLine) {
  const std::string head = std::string(kRecordingMarker) + "\n# grid: 64\n0 key W down\n5 key W up\n";
  const std::string end = "# end: frames 9 events 2 state_hash 0123456789abcdef\n";
  EXPECT_TRUE(parseRecordingInfo(head + end, "r.txt", 2).ok());
  EXPECT_EQ(parseRecordingInfo(head, "r.txt", 2).error.rfind("r.txt:4: truncated recording", 0), 0u)
      << parseRecordingInfo(head, "r.txt", 2).error;
  EXPECT_EQ(parseRecordingInfo(head + "# end: frames 9 ev", "r.txt", 2).error.rfind("r.txt:5: truncated", 0),
            0u);
  EXPECT_EQ(parseRecordingInfo(head + end.substr(0, end.size() - 1), "r.txt", 2)
                .error.rfind("r.txt:5: truncated", 0),
            0u);
  EXPECT_NE(parseRecordingInfo(head + end, "r.txt", 1).error.find("r.txt:5:"),
            std::string::npos); // an event lost
  EXPECT_NE(parseRecordingInfo(head + end + "7 key S down\n", "r.txt", 3).error.find("r.txt:6:"),
            std::string::npos);
}
