// readRegularFile: open with O_NONBLOCK (so opening a FIFO returns at once), fstat the descriptor
// (not the path, so what is checked is what is read), refuse non-regular files, then read at most
// the limit plus one byte (a file may grow, and /proc files report size 0).
#include "io/safe_read.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace terranaut::io {
namespace {

const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode))
    return "is a directory, not a file";
  if (S_ISFIFO(mode))
    return "is a FIFO, not a regular file";
  if (S_ISCHR(mode))
    return "is a character device, not a regular file";
  if (S_ISBLK(mode))
    return "is a block device, not a regular file";
  if (S_ISSOCK(mode))
    return "is a socket, not a regular file";
  return "is not a regular file";
}

template <class Bytes>
ReadOutcome readInto(const std::filesystem::path& path, std::uint64_t maxBytes, Bytes& out) {
  out.clear();
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    const int e = errno;
    if (e == ENOENT || e == ENOTDIR)
      return {ReadError::NotFound, "file not found"};
    return {ReadError::Io, std::string("cannot open: ") + std::strerror(e)};
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0)
    return {ReadError::Io, std::string("cannot stat: ") + std::strerror(errno)};
  if (!S_ISREG(st.st_mode))
    return {ReadError::NotRegular, kindOf(st.st_mode)};
  if (std::uint64_t(st.st_size) > maxBytes)
    return {ReadError::TooLarge,
            "is " + byteSize(std::uint64_t(st.st_size)) + ", larger than the limit of " + byteSize(maxBytes)};
  out.resize(std::size_t(st.st_size));
  std::size_t got = 0;
  for (;;) {
    if (got == out.size()) {
      if (out.size() > maxBytes)
        break;
      out.resize(std::min<std::uint64_t>(std::max<std::size_t>(out.size() * 2, 4096), maxBytes + 1));
    }
    const ssize_t n = ::read(fd, out.data() + got, out.size() - got);
    if (n < 0) {
      if (errno == EINTR)
        continue;
      return {ReadError::Io, std::string("read error: ") + std::strerror(errno)};
    }
    if (n == 0)
      break;
    got += std::size_t(n);
  }
  if (got > maxBytes)
    return {ReadError::TooLarge, "is larger than the limit of " + byteSize(maxBytes)};
  out.resize(got);
  return {};
}

} // namespace

ReadOutcome readRegularFile(const std::filesystem::path& path, std::uint64_t maxBytes, std::string& out) {
  return readInto(path, maxBytes, out);
}

ReadOutcome readRegularFile(const std::filesystem::path& path, std::uint64_t maxBytes,
                            std::vector<unsigned char>& out) {
  return readInto(path, maxBytes, out);
}

std::string byteSize(std::uint64_t bytes) {
  if (bytes >= (1ull << 30) && bytes % (1ull << 30) == 0)
    return std::to_string(bytes >> 30) + " GiB";
  if (bytes >= (1ull << 20) && bytes % (1ull << 20) == 0)
    return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (1ull << 10) && bytes % (1ull << 10) == 0)
    return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

} // namespace terranaut::io
