// Save-file serialisation and validation (layout in save_file.h). The parser checks, in order: size and
// magic, version, declared lengths, checksum, header values, then the payload frame, so each refusal names
// the first problem a reader would want to know about.
#include "game/save_file.h"

#include "planet/planet_density.h"
#include "planet/word_codec.h"

#include <xxhash.h>

#include <bit>
#include <cmath>
#include <cstring>

namespace terranaut::game {
namespace {

void put32(std::vector<std::byte>& out, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i)
    out[at + i] = static_cast<std::byte>(v >> (8 * i));
}
void put64(std::vector<std::byte>& out, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i)
    out[at + i] = static_cast<std::byte>(v >> (8 * i));
}
void putF(std::vector<std::byte>& out, std::size_t at, float v) {
  put32(out, at, std::bit_cast<std::uint32_t>(v));
}
void putV(std::vector<std::byte>& out, std::size_t at, glm::vec3 v) {
  for (int i = 0; i < 3; ++i)
    putF(out, at + 4 * i, v[i]);
}

std::uint32_t get32(std::span<const std::byte> in, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i)
    v |= static_cast<std::uint32_t>(in[at + i]) << (8 * i);
  return v;
}
std::uint64_t get64(std::span<const std::byte> in, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i)
    v |= static_cast<std::uint64_t>(in[at + i]) << (8 * i);
  return v;
}
float getF(std::span<const std::byte> in, std::size_t at) {
  return std::bit_cast<float>(get32(in, at));
}
glm::vec3 getV(std::span<const std::byte> in, std::size_t at) {
  return {getF(in, at), getF(in, at + 4), getF(in, at + 8)};
}

std::uint64_t hashOf(std::span<const std::byte> bytes) {
  return XXH64(bytes.data(), bytes.size(), 0);
}

bool finite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string checkHeaderValues(const SaveHeader& h) {
  if (h.grid < static_cast<std::uint32_t>(planet::PlanetDensity::kMinGrid) ||
      h.grid > static_cast<std::uint32_t>(planet::PlanetDensity::kMaxGrid)) {
    return "grid size " + std::to_string(h.grid) + " is outside " +
           std::to_string(planet::PlanetDensity::kMinGrid) + ".." +
           std::to_string(planet::PlanetDensity::kMaxGrid);
  }
  if (h.encoding != DensityEncoding::Raw && h.encoding != DensityEncoding::XorSeed)
    return "unknown density encoding " + std::to_string(static_cast<std::uint32_t>(h.encoding));
  if (!finite(h.position) || !finite(h.heading))
    return "astronaut position or heading is not finite";
  if (!finite(h.cameraReference))
    return "camera reference is not finite";
  if (!std::isfinite(h.cameraYaw) || !std::isfinite(h.cameraPitch) || !std::isfinite(h.cameraDistance))
    return "camera values are not finite";
  if (h.brushKind > kSaveMaxBrushKind)
    return "unknown brush kind " + std::to_string(h.brushKind);
  if (h.stampShape > kSaveMaxStampShape)
    return "unknown stamp shape " + std::to_string(h.stampShape);
  if (!std::isfinite(h.brushRadius) || h.brushRadius <= 0.0f)
    return "brush radius is not a positive number";
  return {};
}

} // namespace

std::vector<std::byte> serialiseSave(const SaveHeader& h, std::span<const std::uint32_t> words, int level) {
  std::vector<std::byte> out(kSaveHeaderBytes);
  planet::compressWords(words, level, out);
  const std::size_t compressed = out.size() - kSaveHeaderBytes;
  std::memcpy(out.data(), kSaveMagic, sizeof kSaveMagic);
  put32(out, 8, h.version);
  put32(out, 12, h.grid);
  put32(out, 16, h.generatorVersion);
  put32(out, 20, static_cast<std::uint32_t>(h.encoding));
  put64(out, 24, h.seed);
  putV(out, 32, h.position);
  putV(out, 44, h.heading);
  putV(out, 56, h.cameraReference);
  putF(out, 68, h.cameraYaw);
  putF(out, 72, h.cameraPitch);
  putF(out, 76, h.cameraDistance);
  put32(out, 80, h.brushKind);
  put32(out, 84, h.stampShape);
  putF(out, 88, h.brushRadius);
  put32(out, 92, 0);
  put64(out, 96, static_cast<std::uint64_t>(words.size()) * 4);
  put64(out, 104, compressed);
  out.resize(out.size() + kSaveChecksumBytes);
  sealSave(out);
  return out;
}

void sealSave(std::vector<std::byte>& file) {
  if (file.size() < kSaveChecksumBytes)
    return;
  const std::size_t body = file.size() - kSaveChecksumBytes;
  put64(file, body, hashOf(std::span<const std::byte>(file).first(body)));
}

