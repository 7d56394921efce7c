// Bounded reads of files the user names (models, buffers, images, scripts, shaders, saves): only
// regular files are read (a FIFO, device, socket or directory is refused without blocking), and a
// file larger than the caller's limit is refused before it is read.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace terranaut::io {

// What went wrong, for callers that react differently (e.g. "not found" vs. the rest).
enum class ReadError { None, NotFound, NotRegular, TooLarge, Io };

struct ReadOutcome {
  ReadError error = ReadError::None;
  std::string problem; // without the path, e.g. "is a directory, not a file", "larger than 16 MiB"
  bool ok() const { return error == ReadError::None; }
};

ReadOutcome readRegularFile(const std::filesystem::path& path, std::uint64_t maxBytes, std::string& out);
ReadOutcome readRegularFile(const std::filesystem::path& path, std::uint64_t maxBytes,
                            std::vector<unsigned char>& out);

// "16 MiB", "512 KiB", "100 bytes": limits in messages.
std::string byteSize(std::uint64_t bytes);

} // namespace terranaut::io
