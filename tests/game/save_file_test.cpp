// Save-file format: round trip, encodings, and every refusal the issue lists (truncation at every byte,
// flipped bits in header and payload, wrong magic, future version, grid 0 and 2^31, decompressed-size
// mismatch), each with one clear reason and, through restoreSave, the game left untouched.
#include "game/save_file.h"
#include "game/save_game.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <random>

using namespace terranaut;
using game::SaveHeader;

namespace {

SaveHeader smallHeader(std::uint32_t grid = 32) {
  SaveHeader h;
  h.grid = grid;
  h.generatorVersion = planet::kGeneratorVersion;
  h.seed = 7;
  h.position = {0.0f, 0.0f, 21.0f};
  h.heading = {0.0f, 1.0f, 0.0f};
  h.cameraReference = {1.0f, 0.0f, 0.0f};
  h.cameraYaw = 0.25f;
  h.cameraPitch = 0.5f;
  h.cameraDistance = 7.0f;
  h.brushKind = 2;
  h.stampShape = 1;
  h.brushRadius = 3.5f;
  return h;
}

std::vector<std::uint32_t> someWords(std::size_t n, std::uint32_t seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-30.0f, 40.0f);
  std::vector<std::uint32_t> w(n);
  for (auto& x : w)
    x = std::bit_cast<std::uint32_t>(u(rng));
  return w;
}

void put32(std::vector<std::byte>& f, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i)
    f[at + i] = static_cast<std::byte>(v >> (8 * i));
}
void put64(std::vector<std::byte>& f, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i)
    f[at + i] = static_cast<std::byte>(v >> (8 * i));
}

std::string errorOf(const std::vector<std::byte>& f) {
  return game::parseSave(f).error;
}

// A small valid save: a 32^3 field that is mostly constant, so the file is a few KB.
std::vector<std::byte> smallSave() {
  std::vector<std::uint32_t> w(32 * 32 * 32, std::bit_cast<std::uint32_t>(40.0f));
  for (std::size_t i = 0; i < w.size(); i += 97)
    w[i] = std::bit_cast<std::uint32_t>(-1.0f * static_cast<float>(i % 13));
  return game::serialiseSave(smallHeader(), w);
}

} // namespace

TEST(SaveFile, RoundTripsEveryField) {
  const SaveHeader h = smallHeader();
  const auto words = someWords(32 * 32 * 32);
  const auto file = game::serialiseSave(h, words);
  const auto r = game::parseSave(file);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.data.words, words);
  EXPECT_EQ(r.data.checksum, game::storedChecksum(file));
  const SaveHeader& g = r.data.header;
  EXPECT_EQ(g.grid, h.grid);
  EXPECT_EQ(g.seed, h.seed);
  EXPECT_EQ(g.generatorVersion, h.generatorVersion);
  EXPECT_EQ(g.position, h.position);
  EXPECT_EQ(g.heading, h.heading);
  EXPECT_EQ(g.cameraReference, h.cameraReference);
  EXPECT_EQ(g.cameraYaw, h.cameraYaw);
  EXPECT_EQ(g.cameraPitch, h.cameraPitch);
  EXPECT_EQ(g.cameraDistance, h.cameraDistance);
  EXPECT_EQ(g.brushKind, h.brushKind);
  EXPECT_EQ(g.stampShape, h.stampShape);
  EXPECT_EQ(g.brushRadius, h.brushRadius);
  EXPECT_EQ(std::memcmp(file.data(), game::kSaveMagic, 8), 0);
  EXPECT_EQ(file.size(), game::kSaveHeaderBytes + game::kSaveChecksumBytes +
                             (static_cast<std::size_t>(file[104]) | static_cast<std::size_t>(file[105]) << 8 |
                              static_cast<std::size_t>(file[106]) << 16));
}

TEST(SaveFile, XorEncodingIsByteExactAndSmall) {
  planet::PlanetDensity pristine(48);
  pristine.generate(3);
  planet::PlanetDensity edited = pristine;
  edited.edit({0.0f, 0.0f, 20.0f}, 3.0f, 2.0f);
  const auto raw = game::serialiseSave(smallHeader(48), game::floatWords(edited.data()));
  auto h = smallHeader(48);
  h.encoding = game::DensityEncoding::XorSeed;
  const auto diff = game::serialiseSave(h, game::xorWords(edited.data(), pristine.data()));
  EXPECT_LT(diff.size() * 10, raw.size()) << "an edit touches a few bricks: the XOR is mostly zeros";
  const auto r = game::parseSave(diff);
  ASSERT_TRUE(r.ok()) << r.error;
  std::vector<float> out;
  game::decodeWords(r.data.words, r.data.header.encoding, pristine.data(), out);
  ASSERT_EQ(out.size(), edited.data().size());
  EXPECT_EQ(std::memcmp(out.data(), edited.data().data(), out.size() * 4), 0);
}

