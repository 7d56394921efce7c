// The save-file format as plain functions over bytes: serialiseSave() builds a complete file image,
// parseSave() validates one and names the first thing wrong with it. No I/O and no game state here,
// so the parser can be fuzzed on its own (tests/fuzz) and the fault tests forge files byte by byte.
//
// Layout, version 1, every integer and float little-endian (floats as their IEEE-754 bit pattern):
//   off size field
//     0    8 magic "TRNSAVE\n"
//     8    4 format version (kSaveVersion)
//    12    4 grid size N (PlanetDensity::kMinGrid..kMaxGrid)
//    16    4 generator version (planet::kGeneratorVersion of the build that wrote it)
//    20    4 density encoding: 0 raw float bits, 1 XOR with the bits of the seed's generated planet
//    24    8 seed
//    32   12 astronaut foot position (3 x f32)
//    44   12 astronaut heading (3 x f32, unit tangent)
//    56   12 camera reference tangent (3 x f32; its yaw is measured from this, see game/orbit_camera.h)
//    68   12 camera yaw, pitch, distance (3 x f32)
//    80    4 brush kind (game::BrushKind), 84 4 stamp shape (planet::StampShape), 88 4 brush radius (f32)
//    92    4 reserved, zero
//    96    8 decompressed payload bytes (must be N^3 * 4)
//   104    8 compressed payload bytes (must be file size - 120)
//   112    C payload: one zstd frame of the N^3 words, byte-shuffled (all first bytes, then all
//            second bytes, ...) so the exponent bytes sit together and compress
//   112+C  8 xxHash64 (seed 0) of bytes [0, 112 + C)
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace terranaut::game {

inline constexpr char kSaveMagic[8] = {'T', 'R', 'N', 'S', 'A', 'V', 'E', '\n'};
inline constexpr std::uint32_t kSaveVersion = 1;
inline constexpr std::size_t kSaveHeaderBytes = 112;
inline constexpr std::size_t kSaveChecksumBytes = 8;
// A 256^3 planet of incompressible floats plus zstd's worst-case overhead: anything larger is refused
// before it is read into memory.
inline constexpr std::uint64_t kMaxSaveBytes = 80ull << 20;

enum class DensityEncoding : std::uint32_t { Raw = 0, XorSeed = 1 };

struct SaveHeader {
  std::uint32_t version = kSaveVersion;
  std::uint32_t grid = 0;
  std::uint32_t generatorVersion = 0;
  DensityEncoding encoding = DensityEncoding::Raw;
  std::uint64_t seed = 0;
  glm::vec3 position{0.0f};
  glm::vec3 heading{0.0f, 1.0f, 0.0f};
  glm::vec3 cameraReference{0.0f, 1.0f, 0.0f};
  float cameraYaw = 0.0f, cameraPitch = 0.0f, cameraDistance = 0.0f;
  std::uint32_t brushKind = 0, stampShape = 0;
  float brushRadius = 0.0f;
};

struct SaveData {
  SaveHeader header;
  std::vector<std::uint32_t> words; // N^3 density words in PlanetDensity::data() order, still encoded
  std::uint64_t checksum = 0;       // the file's stored (and verified) xxHash64
};

// Either data or a one-line reason (without the file name; the caller adds it).
struct SaveParseResult {
  SaveData data;
  std::string error;
  bool ok() const { return error.empty(); }
};

// Limits the parser enforces on header values that it cannot check against the payload.
inline constexpr std::uint32_t kSaveMaxBrushKind = 3;
inline constexpr std::uint32_t kSaveMaxStampShape = 1;

// A complete file image (header.version is written as given, so tests can forge future versions).
// level: zstd compression level.
std::vector<std::byte> serialiseSave(const SaveHeader& header, std::span<const std::uint32_t> words,
                                     int level = 3);
SaveParseResult parseSave(std::span<const std::byte> file);

// Recomputes the trailing checksum of a file image in place (tests forge fields, then reseal).
void sealSave(std::vector<std::byte>& file);
std::uint64_t storedChecksum(std::span<const std::byte> file); // the last 8 bytes; 0 if too short
std::string checksumHex(std::uint64_t checksum);               // 16 lowercase hex digits
std::uint64_t densityChecksum(std::span<const float> values); // xxHash64 of the samples' bytes (--dump-state)

// Float bit patterns <-> words, and the XOR encoding against a reference field of the same size.
std::vector<std::uint32_t> floatWords(std::span<const float> values);
std::vector<std::uint32_t> xorWords(std::span<const float> values, std::span<const float> reference);
// Decodes words into out (resized): raw bit patterns, or XOR with reference (same size as words).
void decodeWords(std::span<const std::uint32_t> words, DensityEncoding encoding,
                 std::span<const float> reference, std::vector<float>& out);

} // namespace terranaut::game
