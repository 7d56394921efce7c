// Issue 18 end to end: a scripted window session recorded under Xvfb replays headless to the same state
// and image; recordings from another grid warn, truncated ones are refused with file:line; unwritable
// outputs fail at start; F6 start/stop; --screenshot-every + contact_sheet; --timedemo; --hud-profiler.
#include "app/image_io.h"
#include "common/game_run.h"
#include "common/test_paths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
namespace tt = terranaut::testing;
using nlohmann::json;

namespace {
fs::path out(const std::string& name) {
  return tt::outputFile("record", name);
}
std::string bin() {
  return tt::terranautBinary();
}
std::string sessionScript() {
  return tt::scriptPath("record_session.txt");
}
// Small and cheap: the image equality is what matters, not the picture.
const std::string kCommon = " --size 128x72 --nohud --noclouds ";
bool haveXvfb() {
  return tt::runCommand("command -v xvfb-run") == 0;
}

void expectSameState(const json& a, const json& b) {
  EXPECT_EQ(a["state_hash"], b["state_hash"]);
  EXPECT_EQ(a["density"]["xxh64"], b["density"]["xxh64"]);
  EXPECT_EQ(a["astronaut"]["position"], b["astronaut"]["position"]);
  EXPECT_EQ(a["camera"]["position"], b["camera"]["position"]);
  EXPECT_EQ(a["brush"], b["brush"]);
  EXPECT_EQ(a["frame"], b["frame"]);
}
} // namespace

TEST(RecordReplay, ScriptedWindowSessionReplaysHeadlessToTheSameStateAndImage) {
  if (!haveXvfb())
    GTEST_SKIP() << "xvfb-run not installed";
  const fs::path rec = out("window.rec.txt"), winState = out("window.json"), winPng = out("window.png");
  fs::remove(rec);
  std::string log;
  ASSERT_EQ(tt::runCommand("xvfb-run -a -s '-screen 0 640x480x24' " + bin() + " --backend glfw" + kCommon +
                               "--frames 72 --script " + sessionScript() + " --record " + rec.string() +
                               " --dump-state " + winState.string() + " --screenshot " + winPng.string(),
                           &log),
            0)
      << log;
  const json win = tt::readJson(winState);
  ASSERT_EQ(win["backend"], "glfw") << "the session must come from the window path";
  EXPECT_EQ(win["gl_debug_errors"], 0);
  EXPECT_GT(win["march_count"].get<int>(), 5) << "the session sculpts";
  const std::string text = tt::readFile(rec);
  EXPECT_EQ(text.rfind("# terranaut recording 1\n", 0), 0u) << text.substr(0, 200);
  for (const char* field :
       {"# build: ", "# seed: 1", "# grid: 64", "# quality: low", "# size: 128x72", "# backend: glfw"})
    EXPECT_NE(text.find(field), std::string::npos) << field;
  EXPECT_NE(text.find("# end: frames 72 events "), std::string::npos);
  EXPECT_NE(text.find("state_hash " + win["state_hash"].get<std::string>()), std::string::npos);

  // Headless, same backend (a hidden GLFW window under Xvfb) and EGL: frames come from the recording.
  for (const std::string backend : {"glfw", "egl"}) {
    const fs::path st = out("replay_" + backend + ".json"), png = out("replay_" + backend + ".png");
    const std::string wrap = backend == "glfw" ? "xvfb-run -a " : "";
    ASSERT_EQ(tt::runCommand(wrap + bin() + " --headless --backend " + backend + kCommon + "--script " +
                                 rec.string() + " --dump-state " + st.string() + " --screenshot " +
                                 png.string(),
                             &log),
              0)
        << log;
    EXPECT_NE(log.find("replay matches the recording"), std::string::npos) << log;
    EXPECT_EQ(log.find("warning"), std::string::npos) << log;
    const json replay = tt::readJson(st);
    EXPECT_EQ(replay["frames"], 72);
    EXPECT_EQ(replay["gl_debug_errors"], 0);
    expectSameState(win, replay);
    auto a = terranaut::app::readPng(winPng), b = terranaut::app::readPng(png);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->rgba, b->rgba) << backend << ": the replay's last frame differs from the window's";
  }
}