TEST(SaveFile, EveryTruncationIsRefused) {
  const auto file = smallSave();
  ASSERT_TRUE(game::parseSave(file).ok());
  for (std::size_t len = 0; len < file.size(); ++len) {
    std::vector<std::byte> cut(file.begin(), file.begin() + static_cast<std::ptrdiff_t>(len));
    const std::string e = errorOf(cut);
    ASSERT_FALSE(e.empty()) << "accepted a file cut to " << len << " bytes";
    ASSERT_EQ(e.find('\n'), std::string::npos);
    if (len >= 8) {
      EXPECT_NE(e.find("truncated"), std::string::npos) << len << ": " << e;
    }
  }
}

TEST(SaveFile, EveryFlippedBitIsRefused) {
  const auto file = smallSave();
  // Every bit of the header and of the checksum, and a spread of payload bits.
  std::vector<std::size_t> bits;
  for (std::size_t b = 0; b < game::kSaveHeaderBytes * 8; ++b)
    bits.push_back(b);
  for (std::size_t b = game::kSaveHeaderBytes * 8; b < (file.size() - 8) * 8; b += 7)
    bits.push_back(b);
  for (std::size_t b = (file.size() - 8) * 8; b < file.size() * 8; ++b)
    bits.push_back(b);
  for (std::size_t bit : bits) {
    auto f = file;
    f[bit / 8] ^= static_cast<std::byte>(1u << (bit % 8));
    const std::string e = errorOf(f);
    ASSERT_FALSE(e.empty()) << "accepted a flip of bit " << bit;
  }
  auto f = file;
  f[game::kSaveHeaderBytes + 5] ^= std::byte{0x10};
  EXPECT_EQ(errorOf(f), "checksum mismatch (file damaged)");
  f = file;
  f[30] ^= std::byte{0x01}; // the seed
  EXPECT_EQ(errorOf(f), "checksum mismatch (file damaged)");
}

TEST(SaveFile, WrongMagicAndFutureVersion) {
  auto f = smallSave();
  f[0] = std::byte{'X'};
  EXPECT_EQ(errorOf(f), "not a Terranaut save (bad magic)");
  EXPECT_EQ(errorOf({}), "not a Terranaut save (bad magic)");
  const std::string png = "\x89PNG\r\n\x1a\n and more bytes than a header holds ............................"
                          "...........................................................";
  std::vector<std::byte> p(png.size());
  std::memcpy(p.data(), png.data(), png.size());
  EXPECT_EQ(errorOf(p), "not a Terranaut save (bad magic)");

  auto h = smallHeader();
  h.version = game::kSaveVersion + 6;
  const auto future = game::serialiseSave(h, someWords(32 * 32 * 32));
  EXPECT_EQ(errorOf(future), "format version 7 is newer than this build reads (1)");
  h.version = 0;
  EXPECT_EQ(errorOf(game::serialiseSave(h, someWords(32 * 32 * 32))), "format version 0 is invalid");
}

TEST(SaveFile, GridSizesOutsideTheRangeAreRefusedBeforeAllocating) {
  for (std::uint32_t grid : {0u, 1u, 31u, 257u, 1u << 31, 0xffffffffu}) {
    auto f = smallSave();
    put32(f, 12, grid);
    game::sealSave(f);
    EXPECT_EQ(errorOf(f), "grid size " + std::to_string(grid) + " is outside 32..256");
  }
}

TEST(SaveFile, DecompressedSizeMismatchIsRefused) {
  // The declared size disagrees with the grid.
  auto f = smallSave();
  put64(f, 96, 32ull * 32 * 32 * 4 - 4);
  game::sealSave(f);
  EXPECT_EQ(errorOf(f), "decompressed size 131068 does not match grid 32 (131072 bytes)");
  // Header consistent with grid 32, but the frame holds a 31-word-short field.
  const auto shortFile = game::serialiseSave(smallHeader(), someWords(32 * 32 * 32 - 31));
  auto g = shortFile;
  put64(g, 96, 32ull * 32 * 32 * 4);
  game::sealSave(g);
  EXPECT_EQ(errorOf(g), "payload decompresses to 130948 bytes, expected 131072");
  // Extra bytes after the payload (declared length smaller than the file).
  auto e = smallSave();
  e.insert(e.begin() + 120, std::byte{0});
  game::sealSave(e);
  EXPECT_EQ(errorOf(e), "1 unexpected bytes after the payload");
}

