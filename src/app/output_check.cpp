// Output path checks. The directory is probed by creating (and removing) a unique file in it, which
// also catches read-only file systems and root on a read-only mount, where access(2) says yes.
#include "app/output_check.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

#include "io/message_text.h"

namespace terranaut::app {
namespace {

namespace fs = std::filesystem;

std::string shown(const std::string& path) {
  return "'" + io::printable(path) + "'";
}

// Same file: same inode when both exist, else the same normalised absolute path.
bool sameFile(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0)
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  std::error_code ea, eb;
  const fs::path pa = fs::weakly_canonical(fs::absolute(a, ea), ea),
                 pb = fs::weakly_canonical(fs::absolute(b, eb), eb);
  return !ea && !eb && pa == pb;
}

std::string checkOne(const NamedPath& out) {
  const fs::path p(out.path);
  const std::string head = out.flag + " " + shown(out.path) + ": ";
  if (p.filename().empty() || p.filename() == "." || p.filename() == "..")
    return head + "not a file name";
  struct stat st {};
  if (::stat(out.path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode))
      return head + "is a directory";
    if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode))
      return head + "is a device, not a file";
    return head + "exists and is not a regular file";
  }
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (::stat(dir.c_str(), &st) != 0)
    return head + "directory " + shown(dir.string()) + " does not exist";
  if (!S_ISDIR(st.st_mode))
    return head + shown(dir.string()) + " is not a directory";
  std::string probe = (dir / ".terranaut-probe-XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0)
    return head + "cannot create files in " + shown(dir.string()) + ": " + std::strerror(errno);
  ::close(fd);
  ::unlink(probe.c_str());
  return {};
}

// --load X --save X continues a game in place: the save replaces the file by rename only after the load
// has read it at start-up (src/io/atomic_write.h), so this one pair may share a file.
bool mayShare(const NamedPath& out, const NamedPath& in) {
  return out.flag == "--save" && in.flag == "--load";
}

} // namespace

std::vector<NamedPath> outputPaths(const Options& o) {
  return {{"--screenshot", o.screenshot},
          {"--dump-state", o.dumpState},
          {"--trace", o.trace},
          {"--export-mesh", o.exportMesh},
          {"--export-density", o.exportDensity},
          {"--dump-graph", o.dumpGraph},
          {"--record", o.record},
          {"--save", o.save}};
}

std::vector<NamedPath> inputPaths(const Options& o) {
  return {{"--script", o.script},
          {"--view-model", o.viewModel},
          {"--astronaut", o.astronaut},
          {"--timedemo", o.timedemo},
          {"--load", o.load}};
}

std::string checkOutputPaths(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& out = outputs[i];
    if (out.path.empty())
      continue;
    if (std::string e = checkOne(out); !e.empty())
      return e;
    for (std::size_t k = 0; k < i; ++k)
      if (!outputs[k].path.empty() && sameFile(outputs[k].path, out.path))
        return outputs[k].flag + " and " + out.flag + " name the same file " + shown(out.path);
    for (const NamedPath& in : inputs)
      if (!in.path.empty() && !mayShare(out, in) && sameFile(in.path, out.path))
        return out.flag + " " + shown(out.path) + " is the input of " + in.flag +
               " (it would be overwritten)";
  }
  return {};
}

} // namespace terranaut::app