TEST(RecordReplay, HeadlessRecordingReplaysAndOtherGridWarns) {
  const fs::path rec = out("headless.rec.txt"), a = out("headless_a.json"), b = out("headless_b.json");
  std::string log;
  ASSERT_EQ(tt::runCommand(bin() + " --headless --backend egl --grid 32" + kCommon + "--frames 40 --script " +
                               sessionScript() + " --record " + rec.string() + " --dump-state " + a.string(),
                           &log),
            0)
      << log;
  ASSERT_EQ(tt::runCommand(bin() + " --headless --backend egl --grid 32" + kCommon + "--script " +
                               rec.string() + " --dump-state " + b.string(),
                           &log),
            0)
      << log;
  EXPECT_NE(log.find("replay matches the recording"), std::string::npos) << log;
  expectSameState(tt::readJson(a), tt::readJson(b));
  // Another grid: replays, one warning naming the difference, and the hash check says it diverged.
  ASSERT_EQ(tt::runCommand(
                bin() + " --headless --backend egl --grid 40" + kCommon + "--script " + rec.string(), &log),
            0)
      << log;
  EXPECT_NE(log.find("warning: " + rec.string() + " was recorded with grid 32 (this run 40)"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("diverged"), std::string::npos) << log;
}

TEST(RecordReplay, TruncatedRecordingIsRefusedWithFileAndLine) {
  const fs::path rec = out("cut_source.rec.txt"), cut = out("cut.rec.txt");
  std::string log;
  ASSERT_EQ(tt::runCommand(bin() + " --headless --backend egl --grid 32" + kCommon + "--frames 30 --script " +
                               sessionScript() + " --record " + rec.string(),
                           &log),
            0)
      << log;
  const std::string text = tt::readFile(rec);
  const std::size_t endLine = text.rfind("# end:");
  ASSERT_NE(endLine, std::string::npos);
  std::ofstream(cut, std::ios::binary) << text.substr(0, endLine); // cut just before the end line
  const int lines =
      static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(endLine), '\n'));
  EXPECT_EQ(tt::runCommand(bin() + " --headless --backend egl --grid 32 --script " + cut.string(), &log), 3);
  EXPECT_NE(log.find(cut.string() + ":" + std::to_string(lines) + ": truncated recording"), std::string::npos)
      << log;
  std::ofstream(cut, std::ios::binary) << text.substr(0, text.size() - 9); // cut inside the end line
  EXPECT_EQ(tt::runCommand(bin() + " --headless --backend egl --grid 32 --script " + cut.string(), &log), 3);
  EXPECT_NE(log.find(cut.string() + ":" + std::to_string(lines + 1) + ": truncated recording"),
            std::string::npos)
      << log;
}

TEST(RecordReplay, UnwritableOutputsFailAtStartWithExitTwo) {
  std::string log;
  const fs::path never = out("never.json");
  fs::remove(never);
  EXPECT_EQ(tt::runCommand(bin() + " --headless --frames 2 --record /nonexistent/dir/rec.txt --dump-state " +
                               never.string(),
                           &log),
            2);
  EXPECT_NE(log.find("--record"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(never));
  EXPECT_EQ(tt::runCommand(bin() + " --headless --frames 2 --screenshot-every 1 /nonexistent/dir", &log), 2);
  EXPECT_EQ(tt::runCommand(bin() + " --headless --screenshot-every 0 " + out("").string(), &log), 2);
  EXPECT_EQ(tt::runCommand(bin() + " --headless --screenshot-every 3", &log), 2);
}

TEST(RecordReplay, F6StopsAndStartsRecordings) {
  const fs::path dir = out("f6");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "f6.txt")
      << "0 key W down\n10 key F6 down\n11 key F6 up\n20 key F6 down\n21 key F6 up\n";
  std::string log;
  ASSERT_EQ(tt::runCommand(bin() + " --headless --backend egl --grid 32" + kCommon + "--frames 30 --script " +
                               (dir / "f6.txt").string() + " --record " + (dir / "s.txt").string(),
                           &log),
            0)
      << log;
  const std::string first = tt::readFile(dir / "s.txt"), second = tt::readFile(dir / "s-2.txt");
  EXPECT_NE(first.find("# end: frames 10 events 1 "), std::string::npos) << first; // F6 at 10 stopped it
  EXPECT_NE(second.find("# rec_from: 20"), std::string::npos) << second; // F6 at 20 started the next
  EXPECT_NE(second.find("# end: frames 30 events 1 "), std::string::npos) << second;
  EXPECT_EQ(second.find("F6"), std::string::npos);
}

