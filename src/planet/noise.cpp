// Seeded gradient noise: integer lattice hashing plus float blending, deliberately free of libm so the
// generated planet is bit-identical across machines and compilers (see noise.h).
#include "planet/noise.h"

namespace terranaut::planet {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

inline std::uint32_t fmix32(std::uint32_t h) {
  h ^= h >> 16;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  h *= 0xC2B2AE35u;
  h ^= h >> 16;
  return h;
}

// Truncation toward zero corrected for negatives: exact for the bounded inputs generation uses.
inline std::int32_t floorToInt(float v) {
  auto i = static_cast<std::int32_t>(v);
  return (v < static_cast<float>(i)) ? i - 1 : i;
}

inline float fade(float t) {
  return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}

inline float lerp(float a, float b, float t) {
  return a + (b - a) * t;
}

// Ken Perlin's improved-noise gradients (12 cube-edge directions, 4 repeated), as a table: the branchy
// selection it replaces was most of the generation time.
struct Gradients {
  float g[16][3];
};
constexpr Gradients makeGradients() {
  Gradients t{};
  for (int k = 0; k < 16; ++k) {
    float gu[3] = {0, 0, 0}, gv[3] = {0, 0, 0};
    gu[k < 8 ? 0 : 1] = (k & 1) ? -1.0f : 1.0f;
    gv[k < 4 ? 1 : (k == 12 || k == 14 ? 0 : 2)] = (k & 2) ? -1.0f : 1.0f;
    for (int a = 0; a < 3; ++a)
      t.g[k][a] = gu[a] + gv[a];
  }
  return t;
}
constexpr Gradients kGradients = makeGradients();

inline float grad(std::uint32_t h, float x, float y, float z) {
  const float* g = kGradients.g[h & 15u];
  return g[0] * x + g[1] * y + g[2] * z;
}

inline std::uint32_t partialHash(std::int32_t y, std::int32_t z, std::uint32_t seed) {
  return seed ^ (static_cast<std::uint32_t>(y) * 0xD8163841u) ^ (static_cast<std::uint32_t>(z) * 0xCB1AB31Fu);
}
inline std::uint32_t finishHash(std::uint32_t partial, std::int32_t x) {
  return fmix32(partial ^ (static_cast<std::uint32_t>(x) * 0x8DA6B343u));
}

} // namespace

std::uint32_t deriveSeed(std::uint64_t seed, std::uint32_t stream) {
  return static_cast<std::uint32_t>(splitmix64(seed ^ (0xD6E8FEB86659FD93ull * (stream + 1ull))) >> 32);
}

std::uint32_t hashLattice(std::int32_t x, std::int32_t y, std::int32_t z, std::uint32_t seed) {
  return finishHash(partialHash(y, z, seed), x);
}

