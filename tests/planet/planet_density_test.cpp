// PlanetDensity: determinism, border ring, brush (dirty box, bounds, reversibility), bad input, sampling.
#include "planet/planet_density.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>

namespace terranaut::planet {
namespace {

std::uint64_t fnv1a(const std::vector<float>& v) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  const auto* bytes = reinterpret_cast<const unsigned char*>(v.data());
  for (std::size_t i = 0; i < v.size() * sizeof(float); ++i)
    h = (h ^ bytes[i]) * 0x100000001B3ull;
  return h;
}

bool onBorder(int n, int x, int y, int z) {
  return x == 0 || y == 0 || z == 0 || x == n - 1 || y == n - 1 || z == n - 1;
}

TEST(PlanetDensity, SameSeedSameBytesOtherSeedOtherPlanet) {
  PlanetDensity a(64), b(64), c(64);
  a.generate(42);
  b.generate(42);
  c.generate(43);
  EXPECT_EQ(fnv1a(a.data()), fnv1a(b.data()));
  EXPECT_EQ(0, std::memcmp(a.data().data(), b.data().data(), a.data().size() * sizeof(float)));
  EXPECT_NE(fnv1a(a.data()), fnv1a(c.data()));
  // Another seed must change the relief broadly, not in a handful of samples.
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.data().size(); ++i)
    differing += a.data()[i] != c.data()[i];
  EXPECT_GT(differing, a.data().size() / 2);
  EXPECT_EQ(a.seed(), 42u);
}

// Threaded row generation must give exactly the reference's bytes, whatever the thread count.
TEST(PlanetDensity, ThreadedGenerationMatchesTheReferenceFor1And2And7Threads) {
  for (const auto& [n, seed] : {std::pair{64, std::uint64_t{1}}, std::pair{45, std::uint64_t{987654321}}}) {
    PlanetDensity reference(n);
    reference.generateReference(seed);
    for (int threads : {1, 2, 7}) {
      PlanetDensity d(n);
      d.generate(seed, threads);
      ASSERT_EQ(0, std::memcmp(reference.data().data(), d.data().data(), d.data().size() * sizeof(float)))
          << "n=" << n << " threads=" << threads;
      EXPECT_EQ(d.seed(), seed);
      EXPECT_EQ(d.dirty().max, glm::ivec3(n));
    }
  }
}

TEST(PlanetDensity, GenerateHasSolidCoreAirOutsideAndForcedBorderRing) {
  PlanetDensity d(64);
  d.generate(7);
  const int n = d.size();
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        if (onBorder(n, x, y, z)) {
          ASSERT_EQ(d.at(x, y, z), kBorderDensity) << x << "," << y << "," << z;
        }
      }
  EXPECT_LT(d.sampleDensity(glm::vec3(0.0f)), 0.0f);              // solid core
  EXPECT_LT(d.sampleDensity(glm::vec3(0.0f, 12.0f, 0.0f)), 0.0f); // well below any valley
  EXPECT_GT(d.sampleDensity(glm::vec3(0.0f, 0.0f, 31.0f)), 0.0f); // above the island shell
  for (float v : d.data())
    ASSERT_TRUE(std::isfinite(v));
  EXPECT_TRUE(d.isDirty());
  EXPECT_EQ(d.dirty().min, glm::ivec3(0));
  EXPECT_EQ(d.dirty().max, glm::ivec3(n));
}

TEST(PlanetDensity, SurfaceReliefIsWalkableScale) {
  PlanetDensity d(64);
  d.generate(1);
  // Radial rays from far out: the first hit below the island shell is the ground.
  float lo = 1e9f, hi = 0.0f;
  int islands = 0;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int i = 0; i < 400; ++i) {
    glm::vec3 dir(u(rng), u(rng), u(rng));
    if (glm::length(dir) < 0.1f)
      continue;
    dir = glm::normalize(dir);
    const auto hit = d.raycast(dir * 31.5f, -dir, 40.0f);
    ASSERT_TRUE(hit.has_value());
    const float r = glm::length(hit->position);
    if (r > kPlanetRadius + 5.9f) {
      ++islands;
      continue;
    }
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  EXPECT_GT(hi - lo, 2.0f) << "relief too flat";
  EXPECT_GT(lo, kPlanetRadius - 4.0f);
  EXPECT_LT(hi, kPlanetRadius + 7.5f);
  EXPECT_LT(islands, 100) << "islands should be a handful, not a ceiling";
}

