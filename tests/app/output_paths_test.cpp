// End-to-end checks of output handling: every output path is checked before the run (exit 2 at
// once), write errors are detected (also on stdout), a planted link is never written through, and
// JSON outputs survive paths that are not UTF-8.
#include "common/test_paths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

namespace tt = terranaut::testing;
namespace fs = std::filesystem;

namespace {
int run(const std::string& args, std::string* out) {
  return tt::runCommand(tt::terranautBinary() + " " + args, out);
}
fs::path dir() {
  const fs::path p = tt::outputDir() / "output_paths";
  fs::create_directories(p);
  return p;
}
// A pattern-scene run: fast, and it writes every kind of output the checks care about.
const std::string kRun = "--headless --backend egl --scene pattern --size 32x32 --frames 1 ";
} // namespace

TEST(OutputPaths, BadOutputPathsExitTwoBeforeTheRun) {
  std::string out;
  EXPECT_EQ(run(kRun + "--screenshot " + (dir() / "missing/x.png").string(), &out), 2);
  EXPECT_NE(out.find("--screenshot '" + (dir() / "missing/x.png").string() + "': directory '" +
                     (dir() / "missing").string() + "' does not exist"),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("backend"), std::string::npos) << "the run started: " << out;
  fs::create_directories(dir() / "adir");
  EXPECT_EQ(run(kRun + "--dump-state " + (dir() / "adir").string(), &out), 2);
  EXPECT_NE(out.find("is a directory"), std::string::npos) << out;
  // Used to replace the device node with a regular file when run as root.
  EXPECT_EQ(run(kRun + "--screenshot /dev/null", &out), 2);
  EXPECT_NE(out.find("--screenshot '/dev/null': is a device, not a file"), std::string::npos) << out;
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  const std::string same = (dir() / "same.json").string();
  EXPECT_EQ(run(kRun + "--trace " + same + " --dump-state " + same, &out), 2);
  EXPECT_NE(out.find("--dump-state and --trace name the same file"), std::string::npos) << out;
  const std::string script = (dir() / "input.txt").string();
  std::ofstream(script) << "0 key W down\n";
  EXPECT_EQ(run(kRun + "--script " + script + " --screenshot " + (dir() / "." / "input.txt").string(), &out),
            2);
  EXPECT_NE(out.find("is the input of --script"), std::string::npos) << out;
  EXPECT_EQ(run("--size 16384x16384 --headless", &out), 2);
  EXPECT_NE(out.find("more than the limit of 33177600"), std::string::npos) << out;
}

