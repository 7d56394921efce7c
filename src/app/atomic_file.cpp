// writeFileDurable / writeFileAtomic: temp file + write + fsync + rename + directory fsync (see
// atomic_file.h).
#include "app/atomic_file.h"

#include "io/atomic_write.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace terranaut::app {
namespace {

bool fail(std::string* error, const std::filesystem::path& path, const char* step, int err) {
  if (error)
    *error = "cannot write " + path.string() + ": " + step + ": " + std::strerror(err);
  return false;
}

bool writeAll(int fd, const std::byte* data, std::size_t size, int& err) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR)
        continue;
      err = errno;
      return false;
    }
    if (n == 0) { // a regular file never accepts 0 bytes of a non-empty write; treat it as full
      err = ENOSPC;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

} // namespace

bool writeFileDurable(const std::filesystem::path& path, std::span<const std::byte> bytes,
                      std::string* error) {
  std::filesystem::path dir = path.parent_path();
  if (dir.empty())
    dir = ".";
  // Hidden, and unique per call: a crashed writer's leftover never collides with the next one.
  std::string tmpl = (dir / ("." + path.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0)
    return fail(error, path, "create temporary", errno);
  auto abandon = [&](const char* step, int err) {
    ::close(fd);
    ::unlink(tmpl.c_str());
    return fail(error, path, step, err);
  };
  // mkstemp makes 0600; outputs are ordinary user files.
  if (::fchmod(fd, 0644) != 0)
    return abandon("chmod temporary", errno);
  int err = 0;
  if (!writeAll(fd, bytes.data(), bytes.size(), err))
    return abandon("write", err);
  if (::fsync(fd) != 0)
    return abandon("fsync", errno);
  if (::close(fd) != 0) {
    const int e = errno;
    ::unlink(tmpl.c_str());
    return fail(error, path, "close", e);
  }
  if (::rename(tmpl.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmpl.c_str());
    return fail(error, path, "rename", e);
  }
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0)
    return fail(error, path, "open directory for fsync", errno);
  if (::fsync(dfd) != 0) {
    const int e = errno;
    ::close(dfd);
    return fail(error, path, "fsync directory", e);
  }
  if (::close(dfd) != 0)
    return fail(error, path, "close directory", errno);
  return true;
}

// Text outputs go through io::writeFileAtomic (staged while an io::OutputBatch is alive).
bool writeFileAtomic(const std::filesystem::path& path, const std::string& contents, std::string* error) {
  return io::writeFileAtomic(path, contents, error);
}

} // namespace terranaut::app