TEST(PlanetDensity, GridSizeOutsideRangeThrows) {
  EXPECT_THROW(PlanetDensity(31), std::invalid_argument);
  EXPECT_THROW(PlanetDensity(257), std::invalid_argument);
  EXPECT_THROW(PlanetDensity(-5), std::invalid_argument);
  PlanetDensity small(32);
  EXPECT_EQ(small.size(), 32);
  EXPECT_FLOAT_EQ(small.cellSize(), 64.0f / 31.0f);
  EXPECT_EQ(small.origin(), glm::vec3(-32.0f));
  EXPECT_EQ(small.worldOf({31, 31, 31}), glm::vec3(32.0f));
}

TEST(PlanetDensity, NonFiniteOrNonPositiveEditIsRejectedBitForBit) {
  PlanetDensity d(48);
  d.generate(5);
  d.clearDirty();
  const std::vector<float> before = d.data();
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(d.edit({nan, 0, 0}, 3.0f, 1.0f));
  EXPECT_FALSE(d.edit({0, inf, 0}, 3.0f, 1.0f));
  EXPECT_FALSE(d.edit({0, 0, -inf}, 3.0f, 1.0f));
  EXPECT_FALSE(d.edit({0, 0, 20}, nan, 1.0f));
  EXPECT_FALSE(d.edit({0, 0, 20}, inf, 1.0f));
  EXPECT_FALSE(d.edit({0, 0, 20}, 3.0f, nan));
  EXPECT_FALSE(d.edit({0, 0, 20}, 3.0f, -inf));
  EXPECT_FALSE(d.edit({0, 0, 20}, 0.0f, 1.0f));
  EXPECT_FALSE(d.edit({0, 0, 20}, -2.0f, 1.0f));
  EXPECT_EQ(0, std::memcmp(before.data(), d.data().data(), before.size() * sizeof(float)));
  EXPECT_FALSE(d.isDirty());
}

TEST(PlanetDensity, AddThenCarveOfEqualStrengthRestores) {
  PlanetDensity d(64);
  d.generate(11);
  const std::vector<float> before = d.data();
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> pos(-30.0f, 30.0f), rad(0.5f, 9.0f), str(0.1f, 6.0f);
  for (int i = 0; i < 30; ++i) {
    const glm::vec3 c(pos(rng), pos(rng), pos(rng));
    const float r = rad(rng), s = str(rng);
    ASSERT_TRUE(d.edit(c, r, s));
    ASSERT_TRUE(d.edit(c, r, -s));
  }
  float worst = 0.0f;
  for (std::size_t i = 0; i < before.size(); ++i)
    worst = std::max(worst, std::abs(d.data()[i] - before[i]));
  EXPECT_LE(worst, 1e-5f);
  EXPECT_TRUE(d.isDirty());
}

TEST(PlanetDensity, EditAddsAndCarvesWithSmoothFalloff) {
  PlanetDensity d(64);
  d.generate(2);
  const glm::ivec3 s(40, 30, 33);
  const glm::vec3 c = d.worldOf(s);
  const float before = d.at(s.x, s.y, s.z), nearBefore = d.at(s.x + 1, s.y, s.z);
  const float farBefore = d.at(s.x + 5, s.y, s.z);
  ASSERT_TRUE(d.edit(c, 3.0f * d.cellSize(), 2.0f));
  EXPECT_NEAR(d.at(s.x, s.y, s.z), before - 2.0f, 1e-5f); // full strength at the centre
  const float nearDelta = nearBefore - d.at(s.x + 1, s.y, s.z);
  EXPECT_GT(nearDelta, 0.0f);
  EXPECT_LT(nearDelta, 2.0f);
  EXPECT_EQ(d.at(s.x + 5, s.y, s.z), farBefore); // outside the radius: untouched
  ASSERT_TRUE(d.edit(c, 3.0f * d.cellSize(), -5.0f));
  EXPECT_NEAR(d.at(s.x, s.y, s.z), before + 3.0f, 1e-5f);
}

TEST(PlanetDensity, EditsAtTheBoundsNeverTouchTheOuterRing) {
  PlanetDensity d(40);
  d.generate(9);
  const glm::vec3 spots[] = {{32, 0, 0},   {-32, 0, 0},    {0, 32, 0}, {0, -31.5f, 0}, {0, 0, 32},
                             {32, 32, 32}, {-32, -32, 32}, {40, 0, 0}, {30, -30, 5}};
  for (const glm::vec3& c : spots) {
    ASSERT_TRUE(d.edit(c, 10.0f, 100.0f));
    ASSERT_TRUE(d.edit(c + glm::vec3(0.5f), 4.0f, -50.0f));
  }
  const int n = d.size();
  std::size_t solidNearBorder = 0;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        if (onBorder(n, x, y, z)) {
          ASSERT_EQ(d.at(x, y, z), kBorderDensity);
        } else if (onBorder(n, x - 1, y, z) || onBorder(n, x + 1, y, z)) {
          solidNearBorder += d.at(x, y, z) < 0.0f;
        }
      }
  EXPECT_GT(solidNearBorder, 0u) << "the edits should have reached the ring next to the border";
}