float hashUnit(std::uint32_t seed, std::uint32_t counter) {
  const std::uint32_t h = fmix32(seed ^ fmix32(counter * 0x9E3779B9u + 0x7F4A7C15u));
  return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

float gradientNoise(glm::vec3 p, std::uint32_t seed) {
  const std::int32_t ix = floorToInt(p.x), iy = floorToInt(p.y), iz = floorToInt(p.z);
  const float fx = p.x - static_cast<float>(ix);
  const float fy = p.y - static_cast<float>(iy);
  const float fz = p.z - static_cast<float>(iz);
  const float u = fade(fx), v = fade(fy), w = fade(fz);

  const std::uint32_t h00 = partialHash(iy, iz, seed), h10 = partialHash(iy + 1, iz, seed);
  const std::uint32_t h01 = partialHash(iy, iz + 1, seed), h11 = partialHash(iy + 1, iz + 1, seed);
  const float gx = fx - 1.0f, gy = fy - 1.0f, gz = fz - 1.0f;
  const float n000 = grad(finishHash(h00, ix), fx, fy, fz);
  const float n100 = grad(finishHash(h00, ix + 1), gx, fy, fz);
  const float n010 = grad(finishHash(h10, ix), fx, gy, fz);
  const float n110 = grad(finishHash(h10, ix + 1), gx, gy, fz);
  const float n001 = grad(finishHash(h01, ix), fx, fy, gz);
  const float n101 = grad(finishHash(h01, ix + 1), gx, fy, gz);
  const float n011 = grad(finishHash(h11, ix), fx, gy, gz);
  const float n111 = grad(finishHash(h11, ix + 1), gx, gy, gz);

  const float x00 = lerp(n000, n100, u), x10 = lerp(n010, n110, u);
  const float x01 = lerp(n001, n101, u), x11 = lerp(n011, n111, u);
  return lerp(lerp(x00, x10, v), lerp(x01, x11, v), w);
}

NoiseLine::NoiseLine(float y, float z, std::uint32_t seed) {
  const std::int32_t iy = floorToInt(y), iz = floorToInt(z);
  fy_ = y - static_cast<float>(iy);
  fz_ = z - static_cast<float>(iz);
  v_ = fade(fy_);
  w_ = fade(fz_);
  gy_ = fy_ - 1.0f;
  gz_ = fz_ - 1.0f;
  h00_ = partialHash(iy, iz, seed);
  h10_ = partialHash(iy + 1, iz, seed);
  h01_ = partialHash(iy, iz + 1, seed);
  h11_ = partialHash(iy + 1, iz + 1, seed);
}

float NoiseLine::at(float x) {
  const std::int32_t ix = floorToInt(x);
  if (!cached_ || ix != cellX_) {
    cellX_ = ix;
    cached_ = true;
    const std::uint32_t hs[4] = {h00_, h10_, h01_, h11_};
    for (int k = 0; k < 4; ++k) {
      g_[2 * k] = kGradients.g[finishHash(hs[k], ix) & 15u];
      g_[2 * k + 1] = kGradients.g[finishHash(hs[k], ix + 1) & 15u];
    }
  }
  // Same operations in the same order as gradientNoise (grad() then the trilinear lerps).
  const float fx = x - static_cast<float>(ix);
  const float u = fade(fx);
  const float gx = fx - 1.0f;
  auto dot3 = [](const float* g, float a, float b, float c) { return g[0] * a + g[1] * b + g[2] * c; };
  const float n000 = dot3(g_[0], fx, fy_, fz_);
  const float n100 = dot3(g_[1], gx, fy_, fz_);
  const float n010 = dot3(g_[2], fx, gy_, fz_);
  const float n110 = dot3(g_[3], gx, gy_, fz_);
  const float n001 = dot3(g_[4], fx, fy_, gz_);
  const float n101 = dot3(g_[5], gx, fy_, gz_);
  const float n011 = dot3(g_[6], fx, gy_, gz_);
  const float n111 = dot3(g_[7], gx, gy_, gz_);
  const float x00 = lerp(n000, n100, u), x10 = lerp(n010, n110, u);
  const float x01 = lerp(n001, n101, u), x11 = lerp(n011, n111, u);
  return lerp(lerp(x00, x10, v_), lerp(x01, x11, v_), w_);
}

float fbm(glm::vec3 p, int octaves, float lacunarity, float gain, std::uint32_t seed) {
  float sum = 0.0f, amp = 1.0f, norm = 0.0f;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * gradientNoise(p, seed + 0x632BE5ABu * static_cast<std::uint32_t>(o));
    norm += amp;
    amp *= gain;
    p *= lacunarity;
  }
  return norm > 0.0f ? sum / norm : 0.0f;
}

float ridged(glm::vec3 p, int octaves, float lacunarity, float gain, std::uint32_t seed) {
  float sum = 0.0f, amp = 1.0f, norm = 0.0f, weight = 1.0f;
  for (int o = 0; o < octaves; ++o) {
    float n = gradientNoise(p, seed + 0x632BE5ABu * static_cast<std::uint32_t>(o));
    n = 1.0f - (n < 0.0f ? -n : n);
    n *= n;
    sum += n * amp * weight;
    norm += amp;
    // Each octave's crest strength gates the next, so fine detail gathers on the ridges.
    weight = n * 2.0f;
    weight = weight > 1.0f ? 1.0f : weight;
    amp *= gain;
    p *= lacunarity;
  }
  return norm > 0.0f ? sum / norm : 0.0f;
}

} // namespace terranaut::planet
