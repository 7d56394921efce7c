// Saves on disk: the durable writer under kill -9 (200 random kill points: the file is always the old or
// the new complete save), a full disk (a 64 KiB tmpfs where mounting is permitted, and RLIMIT_FSIZE
// always), a read-only directory, the data-directory rule, the autosave timer, and --load's refusals.
#include "app/atomic_file.h"
#include "app/save_slots.h"
#include "common/test_paths.h"
#include "game/save_file.h"
#include "game/save_game.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <functional>
#include <random>
#include <sched.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace terranaut;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path p = terranaut::testing::outputDir() / "saves" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::vector<std::byte> readAll(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::vector<char> c((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::vector<std::byte> b(c.size());
  std::memcpy(b.data(), c.data(), c.size());
  return b;
}

// A valid save whose payload does not compress (random words): 128 KiB at grid 32.
std::vector<std::byte> noisySave(std::uint32_t seed) {
  game::SaveHeader h;
  h.grid = 32;
  h.seed = seed;
  h.position = {0, 0, 21};
  h.cameraDistance = 7;
  h.brushRadius = 3;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-30.0f, 40.0f);
  std::vector<std::uint32_t> w(32 * 32 * 32);
  for (auto& x : w)
    x = std::bit_cast<std::uint32_t>(u(rng));
  return game::serialiseSave(h, w);
}

int tempFilesIn(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos)
      ++n;
  return n;
}

// Runs fn in a forked child (its own mount namespace when it asks for one); the child's exit code and
// the one line it writes to the pipe come back. 77 = skipped.
struct ChildResult {
  int code = -1;
  std::string message;
};
ChildResult inChild(const std::function<int(std::string&)>& fn) {
  int fds[2];
  if (::pipe(fds) != 0)
    return {-1, "pipe failed"};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    std::string msg;
    const int code = fn(msg);
    (void)!::write(fds[1], msg.data(), msg.size());
    ::_exit(code);
  }
  ::close(fds[1]);
  ChildResult r;
  char buf[512];
  ssize_t n;
  while ((n = ::read(fds[0], buf, sizeof buf)) > 0)
    r.message.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

// A private mount namespace with a small tmpfs at dir; false (and why) where mounting is not permitted.
bool mountTmpfs(const fs::path& dir, const char* options, std::string& why) {
  if (::unshare(CLONE_NEWNS) != 0) {
    why = std::string("unshare(CLONE_NEWNS): ") + std::strerror(errno);
    return false;
  }
  if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
      ::mount("tmpfs", dir.c_str(), "tmpfs", 0, options) != 0) {
    why = std::string("mount tmpfs: ") + std::strerror(errno);
    return false;
  }
  return true;
}

// The shared check after a refused write: an error naming the path, the old save intact, no temp left.
int checkRefused(bool ok, const std::string& err, const fs::path& path, const std::vector<std::byte>& old,
                 const char* expectErrno, std::string& msg) {
  if (ok)
    return msg = "the write succeeded", 1;
  if (err.find(path.string()) == std::string::npos || err.find(expectErrno) == std::string::npos)
    return msg = "unexpected error: " + err, 2;
  if (readAll(path) != old)
    return msg = "the old save changed", 3;
  if (tempFilesIn(path.parent_path()) != 0)
    return msg = "a temporary file was left behind", 4;
  msg = err;
  return 0;
}

} // namespace

TEST(AtomicFile, WritesReplacesAndLeavesNoTemporary) {
  const fs::path dir = freshDir("atomic");
  const auto a = noisySave(1), b = noisySave(2);
  std::string err;
  ASSERT_TRUE(app::writeFileDurable(dir / "s.tnsave", a, &err)) << err;
  ASSERT_TRUE(app::writeFileDurable(dir / "s.tnsave", b, &err)) << err;
  EXPECT_EQ(readAll(dir / "s.tnsave"), b);
  EXPECT_EQ(tempFilesIn(dir), 0);
  EXPECT_FALSE(app::writeFileDurable(dir / "missing" / "s.tnsave", a, &err));
  EXPECT_EQ(err, "cannot write " + (dir / "missing" / "s.tnsave").string() +
                     ": create temporary: No such file or directory");
}

