// writeFileAtomic / OutputBatch. The temporary is ".<name>.XXXXXX" beside the target so the rename
// stays on one file system; write() is looped (short writes) and ENOSPC/EIO surface from write,
// fsync or close, whichever reports them first.
#include "io/atomic_write.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace terranaut::io {
namespace {

thread_local OutputBatch* t_batch = nullptr;

bool fail(std::string* error, const std::filesystem::path& path, const char* what, int err) {
  if (error)
    *error = "cannot write " + path.string() + ": " + what + ": " + std::strerror(err);
  return false;
}

void syncDirectory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd); // best effort: some file systems refuse fsync on directories
    ::close(fd);
  }
}

mode_t currentUmask() {
  static const mode_t mask = [] {
    const mode_t m = ::umask(0);
    ::umask(m);
    return m;
  }();
  return mask;
}

// Writes bytes to a fresh temporary next to path; returns its name, or empty with *error set.
std::filesystem::path writeTemporary(const std::filesystem::path& path, std::string_view bytes,
                                     std::string* error) {
  if (path.empty() || path.filename().empty()) {
    if (error)
      *error = "cannot write '" + path.string() + "': not a file name";
    return {};
  }
  std::string tmpl = (path.parent_path() / ("." + path.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkostemp(tmpl.data(), O_CLOEXEC);
  if (fd < 0) {
    fail(error, path, "cannot create a temporary file", errno);
    return {};
  }
  auto abandon = [&](const char* what, int err) {
    ::close(fd);
    ::unlink(tmpl.c_str());
    fail(error, path, what, err);
    return std::filesystem::path();
  };
  ::fchmod(fd, 0666 & ~currentUmask()); // mkstemp makes 0600; outputs get the usual permissions
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      return abandon("write failed", n < 0 ? errno : EIO);
    done += std::size_t(n);
  }
  if (::fsync(fd) != 0)
    return abandon("fsync failed", errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    fail(error, path, "close failed", err);
    return {};
  }
  return tmpl;
}

} // namespace

bool writeFileAtomic(const std::filesystem::path& path, std::string_view bytes, std::string* error) {
  const std::filesystem::path tmp = writeTemporary(path, bytes, error);
  if (tmp.empty())
    return false;
  if (t_batch) {
    t_batch->files_.push_back({tmp, path});
    return true;
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    return fail(error, path, "cannot rename the temporary into place", err);
  }
  syncDirectory(path.parent_path());
  return true;
}

OutputBatch::OutputBatch() : previous_(t_batch) {
  t_batch = this;
}

OutputBatch::~OutputBatch() {
  for (const Staged& s : files_)
    ::unlink(s.tmp.c_str());
  t_batch = previous_;
}

bool OutputBatch::commit(std::string* error) {
  t_batch = previous_; // writes after the commit are immediate again
  for (std::size_t i = 0; i < files_.size(); ++i) {
    if (::rename(files_[i].tmp.c_str(), files_[i].target.c_str()) != 0) {
      const int err = errno;
      files_.erase(files_.begin(),
                   files_.begin() + std::ptrdiff_t(i)); // the rest is removed by the destructor
      return fail(error, files_.front().target, "cannot rename the temporary into place", err);
    }
  }
  for (const Staged& s : files_)
    syncDirectory(s.target.parent_path());
  files_.clear();
  return true;
}

} // namespace terranaut::io
