// Seeded integer-hash gradient noise for planet generation. Pure float arithmetic (no libm calls, no std
// distributions), so the same seed yields the same bits on every IEEE-754 machine without FMA contraction.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

namespace terranaut::planet {

// 32-bit seed for an independent noise stream (stream = layer id) derived from the 64-bit world seed.
std::uint32_t deriveSeed(std::uint64_t seed, std::uint32_t stream);

// Well-mixed 32-bit hash of a lattice point (murmur3 finaliser over a multiplicative combination).
std::uint32_t hashLattice(std::int32_t x, std::int32_t y, std::int32_t z, std::uint32_t seed);

// Uniform float in [0, 1) from the counter-th draw of a seeded stream (24 bits of mantissa, exact).
float hashUnit(std::uint32_t seed, std::uint32_t counter);

// Perlin-style gradient noise (12 edge gradients, quintic fade); roughly in [-1, 1], 0 on lattice points.
float gradientNoise(glm::vec3 p, std::uint32_t seed);

// Fractal sum normalised by the amplitude total, so the result stays roughly in [-1, 1].
float fbm(glm::vec3 p, int octaves, float lacunarity, float gain, std::uint32_t seed);

// Musgrave-style ridged multifractal in [0, 1]: sharp crests where the base noise crosses zero.
float ridged(glm::vec3 p, int octaves, float lacunarity, float gain, std::uint32_t seed);

// gradientNoise along a line of constant (y, z), bit-identical to gradientNoise(vec3(x, y, z), seed):
// the y/z lattice terms are computed once per line and the eight corner gradients once per lattice
// cell crossed, so a row of samples pays for the hashes only where the lattice changes (generation
// evaluates every noise layer row by row; see planet_density.cpp).
class NoiseLine {
public:
  NoiseLine() = default;
  NoiseLine(float y, float z, std::uint32_t seed);
  float at(float x); // not const: caches the corner gradients of the last lattice cell

private:
  float fy_ = 0, fz_ = 0, gy_ = 0, gz_ = 0, v_ = 0, w_ = 0;
  std::uint32_t h00_ = 0, h10_ = 0, h01_ = 0, h11_ = 0;
  std::int32_t cellX_ = 0;
  bool cached_ = false;
  const float* g_[8] = {};
};

} // namespace terranaut::planet
