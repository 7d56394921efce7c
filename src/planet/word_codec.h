// Compression of 32-bit word arrays (density floats as bit patterns) shared by saves and undo:
// byte-shuffle (all first bytes, then all second bytes, ...) followed by one zstd frame. Shuffling
// puts the slowly varying sign/exponent bytes together, which is what makes float fields compress.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace terranaut::planet {

// Appends the compressed frame to out. Never fails for valid input (zstd's bound is reserved).
void compressWords(std::span<const std::uint32_t> words, int level, std::vector<std::byte>& out);
// Decompresses a frame that must hold exactly expectedWords words. Empty string on success, else the reason
// ("payload decompresses to 1000 bytes, expected 1024", "zstd: Corrupted block detected").
std::string decompressWords(std::span<const std::byte> frame, std::size_t expectedWords,
                            std::vector<std::uint32_t>& out);

} // namespace terranaut::planet