TEST(AtomicFile, KillNineMidSaveLeavesTheOldOrTheNewSave) {
  // kill -9 is a process crash, not a power cut: the page cache survives it, so a RAM-backed directory
  // tests the same guarantee while keeping fsync from dominating the test time.
  fs::path dir = freshDir("kill9");
  std::error_code ec;
  if (fs::is_directory("/dev/shm", ec)) {
    const fs::path shm = fs::path("/dev/shm") / ("terranaut-kill9-" + std::to_string(::getpid()));
    if (fs::create_directories(shm, ec) || fs::is_directory(shm, ec))
      dir = shm;
  }
  const fs::path path = dir / "s.tnsave";
  const std::vector<std::byte> images[2] = {noisySave(10), noisySave(11)};
  // Kill points spread over about three saves' time, however fast this disk's fsync is.
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 4; ++i)
    ASSERT_TRUE(app::writeFileDurable(path, images[0]));
  const auto perSaveUs =
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0).count() /
      4;
  const auto windowUs = static_cast<std::uint32_t>(std::clamp<long long>(3 * perSaveUs, 200, 20000));
  std::mt19937 rng(42);
  int sawNew = 0, sawOld = 0;
  for (int round = 0; round < 200; ++round) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      for (int i = 1;; ++i)
        app::writeFileDurable(path, images[i % 2]);
    }
    ::usleep(static_cast<useconds_t>(rng() % windowUs)); // kills land in every phase of a save
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    const auto now = readAll(path);
    const auto parsed = game::parseSave(now);
    ASSERT_TRUE(parsed.ok()) << "round " << round << ": " << parsed.error;
    ASSERT_TRUE(now == images[0] || now == images[1]) << "round " << round;
    sawNew += now == images[1];
    sawOld += now == images[0];
  }
  std::printf("kill -9 in %s: 200 rounds ended on image A %d times, B %d times (one save ~%lld us)\n",
              dir.c_str(), sawOld, sawNew, static_cast<long long>(perSaveUs));
  EXPECT_GT(sawNew, 0) << "the child never completed a save: the test did not exercise anything";
  EXPECT_GT(sawOld, 0);
  for (const auto& e : fs::directory_iterator(dir))
    fs::remove(e.path()); // killed writers' temporaries
  if (dir.string().rfind("/dev/shm/", 0) == 0)
    fs::remove(dir);
}

TEST(AtomicFile, FullDiskFileSizeLimitKeepsTheOldSave) {
  const fs::path dir = freshDir("fsize");
  const fs::path path = dir / "s.tnsave";
  const auto old = noisySave(3);
  ASSERT_TRUE(app::writeFileDurable(path, std::span(old).first(4096)));
  const auto r = inChild([&](std::string& msg) {
    std::signal(SIGXFSZ, SIG_IGN); // else the kernel kills the writer instead of failing write()
    rlimit lim{64 * 1024, 64 * 1024};
    if (::setrlimit(RLIMIT_FSIZE, &lim) != 0)
      return msg = "setrlimit failed", 9;
    std::string err;
    const bool ok = app::writeFileDurable(path, old, &err);
    return checkRefused(ok, err, path, std::vector<std::byte>(old.begin(), old.begin() + 4096),
                        "File too large", msg);
  });
  EXPECT_EQ(r.code, 0) << r.message;
  std::printf("refused: %s\n", r.message.c_str());
}

TEST(AtomicFile, FullTmpfsKeepsTheOldSave) {
  const fs::path dir = freshDir("tmpfs");
  const auto r = inChild([&](std::string& msg) {
    if (!mountTmpfs(dir, "size=64k", msg))
      return 77;
    const fs::path path = dir / "s.tnsave";
    const auto old = noisySave(4);
    const std::vector<std::byte> small(old.begin(), old.begin() + 8192);
    if (!app::writeFileDurable(path, small))
      return msg = "the small write failed", 8;
    std::string err;
    const bool ok = app::writeFileDurable(path, old, &err); // 128 KiB into 64 KiB
    return checkRefused(ok, err, path, small, "No space left on device", msg);
  });
  if (r.code == 77)
    GTEST_SKIP() << "cannot mount a tmpfs here (" << r.message
                 << "); RLIMIT_FSIZE test covers ENOSPC-like failure";
  EXPECT_EQ(r.code, 0) << r.message;
}

