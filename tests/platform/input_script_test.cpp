// Input script parser and player: every event form, comments, error lines, ordering, replay edges.
#include "platform/input_script.h"
#include "platform/key_names.h"

#include "common/test_paths.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sys/stat.h>

using namespace terranaut::platform;

namespace {

InputScript parseOk(std::string_view text) {
  auto r = parseInputScript(text, "t.script");
  EXPECT_TRUE(r.ok()) << r.error;
  return r.script;
}

std::string parseError(std::string_view text) {
  auto r = parseInputScript(text, "t.script");
  EXPECT_FALSE(r.ok()) << "expected an error for:\n" << text;
  EXPECT_TRUE(r.script.events.empty());
  return r.error;
}

} // namespace

TEST(KeyNames, ForwardAndReverse) {
  EXPECT_EQ(keyFromName("W"), GLFW_KEY_W);
  EXPECT_EQ(keyFromName("w"), GLFW_KEY_W);
  EXPECT_EQ(keyFromName("SPACE"), GLFW_KEY_SPACE);
  EXPECT_EQ(keyFromName("LEFT_SHIFT"), GLFW_KEY_LEFT_SHIFT);
  EXPECT_EQ(keyFromName("LEFT_BRACKET"), GLFW_KEY_LEFT_BRACKET);
  EXPECT_EQ(keyFromName("RIGHT_BRACKET"), GLFW_KEY_RIGHT_BRACKET);
  EXPECT_EQ(keyFromName("ESCAPE"), GLFW_KEY_ESCAPE);
  EXPECT_EQ(keyFromName("F1"), GLFW_KEY_F1);
  EXPECT_EQ(keyFromName("F12"), GLFW_KEY_F12);
  EXPECT_EQ(keyFromName("0"), GLFW_KEY_0);
  EXPECT_EQ(keyFromName("9"), GLFW_KEY_9);
  EXPECT_EQ(keyFromName("UP"), GLFW_KEY_UP);
  EXPECT_EQ(keyFromName("ENTER"), GLFW_KEY_ENTER);
  EXPECT_EQ(keyFromName("TAB"), GLFW_KEY_TAB);
  EXPECT_EQ(keyFromName("KP_ADD"), GLFW_KEY_KP_ADD);
  EXPECT_FALSE(keyFromName("GLFW_KEY_W"));
  EXPECT_FALSE(keyFromName("SHIFT"));
  EXPECT_FALSE(keyFromName(""));
  EXPECT_EQ(keyName(GLFW_KEY_LEFT_SHIFT), "LEFT_SHIFT");
  EXPECT_EQ(keyName(GLFW_KEY_A), "A");
  EXPECT_EQ(keyName(-1), "");
  // Every named key round-trips and fits the InputState key table.
  for (int code = 0; code <= GLFW_KEY_LAST; ++code) {
    std::string_view n = keyName(code);
    if (n.empty())
      continue;
    EXPECT_EQ(keyFromName(n), code) << n;
    EXPECT_LT(code, kMaxKeys);
  }
  EXPECT_EQ(keyName(GLFW_KEY_MENU), "MENU");
}

TEST(InputScript, EveryEventForm) {
  auto s = parseOk("0 key W down\n"
                   "3 mouse 12.5 -4\n"
                   "4 button right down\n"
                   "5 wheel -1.5\n"
                   "6 button left up\n"
                   "7 key LEFT_SHIFT up\n");
  ASSERT_EQ(s.events.size(), 6u);
  EXPECT_EQ(s.events[0].type, ScriptEventType::Key);
  EXPECT_EQ(s.events[0].key, GLFW_KEY_W);
  EXPECT_TRUE(s.events[0].down);
  EXPECT_EQ(s.events[0].frame, 0u);
  EXPECT_EQ(s.events[1].type, ScriptEventType::Mouse);
  EXPECT_FLOAT_EQ(s.events[1].delta.x, 12.5f);
  EXPECT_FLOAT_EQ(s.events[1].delta.y, -4.0f);
  EXPECT_EQ(s.events[2].type, ScriptEventType::Button);
  EXPECT_EQ(s.events[2].button, MouseButton::Right);
  EXPECT_TRUE(s.events[2].down);
  EXPECT_EQ(s.events[3].type, ScriptEventType::Wheel);
  EXPECT_FLOAT_EQ(s.events[3].wheel, -1.5f);
  EXPECT_EQ(s.events[4].button, MouseButton::Left);
  EXPECT_FALSE(s.events[4].down);
  EXPECT_EQ(s.events[5].key, GLFW_KEY_LEFT_SHIFT);
  EXPECT_FALSE(s.events[5].down);
  EXPECT_EQ(s.events[5].line, 6);
  EXPECT_EQ(s.lastFrame(), 7u);
  EXPECT_EQ(s.source, "t.script");
}