// --save is written only at the end of a game run, so a bad path used to surface after all of it.
TEST(OutputPaths, BadSavePathExitsTwoBeforeTheRun) {
  std::string out;
  const std::string missing = (dir() / "nosuchdir/game.sav").string();
  EXPECT_EQ(run(kRun + "--save " + missing, &out), 2);
  EXPECT_NE(
      out.find("--save '" + missing + "': directory '" + (dir() / "nosuchdir").string() + "' does not exist"),
      std::string::npos)
      << out;
  EXPECT_EQ(out.find("backend"), std::string::npos) << "the run started: " << out;
  fs::create_directories(dir() / "savedir");
  EXPECT_EQ(run(kRun + "--save " + (dir() / "savedir").string(), &out), 2);
  EXPECT_NE(out.find("--save '" + (dir() / "savedir").string() + "': is a directory"), std::string::npos)
      << out;
  const fs::path ro = dir() / "readonly";
  fs::create_directories(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  if (::geteuid() != 0) { // root may create files in a read-only directory
    EXPECT_EQ(run(kRun + "--save " + (ro / "game.sav").string(), &out), 2);
    EXPECT_NE(out.find("--save '" + (ro / "game.sav").string() + "': cannot create files in"),
              std::string::npos)
        << out;
  }
  fs::permissions(ro, fs::perms::owner_all);
  const std::string same = (dir() / "same.sav").string();
  EXPECT_EQ(run(kRun + "--save " + same + " --screenshot " + same, &out), 2);
  EXPECT_NE(out.find("--screenshot and --save name the same file"), std::string::npos) << out;
  const std::string script = (dir() / "save_input.txt").string();
  std::ofstream(script) << "0 key W down\n";
  EXPECT_EQ(run(kRun + "--script " + script + " --save " + script, &out), 2);
  EXPECT_NE(out.find("--save '" + script + "' is the input of --script"), std::string::npos) << out;
  // A --load file is an input of the other outputs, but --save may write it back (atomic rename).
  const std::string loaded = (dir() / "loaded.sav").string();
  std::ofstream(loaded) << "not read: the check refuses first";
  EXPECT_EQ(run(kRun + "--load " + loaded + " --screenshot " + loaded, &out), 2);
  EXPECT_NE(out.find("--screenshot '" + loaded + "' is the input of --load"), std::string::npos) << out;
}

TEST(OutputPaths, SaveMayWriteBackItsOwnLoadFile) {
  const std::string game = "XDG_DATA_HOME=" + (dir() / "xdg").string() + " " + tt::terranautBinary() +
                           " --headless --backend egl --size 32x32 --noclouds --grid 32 --frames 1 ";
  const fs::path file = dir() / "inplace.tnsave";
  fs::remove(file);
  std::string out;
  ASSERT_EQ(tt::runCommand(game + "--save " + file.string(), &out), 0) << out;
  struct stat before {};
  ASSERT_EQ(::stat(file.c_str(), &before), 0);
  ASSERT_EQ(tt::runCommand(game + "--load " + file.string() + " --save " + file.string(), &out), 0) << out;
  struct stat after {};
  ASSERT_EQ(::stat(file.c_str(), &after), 0);
  EXPECT_NE(after.st_ino, before.st_ino) << "the save renames a new file into place";
  EXPECT_EQ(tt::runCommand(game + "--load " + file.string(), &out), 0) << "the rewritten save loads: " << out;
}

TEST(OutputPaths, StdoutWriteErrorsAreDetected) {
  std::string out;
  // --gl-info > /dev/full used to exit 0.
  EXPECT_EQ(tt::runCommand("(" + tt::terranautBinary() + " --gl-info --backend egl > /dev/full)", &out), 3);
  EXPECT_NE(out.find("cannot write to standard output: No space left on device"), std::string::npos) << out;
  EXPECT_EQ(tt::runCommand("(" + tt::terranautBinary() + " --help > /dev/full)", &out), 3);
}

TEST(OutputPaths, PlantedLinksAreNeverWrittenThrough) {
  const fs::path victim = dir() / "victim.txt", png = dir() / "linked.png";
  std::ofstream(victim) << "keep";
  for (const fs::path& link : {png, fs::path(png.string() + ".tmp")}) {
    fs::remove(png);
    fs::remove(fs::path(png.string() + ".tmp"));
    fs::create_symlink(victim, link);
    std::string out;
    ASSERT_EQ(run(kRun + "--screenshot " + png.string(), &out), 0) << out;
    std::ifstream in(victim);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "keep") << link;
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(png))) << "the output replaces the link itself";
  }
  for (const auto& e : fs::directory_iterator(dir()))
    EXPECT_EQ(e.path().filename().string().rfind(".linked.png.", 0), std::string::npos)
        << "temporary left: " << e.path();
}

TEST(OutputPaths, JsonOutputsSurviveNonUtf8Paths) {
  // A --view-model path that is not UTF-8 used to abort in --dump-state after the PNG was written.
  const fs::path model = dir() / "astro\xff\xfe.glb";
  fs::copy_file(tt::sourceDir() / "assets/astronaut.glb", model, fs::copy_options::overwrite_existing);
  const fs::path state = dir() / "vm_state.json", trace = dir() / "vm_trace.jsonl", png = dir() / "vm.png";
  for (const fs::path& p : {state, trace, png})
    fs::remove(p);
  std::string out;
  ASSERT_EQ(run("--headless --backend egl --size 48x48 --frames 2 --view-model '" + model.string() +
                    "' --dump-state " + state.string() + " --trace " + trace.string() + " --screenshot " +
                    png.string(),
                &out),
            0)
      << out;
  std::ifstream s(state), t(trace);
  EXPECT_FALSE(nlohmann::json::parse(s, nullptr, false).is_discarded());
  std::string line;
  int lines = 0;
  while (std::getline(t, line)) {
    EXPECT_FALSE(nlohmann::json::parse(line, nullptr, false).is_discarded()) << line;
    ++lines;
  }
  EXPECT_EQ(lines, 2);
  EXPECT_TRUE(fs::exists(png));
}