TEST(AtomicFile, ReadOnlyDirectoryKeepsTheOldSave) {
  const fs::path dir = freshDir("readonly");
  const auto r = inChild([&](std::string& msg) {
    const fs::path path = dir / "s.tnsave";
    const auto old = noisySave(5);
    const bool root = ::geteuid() == 0;
    // As root chmod does not stop writes, so the directory becomes a tmpfs remounted read-only.
    if (root && !mountTmpfs(dir, "size=1m", msg))
      return 77;
    if (!app::writeFileDurable(path, old))
      return msg = "the first write failed", 8;
    if (root ? ::mount(nullptr, dir.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr) != 0
             : ::chmod(dir.c_str(), 0555) != 0)
      return msg = std::string("making the directory read-only: ") + std::strerror(errno), 77;
    std::string err;
    const bool ok = app::writeFileDurable(path, noisySave(6), &err);
    const int code =
        checkRefused(ok, err, path, old, root ? "Read-only file system" : "Permission denied", msg);
    if (!root)
      ::chmod(dir.c_str(), 0755);
    return code;
  });
  if (r.code == 77)
    GTEST_SKIP() << "cannot make a read-only directory as root here: " << r.message;
  EXPECT_EQ(r.code, 0) << r.message;
}

TEST(SaveSlots, DataDirectoryFollowsXdgThenHome) {
  static const char* xdg;
  static const char* home;
  auto env = [](const char* n) -> const char* {
    return std::string(n) == "XDG_DATA_HOME" ? xdg : std::string(n) == "HOME" ? home : nullptr;
  };
  xdg = "/x/data", home = "/home/a";
  EXPECT_EQ(app::defaultDataDirectory(env), fs::path("/x/data/terranaut"));
  xdg = "relative/is/ignored";
  EXPECT_EQ(app::defaultDataDirectory(env), fs::path("/home/a/.local/share/terranaut"));
  xdg = nullptr;
  EXPECT_EQ(app::defaultDataDirectory(env), fs::path("/home/a/.local/share/terranaut"));
  home = nullptr;
  EXPECT_EQ(app::defaultDataDirectory(env), fs::path());
}

TEST(SaveSlots, AutosaveAfterSixtySecondsOfUnsavedEditing) {
  app::AutosaveTimer t;
  t.saved(5);
  const double dt = 1.0 / 60.0;
  for (int i = 0; i < 10000; ++i)
    ASSERT_FALSE(t.step(5, dt)); // nothing changed: never due
  int due = -1;
  for (int i = 0; i < 4000 && due < 0; ++i)
    if (t.step(6, dt))
      due = i;
  EXPECT_NEAR(due, 3600, 1); // 60 s of 60 Hz steps after the first unsaved change
  t.saved(6);
  EXPECT_FALSE(t.step(6, dt));
  EXPECT_FALSE(t.unsaved(6));
  EXPECT_TRUE(t.unsaved(7));
}

TEST(SaveSlots, SaveAndLoadThroughFilesAndRefusals) {
  const fs::path dir = freshDir("slots");
  game::SimOptions o;
  o.grid = 32;
  o.seed = 3;
  game::Simulation sim(o);
  sim.density().edit(sim.controller().state().position, 3.0f, 5.0f);
  const auto saved = app::saveGameFile(sim, dir / "sub" / "a.tnsave", true);
  ASSERT_TRUE(saved.ok) << saved.message;
  EXPECT_EQ(saved.checksum, game::storedChecksum(readAll(dir / "sub" / "a.tnsave")));
  const std::vector<float> edited = sim.density().data();
  sim.regenerate();
  const auto loaded = app::loadGameFile(sim, dir / "sub" / "a.tnsave");
  ASSERT_TRUE(loaded.ok) << loaded.message;
  EXPECT_EQ(sim.density().data(), edited);

  // Every refusal names the file, and the game stays as it is.
  auto bytes = readAll(dir / "sub" / "a.tnsave");
  bytes.resize(bytes.size() / 2);
  std::ofstream(dir / "half.tnsave", std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  sim.regenerate();
  const std::vector<float> now = sim.density().data();
  for (const char* name : {"half.tnsave", "missing.tnsave", "sub"}) {
    const auto r = app::loadGameFile(sim, dir / name);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.message.rfind("cannot load " + (dir / name).string() + ": ", 0), 0u) << r.message;
    EXPECT_EQ(r.message.find('\n'), std::string::npos);
  }
  EXPECT_EQ(sim.density().data(), now);
  EXPECT_FALSE(app::saveGameFile(sim, dir / "no" / "dir.tnsave", false).ok);
}