TEST(InputScript, CommentsBlankLinesAndWhitespace) {
  auto s = parseOk("# a walk\n"
                   "\n"
                   "   \t\n"
                   "10 key A down   # trailing comment\n"
                   "\t11   mouse  1e1   2 #x\r\n"
                   "12 wheel 3#no space before the comment\n"
                   "#\n");
  ASSERT_EQ(s.events.size(), 3u);
  EXPECT_EQ(s.events[0].line, 4);
  EXPECT_EQ(s.events[1].line, 5);
  EXPECT_FLOAT_EQ(s.events[1].delta.x, 10.0f);
  EXPECT_FLOAT_EQ(s.events[2].wheel, 3.0f);
  EXPECT_TRUE(parseOk("").events.empty());
  EXPECT_TRUE(parseOk("# only a comment").events.empty());
}

TEST(InputScript, ErrorsNameFileAndLine) {
  EXPECT_EQ(parseError("0 key W down\n\n2 key FOO down\n"),
            "t.script:3: unknown key name 'FOO' (GLFW names without GLFW_KEY_, e.g. W, SPACE, LEFT_SHIFT)");
  EXPECT_EQ(parseError("# c\n1 button middle down\n"),
            "t.script:2: unknown button 'middle' (expected left or right)");
  EXPECT_EQ(parseError("-3 key W down"), "t.script:1: negative frame '-3'");
  EXPECT_EQ(parseError("x key W down"), "t.script:1: bad frame number 'x' (expected a non-negative integer)");
  EXPECT_EQ(parseError("1.5 key W down"),
            "t.script:1: bad frame number '1.5' (expected a non-negative integer)");
  EXPECT_EQ(parseError("1 key W sideways"), "t.script:1: expected down or up, got 'sideways'");
  EXPECT_EQ(parseError("1 button left pressed"), "t.script:1: expected down or up, got 'pressed'");
  EXPECT_EQ(parseError("1\n2 mouse 1 zz"),
            "t.script:1: missing event after the frame (expected key, mouse, button or wheel)");
  EXPECT_EQ(parseError("0 wheel 1\n1 mouse 1 zz"), "t.script:2: bad number 'zz' for mouse dy");
  EXPECT_EQ(parseError("1 mouse 1x 2"), "t.script:1: bad number '1x' for mouse dx");
  EXPECT_EQ(parseError("1 wheel nan"), "t.script:1: bad number 'nan' for wheel steps");
  EXPECT_EQ(parseError("1 wheel inf"), "t.script:1: bad number 'inf' for wheel steps");
  EXPECT_EQ(parseError("1 jump"), "t.script:1: unknown event 'jump' (expected key, mouse, button or wheel)");
  EXPECT_EQ(parseError("1 key W"), "t.script:1: too few fields, expected '<frame> key <NAME> down|up'");
  EXPECT_EQ(parseError("1 wheel 1 2"),
            "t.script:1: unexpected trailing text '2', expected '<frame> wheel <steps>'");
  EXPECT_EQ(parseError("99999999999999999999999 key W down"),
            "t.script:1: frame number out of range '99999999999999999999999'");
  // The first bad line is reported, even when later lines are bad too.
  EXPECT_EQ(parseError("0 key W down\r\n1 key W down\r\n2 key NOPE up\r\n3 key NOPE2 up\r\n").substr(0, 11),
            "t.script:3:");
}

TEST(InputScript, StableSortByFrame) {
  auto s = parseOk("5 key A down\n"
                   "2 key B down\n"
                   "5 key C down\n"
                   "2 key D down\n"
                   "0 wheel 1\n");
  ASSERT_EQ(s.events.size(), 5u);
  const int expectedKeys[] = {0, GLFW_KEY_B, GLFW_KEY_D, GLFW_KEY_A, GLFW_KEY_C};
  const int expectedLines[] = {5, 2, 4, 1, 3};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(s.events[i].line, expectedLines[i]) << i;
    if (i == 0) {
      EXPECT_EQ(s.events[i].type, ScriptEventType::Wheel);
    } else {
      EXPECT_EQ(s.events[i].key, expectedKeys[i]) << i;
    }
  }
}

TEST(InputScript, LoadFromFile) {
  auto path = terranaut::testing::outputDir() / "input_script_load.txt";
  {
    std::ofstream f(path);
    f << "1 key SPACE down\n2 key BAD down\n";
  }
  auto r = loadInputScript(path);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error,
            path.string() +
                ":2: unknown key name 'BAD' (GLFW names without GLFW_KEY_, e.g. W, SPACE, LEFT_SHIFT)");
  {
    std::ofstream f(path);
    f << "1 key SPACE down\n";
  }
  r = loadInputScript(path);
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_EQ(r.script.events.size(), 1u);
  EXPECT_EQ(r.script.events[0].key, GLFW_KEY_SPACE);

  auto missing = loadInputScript(terranaut::testing::outputDir() / "no_such_script.txt");
  EXPECT_FALSE(missing.ok());
  EXPECT_EQ(missing.error, (terranaut::testing::outputDir() / "no_such_script.txt").string() +
                               ": cannot read input script: file not found");
}