TEST(RecordReplay, ScreenshotEveryWritesNumberedFramesAndAContactSheet) {
  const fs::path dir = out("every");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string log;
  ASSERT_EQ(tt::runCommand(
                bin() + " --headless --backend egl --grid 32 --size 64x36 --frames 7 --screenshot-every 3 " +
                    dir.string(),
                &log),
            0)
      << log;
  EXPECT_TRUE(fs::exists(dir / "frame_000003.png"));
  EXPECT_TRUE(fs::exists(dir / "frame_000006.png"));
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir))
    files += e.path().extension() == ".png";
  EXPECT_EQ(files, 2) << "no other files (no temporaries)";
  const fs::path sheet = out("sheet.png");
  fs::remove(sheet);
  ASSERT_EQ(tt::runCommand((fs::path(bin()).parent_path() / "contact_sheet").string() + " " + sheet.string() +
                               " " + dir.string() + " --columns 2",
                           &log),
            0)
      << log;
  auto img = terranaut::app::readPng(sheet);
  ASSERT_TRUE(img);
  EXPECT_EQ(img->width, 2 * 64 + 3 * 4);
  EXPECT_EQ(img->height, 36 + 2 * 4);
}

TEST(RecordReplay, TimedemoPrintsASummaryLineAndJson) {
  const fs::path stdoutFile = out("timedemo.txt");
  std::string log;
  ASSERT_EQ(tt::runCommand(bin() + " --timedemo " + sessionScript() +
                               " --backend egl --grid 32 --size 96x54 --frames 12 > " + stdoutFile.string(),
                           &log),
            0)
      << log;
  std::istringstream lines(
      tt::readFile(stdoutFile)); // stdout and stderr: find the summary, the JSON follows it
  std::string summary, js;
  while (std::getline(lines, summary) && summary.rfind("timedemo:", 0) != 0) {
  }
  std::getline(lines, js);
  EXPECT_EQ(summary.rfind("timedemo: 12 frames in ", 0), 0u) << summary;
  EXPECT_NE(summary.find("slowest passes"), std::string::npos) << summary;
  const json j = json::parse(js);
  EXPECT_EQ(j["frames"], 12);
  EXPECT_EQ(j["frame_ms"]["samples"], 12);
  EXPECT_GT(j["frame_ms"]["median"].get<double>(), 0.0);
  EXPECT_GE(j["frame_ms"]["p95"].get<double>(), j["frame_ms"]["median"].get<double>());
  ASSERT_FALSE(j["slowest_passes"].empty());
  EXPECT_TRUE(j["passes"].contains("GBuffer"));
  EXPECT_GT(j["passes"]["GBuffer"]["gpu_samples"].get<int>(), 0) << "passes are timed during a timedemo";
}

TEST(RecordReplay, HeadlessImagesShowTheProfilerOnlyWhenAsked) {
  const fs::path plain = out("prof_off.png"), f3 = out("prof_f3.png"), on = out("prof_on.png");
  const fs::path f3Script = out("f3.txt");
  std::ofstream(f3Script) << "0 key F3 down\n1 key F3 up\n";
  const std::string args =
      " --headless --backend egl --grid 32 --size 320x180 --frames 3 --noclouds --screenshot ";
  std::string log;
  ASSERT_EQ(tt::runCommand(bin() + args + plain.string(), &log), 0) << log;
  ASSERT_EQ(tt::runCommand(bin() + args + f3.string() + " --script " + f3Script.string(), &log), 0) << log;
  ASSERT_EQ(tt::runCommand(bin() + args + on.string() + " --hud-profiler", &log), 0) << log;
  auto a = terranaut::app::readPng(plain), b = terranaut::app::readPng(f3), c = terranaut::app::readPng(on);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(a->rgba, b->rgba) << "F3 in a headless script must not add the overlay";
  // The overlay sits top right: many pixels there change.
  int changed = 0;
  for (int y = 8; y < 120; ++y)
    for (int x = 170; x < 312; ++x)
      changed += a->pixel(x, y)[0] != c->pixel(x, y)[0];
  EXPECT_GT(changed, 2000);
}