TEST(PlanetDensity, DirtyBoxTracksTheUnionOfEdits) {
  PlanetDensity d(64);
  d.generate(4);
  d.clearDirty();
  EXPECT_FALSE(d.isDirty());
  EXPECT_TRUE(d.dirty().empty());

  const std::vector<float> base = d.data();
  const glm::vec3 c1 = d.worldOf({20, 20, 20}) + glm::vec3(0.3f), c2 = d.worldOf({45, 30, 12});
  const float r1 = 3.0f * d.cellSize(), r2 = 2.0f * d.cellSize();
  ASSERT_TRUE(d.edit(c1, r1, 1.0f));
  const DirtyBox first = d.dirty();
  ASSERT_FALSE(first.empty());
  ASSERT_TRUE(d.edit(c2, r2, -1.0f));
  const DirtyBox box = d.dirty();
  EXPECT_EQ(box.min, glm::min(first.min, box.min));
  EXPECT_EQ(box.max, glm::max(first.max, box.max));

  // Every changed sample lies in the box; the box stays within the brushes' bounding cubes.
  const int n = d.size();
  glm::ivec3 changedMin(n), changedMax(-1);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        if (d.at(x, y, z) == base[x + n * (y + n * z)])
          continue;
        changedMin = glm::min(changedMin, glm::ivec3(x, y, z));
        changedMax = glm::max(changedMax, glm::ivec3(x, y, z));
      }
  for (int a = 0; a < 3; ++a) {
    EXPECT_LE(box.min[a], changedMin[a]);
    EXPECT_GT(box.max[a], changedMax[a]);
    const float lo = std::min(c1[a] - r1, c2[a] - r2), hi = std::max(c1[a] + r1, c2[a] + r2);
    EXPECT_GE(d.worldOf(box.min)[a], lo - 1e-4f);
    EXPECT_LE(d.worldOf(box.max - glm::ivec3(1))[a], hi + 1e-4f);
  }

  d.clearDirty();
  EXPECT_TRUE(d.edit({100, 100, 100}, 2.0f, 1.0f)); // fully outside: valid, nothing to do
  EXPECT_FALSE(d.isDirty());
  d.markAllDirty();
  EXPECT_EQ(d.dirty().max, glm::ivec3(n));
}

TEST(PlanetDensity, SampleDensityIsTrilinearAndAirOutside) {
  PlanetDensity d(32);
  auto& v = d.mutableData();
  const int n = d.size();
  // A linear field is reproduced exactly by trilinear interpolation, and its gradient is the slope.
  const glm::vec3 slope(0.5f, -1.25f, 2.0f);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        v[x + n * (y + n * z)] = glm::dot(slope, d.worldOf({x, y, z})) + 3.0f;
  d.markAllDirty();
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-29.0f, 29.0f);
  for (int i = 0; i < 200; ++i) {
    const glm::vec3 p(u(rng), u(rng), u(rng));
    EXPECT_NEAR(d.sampleDensity(p), glm::dot(slope, p) + 3.0f, 1e-3f);
    const glm::vec3 g = d.gradient(p);
    EXPECT_NEAR(g.x, slope.x, 1e-3f);
    EXPECT_NEAR(g.y, slope.y, 1e-3f);
    EXPECT_NEAR(g.z, slope.z, 1e-3f);
  }
  EXPECT_EQ(d.sampleDensity(d.worldOf({3, 4, 5})), d.at(3, 4, 5));
  EXPECT_EQ(d.sampleDensity(glm::vec3(32.0f)), d.at(n - 1, n - 1, n - 1));
  EXPECT_EQ(d.sampleDensity({32.01f, 0, 0}), kBorderDensity);
  EXPECT_EQ(d.sampleDensity({0, -40, 0}), kBorderDensity);
  EXPECT_EQ(d.sampleDensity({std::numeric_limits<float>::quiet_NaN(), 0, 0}), kBorderDensity);
}

} // namespace
} // namespace terranaut::planet