// Directories, devices and FIFOs are refused at once (/dev/zero used to be read until bad_alloc, a
// FIFO blocked forever); a file over the limit is refused before it is read.
TEST(InputScript, RefusesNonRegularAndHugeFiles) {
  EXPECT_EQ(loadInputScript("/dev/zero").error,
            "/dev/zero: cannot read input script: is a character device, not a regular file");
  const auto dir = terranaut::testing::outputDir();
  EXPECT_EQ(loadInputScript(dir).error,
            dir.string() + ": cannot read input script: is a directory, not a file");
  const auto fifo = dir / "input_script.fifo";
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(loadInputScript(fifo).error,
            fifo.string() + ": cannot read input script: is a FIFO, not a regular file");
  std::filesystem::remove(fifo);
  const auto big = dir / "input_script_big.txt";
  {
    std::ofstream f(big, std::ios::binary);
    f.seekp(std::streamoff(kMaxInputScriptBytes)); // sparse: one byte over the limit
    f.put('0');
  }
  EXPECT_EQ(loadInputScript(big).error,
            big.string() + ": cannot read input script: is 16777217 bytes, larger than the limit of 16 MiB");
  std::filesystem::remove(big);
}

// Tokens in messages are escaped and cut: a 1 MB token or raw binary never reaches stderr as is.
TEST(InputScript, ErrorsQuoteHostileTokensSafely) {
  const std::string e = parseError("0 key " + std::string(1 << 20, 'A') + " down\n");
  EXPECT_LT(e.size(), 300u) << e.substr(0, 300);
  EXPECT_NE(e.find("... (1048576 bytes)"), std::string::npos) << e.substr(0, 300);
  EXPECT_EQ(parseError(std::string("3 key LEFT_SH\0\x1b[2JIFT down\n", 27)),
            "t.script:1: unknown key name 'LEFT_SH\\x00\\x1b[2JIFT' (GLFW names without GLFW_KEY_, e.g. W, "
            "SPACE, LEFT_SHIFT)");
}

TEST(ScriptPlayer, AppliesEventsOfEachFrameWithEdges) {
  auto s = parseOk("1 key W down\n"
                   "1 mouse 3 4\n"
                   "1 mouse 1 -1\n"
                   "1 wheel 2\n"
                   "2 button left down\n"
                   "4 key W up\n"
                   "4 button left up\n"
                   "6 key E down\n");
  ScriptPlayer player(s);
  InputState st;

  EXPECT_EQ(player.apply(0, st), 0u);
  EXPECT_FALSE(st.down(GLFW_KEY_W));
  st.endFrame();

  EXPECT_EQ(player.apply(1, st), 4u);
  EXPECT_TRUE(st.down(GLFW_KEY_W));
  EXPECT_TRUE(st.pressed(GLFW_KEY_W));
  EXPECT_FLOAT_EQ(st.mouseDelta.x, 4.0f);
  EXPECT_FLOAT_EQ(st.mouseDelta.y, 3.0f);
  EXPECT_FLOAT_EQ(st.wheel, 2.0f);
  st.endFrame();

  EXPECT_EQ(player.apply(2, st), 1u);
  EXPECT_TRUE(st.down(GLFW_KEY_W));     // held
  EXPECT_FALSE(st.pressed(GLFW_KEY_W)); // edge only on its frame
  EXPECT_TRUE(st.button(MouseButton::Left));
  EXPECT_TRUE(st.buttonPressed[0]);
  EXPECT_FLOAT_EQ(st.mouseDelta.x, 0.0f);
  EXPECT_FLOAT_EQ(st.wheel, 0.0f);
  st.endFrame();

  EXPECT_EQ(player.apply(3, st), 0u);
  EXPECT_FALSE(st.buttonPressed[0]);
  st.endFrame();

  EXPECT_EQ(player.apply(4, st), 2u);
  EXPECT_FALSE(st.down(GLFW_KEY_W));
  EXPECT_TRUE(st.keysReleased[GLFW_KEY_W]);
  EXPECT_FALSE(st.button(MouseButton::Left));
  st.endFrame();
  EXPECT_FALSE(player.finished());

  // Frame 5 was skipped by the caller: frame 6's call still applies nothing twice and nothing lost.
  EXPECT_EQ(player.apply(6, st), 1u);
  EXPECT_TRUE(st.pressed(GLFW_KEY_E));
  EXPECT_TRUE(player.finished());
  EXPECT_EQ(player.apply(7, st), 0u);

  player.rewind();
  InputState fresh;
  EXPECT_EQ(player.apply(100, fresh), 8u);
  EXPECT_TRUE(fresh.down(GLFW_KEY_E));
  EXPECT_FALSE(fresh.down(GLFW_KEY_W));
}
