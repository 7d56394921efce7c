// Byte-shuffle + zstd for word arrays (see word_codec.h).
#include "planet/word_codec.h"

#include <zstd.h>

namespace terranaut::planet {

void compressWords(std::span<const std::uint32_t> words, int level, std::vector<std::byte>& out) {
  const std::size_t n = words.size();
  std::vector<std::uint8_t> shuffled(n * 4);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t w = words[i];
    shuffled[i] = static_cast<std::uint8_t>(w);
    shuffled[n + i] = static_cast<std::uint8_t>(w >> 8);
    shuffled[2 * n + i] = static_cast<std::uint8_t>(w >> 16);
    shuffled[3 * n + i] = static_cast<std::uint8_t>(w >> 24);
  }
  const std::size_t start = out.size();
  out.resize(start + ZSTD_compressBound(shuffled.size()));
  const std::size_t written =
      ZSTD_compress(out.data() + start, out.size() - start, shuffled.data(), shuffled.size(), level);
  // With the full bound reserved zstd cannot run out of room; any other error is a programming bug.
  if (ZSTD_isError(written)) {
    out.resize(start);
    return;
  }
  out.resize(start + written);
}

std::string decompressWords(std::span<const std::byte> frame, std::size_t expectedWords,
                            std::vector<std::uint32_t>& out) {
  const std::size_t expectedBytes = expectedWords * 4;
  // The frame header states its content size; checking it first means a forged frame cannot make us
  // decode into a buffer of the wrong size.
  const unsigned long long content = ZSTD_getFrameContentSize(frame.data(), frame.size());
  if (content == ZSTD_CONTENTSIZE_ERROR)
    return "payload is not a zstd frame";
  if (content == ZSTD_CONTENTSIZE_UNKNOWN)
    return "payload frame does not state its size";
  if (content != expectedBytes) {
    return "payload decompresses to " + std::to_string(content) + " bytes, expected " +
           std::to_string(expectedBytes);
  }
  std::vector<std::uint8_t> shuffled(expectedBytes);
  const std::size_t got = ZSTD_decompress(shuffled.data(), shuffled.size(), frame.data(), frame.size());
  if (ZSTD_isError(got))
    return std::string("payload: zstd: ") + ZSTD_getErrorName(got);
  if (got != expectedBytes) {
    return "payload decompresses to " + std::to_string(got) + " bytes, expected " +
           std::to_string(expectedBytes);
  }
  const std::size_t n = expectedWords;
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = static_cast<std::uint32_t>(shuffled[i]) | static_cast<std::uint32_t>(shuffled[n + i]) << 8 |
             static_cast<std::uint32_t>(shuffled[2 * n + i]) << 16 |
             static_cast<std::uint32_t>(shuffled[3 * n + i]) << 24;
  }
  return {};
}

} // namespace terranaut::planet