std::uint64_t storedChecksum(std::span<const std::byte> file) {
  return file.size() < kSaveChecksumBytes ? 0 : get64(file, file.size() - kSaveChecksumBytes);
}

std::string checksumHex(std::uint64_t checksum) {
  static const char* kDigits = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, checksum >>= 4)
    s[static_cast<std::size_t>(i)] = kDigits[checksum & 15];
  return s;
}

SaveParseResult parseSave(std::span<const std::byte> file) {
  SaveParseResult r;
  auto fail = [&r](std::string why) {
    r.error = std::move(why);
    return std::move(r);
  };
  const std::size_t prefix = std::min(file.size(), sizeof kSaveMagic);
  if (std::memcmp(file.data(), kSaveMagic, prefix) != 0 || file.empty())
    return fail("not a Terranaut save (bad magic)");
  constexpr std::size_t kMinBytes = kSaveHeaderBytes + kSaveChecksumBytes;
  if (file.size() < kMinBytes)
    return fail("truncated: " + std::to_string(file.size()) + " bytes, a save has at least " +
                std::to_string(kMinBytes));
  SaveHeader& h = r.data.header;
  h.version = get32(file, 8);
  if (h.version > kSaveVersion) {
    return fail("format version " + std::to_string(h.version) + " is newer than this build reads (" +
                std::to_string(kSaveVersion) + ")");
  }
  if (h.version == 0)
    return fail("format version 0 is invalid");
  const std::uint64_t compressed = get64(file, 104);
  const std::uint64_t payloadRoom = file.size() - kMinBytes;
  if (compressed > payloadRoom) {
    return fail("truncated: header declares " + std::to_string(compressed) + " payload bytes, file holds " +
                std::to_string(payloadRoom));
  }
  if (compressed < payloadRoom)
    return fail(std::to_string(payloadRoom - compressed) + " unexpected bytes after the payload");
  const std::uint64_t stored = storedChecksum(file);
  if (hashOf(file.first(file.size() - kSaveChecksumBytes)) != stored)
    return fail("checksum mismatch (file damaged)");
  r.data.checksum = stored;

  h.grid = get32(file, 12);
  h.generatorVersion = get32(file, 16);
  h.encoding = static_cast<DensityEncoding>(get32(file, 20));
  h.seed = get64(file, 24);
  h.position = getV(file, 32);
  h.heading = getV(file, 44);
  h.cameraReference = getV(file, 56);
  h.cameraYaw = getF(file, 68);
  h.cameraPitch = getF(file, 72);
  h.cameraDistance = getF(file, 76);
  h.brushKind = get32(file, 80);
  h.stampShape = get32(file, 84);
  h.brushRadius = getF(file, 88);
  if (std::string e = checkHeaderValues(h); !e.empty())
    return fail(e);
  const std::uint64_t samples = static_cast<std::uint64_t>(h.grid) * h.grid * h.grid;
  const std::uint64_t declared = get64(file, 96);
  if (declared != samples * 4) {
    return fail("decompressed size " + std::to_string(declared) + " does not match grid " +
                std::to_string(h.grid) + " (" + std::to_string(samples * 4) + " bytes)");
  }
  if (get32(file, 92) != 0)
    return fail("reserved header field is not zero");
  const std::string e =
      planet::decompressWords(file.subspan(kSaveHeaderBytes, static_cast<std::size_t>(compressed)),
                              static_cast<std::size_t>(samples), r.data.words);
  if (!e.empty())
    return fail(e);
  return r;
}

std::uint64_t densityChecksum(std::span<const float> values) {
  return XXH64(values.data(), values.size_bytes(), 0);
}

std::vector<std::uint32_t> floatWords(std::span<const float> values) {
  std::vector<std::uint32_t> w(values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    w[i] = std::bit_cast<std::uint32_t>(values[i]);
  return w;
}

std::vector<std::uint32_t> xorWords(std::span<const float> values, std::span<const float> reference) {
  std::vector<std::uint32_t> w(values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    w[i] = std::bit_cast<std::uint32_t>(values[i]) ^ std::bit_cast<std::uint32_t>(reference[i]);
  return w;
}

void decodeWords(std::span<const std::uint32_t> words, DensityEncoding encoding,
                 std::span<const float> reference, std::vector<float>& out) {
  out.resize(words.size());
  const bool x = encoding == DensityEncoding::XorSeed;
  for (std::size_t i = 0; i < words.size(); ++i)
    out[i] = std::bit_cast<float>(x ? words[i] ^ std::bit_cast<std::uint32_t>(reference[i]) : words[i]);
}

} // namespace terranaut::game