TEST(SaveFile, BadHeaderValuesAreRefused) {
  struct Case {
    std::size_t offset;
    std::uint32_t value;
    std::string error;
  };
  const std::uint32_t nan = 0x7fc00000u;
  for (const Case& c :
       {Case{20, 9, "unknown density encoding 9"},
        Case{32, nan, "astronaut position or heading is not finite"},
        Case{56, nan, "camera reference is not finite"}, Case{72, nan, "camera values are not finite"},
        Case{80, 4, "unknown brush kind 4"}, Case{84, 2, "unknown stamp shape 2"},
        Case{88, std::bit_cast<std::uint32_t>(-1.0f), "brush radius is not a positive number"},
        Case{92, 1, "reserved header field is not zero"}}) {
    auto f = smallSave();
    put32(f, c.offset, c.value);
    game::sealSave(f);
    EXPECT_EQ(errorOf(f), c.error) << c.offset;
  }
}

TEST(SaveGame, RefusedSavesLeaveTheGameUntouched) {
  game::SimOptions o;
  o.grid = 32;
  o.seed = 5;
  game::Simulation sim(o);
  sim.density().edit(sim.controller().state().position, 3.0f, 4.0f);
  const std::vector<float> before = sim.density().data();
  const auto pos = sim.controller().state().position;
  const std::uint64_t seed = sim.seed();

  // A valid save of another grid, then of another generator version (XOR encoded).
  game::SaveParseResult other =
      game::parseSave(game::serialiseSave(smallHeader(48), someWords(48 * 48 * 48)));
  ASSERT_TRUE(other.ok());
  EXPECT_EQ(game::restoreSave(sim, other.data),
            "save is grid 48, this game runs grid 32 (start with --grid 48)");
  auto h = smallHeader();
  h.encoding = game::DensityEncoding::XorSeed;
  h.generatorVersion = planet::kGeneratorVersion + 1;
  game::SaveParseResult gen = game::parseSave(game::serialiseSave(h, someWords(32 * 32 * 32)));
  ASSERT_TRUE(gen.ok());
  EXPECT_NE(game::restoreSave(sim, gen.data).find("generator version"), std::string::npos);
  // Raw words that decode to NaN.
  std::vector<std::uint32_t> bad(32 * 32 * 32, std::bit_cast<std::uint32_t>(1.0f));
  bad[100] = 0x7fc00000u;
  game::SaveParseResult nan = game::parseSave(game::serialiseSave(smallHeader(), bad));
  ASSERT_TRUE(nan.ok());
  EXPECT_EQ(game::restoreSave(sim, nan.data), "density holds non-finite samples");

  EXPECT_EQ(std::memcmp(sim.density().data().data(), before.data(), before.size() * 4), 0);
  EXPECT_EQ(sim.controller().state().position, pos);
  EXPECT_EQ(sim.seed(), seed);
}

TEST(SaveGame, SaveThenRestoreGivesTheSameGame) {
  game::SimOptions o;
  o.grid = 32;
  o.seed = 11;
  game::Simulation a(o);
  a.density().edit(a.controller().state().position, 2.5f, 3.0f);
  a.camera().setYawPitch(0.7f, 0.3f);
  a.camera().setDistance(9.0f);
  const auto file = game::buildSave(a);
  const auto parsed = game::parseSave(file);
  ASSERT_TRUE(parsed.ok()) << parsed.error;
  EXPECT_EQ(parsed.data.header.encoding, game::DensityEncoding::XorSeed)
      << "an edited seed planet stores the XOR";

  o.seed = 99; // a different planet: the restore regenerates seed 11 as the XOR reference
  game::Simulation b(o);
  ASSERT_EQ(game::restoreSave(b, parsed.data), "");
  EXPECT_EQ(b.seed(), 11u);
  EXPECT_EQ(std::memcmp(b.density().data().data(), a.density().data().data(), a.density().data().size() * 4),
            0);
  EXPECT_EQ(b.controller().state().position, a.controller().state().position);
  EXPECT_FLOAT_EQ(b.camera().yaw(), a.camera().yaw());
  EXPECT_FLOAT_EQ(b.camera().distance(), 9.0f);
  EXPECT_EQ(b.undoHistory().undoDepth(), 0u);
  // Saving the restored game again stores the same field.
  const auto again = game::parseSave(game::buildSave(b));
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again.data.words, parsed.data.words);
}
