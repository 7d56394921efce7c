// NoiseLine: bit-identical to gradientNoise along a row, across lattice cells, negative coordinates and
// non-monotonic x (the cache must refresh whenever the lattice cell changes).
#include "planet/noise.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace terranaut::planet {
namespace {

bool sameBits(float a, float b) {
  return std::memcmp(&a, &b, sizeof(float)) == 0;
}

TEST(NoiseLine, MatchesGradientNoiseBitForBit) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> coord(-40.0f, 40.0f);
  for (int line = 0; line < 200; ++line) {
    const float y = coord(rng), z = coord(rng);
    const std::uint32_t seed = rng();
    NoiseLine l(y, z, seed);
    float x = coord(rng);
    for (int i = 0; i < 200; ++i) {
      x = (i % 17 == 0) ? coord(rng) : x + 0.173f; // mostly marching, sometimes jumping back
      const float expected = gradientNoise(glm::vec3(x, y, z), seed);
      ASSERT_TRUE(sameBits(expected, l.at(x))) << "x=" << x << " y=" << y << " z=" << z;
    }
  }
}

TEST(NoiseLine, LatticePointsAreZero) {
  NoiseLine l(3.0f, -2.0f, 77u);
  for (int x = -5; x <= 5; ++x)
    EXPECT_EQ(l.at(static_cast<float>(x)), 0.0f);
}

} // namespace
} // namespace terranaut::planet
