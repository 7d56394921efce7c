// PlanetDensity: analytic generation (sphere + fbm hills + ridged mountains + floating-island shell),
// the smoothstep sphere brush, trilinear sampling and the half-cell ray march with bisection (spec §1).
#include "planet/planet_density.h"

#include "planet/noise.h"
#include "planet/parallel_for.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace terranaut::planet {
namespace {

// Relief tuning, world units. Hills peak around +-2, mountain crests reach ~5, islands float at R+6..R+10.
constexpr float kHillAmplitude = 3.2f;
constexpr float kHillFrequency = 0.11f;
constexpr float kMountainAmplitude = 6.5f;
constexpr float kMountainFrequency = 0.075f;
constexpr float kMountainMaskFrequency = 0.05f;
constexpr float kShellInner = kPlanetRadius + 6.0f;
constexpr float kShellOuter = kPlanetRadius + 10.0f;
constexpr float kShellFade = 1.0f;
constexpr float kIslandMass = 20.0f;
constexpr float kIslandThickness = 1.6f;
constexpr float kIslandWobble = 0.35f;
constexpr int kMaxIslands = 8;

enum Stream : std::uint32_t { kHills = 1, kMountains, kMountainMask, kIslandLayout, kIslandShape };

float smoothstep01(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

struct Island {
  glm::vec3 center;
  glm::vec3 up;   // unit radial direction of the centre
  float invSize2; // 1 / (horizontal radius)^2
};

struct Generator {
  std::uint32_t hills, mountains, mask, shape;
  Island islands[kMaxIslands];
  int islandCount = 0;

  explicit Generator(std::uint64_t seed)
      : hills(deriveSeed(seed, kHills)), mountains(deriveSeed(seed, kMountains)),
        mask(deriveSeed(seed, kMountainMask)), shape(deriveSeed(seed, kIslandShape)) {
    const std::uint32_t layout = deriveSeed(seed, kIslandLayout);
    std::uint32_t draw = 0;
    const int wanted = 5 + static_cast<int>(hashUnit(layout, draw++) * 3.0f); // 5..7 islands
    // Rejection-sample directions in the unit ball: uniform on the sphere without trigonometry.
    while (islandCount < wanted && draw < 4096) {
      const glm::vec3 v(hashUnit(layout, draw) * 2.0f - 1.0f, hashUnit(layout, draw + 1) * 2.0f - 1.0f,
                        hashUnit(layout, draw + 2) * 2.0f - 1.0f);
      draw += 3;
      const float len2 = glm::dot(v, v);
      if (len2 > 1.0f || len2 < 0.01f)
        continue;
      const glm::vec3 up = v / std::sqrt(len2);
      bool crowded = false; // keep islands apart so each reads as its own landmark
      for (int i = 0; i < islandCount; ++i)
        crowded = crowded || glm::dot(up, islands[i].up) > 0.85f;
      if (crowded)
        continue;
      const float altitude = kPlanetRadius + 8.0f + (hashUnit(layout, draw++) - 0.5f);
      const float size = 2.6f + 1.6f * hashUnit(layout, draw++);
      islands[islandCount++] = {up * altitude, up, 1.0f / (size * size)};
    }
  }

  float heightFbm(glm::vec3 p) const {
    return kHillAmplitude * fbm(p * kHillFrequency, 4, 2.0f, 0.5f, hills);
  }

  float ridgedMountains(glm::vec3 p) const {
    const float m = smoothstep01(0.05f, 0.4f, gradientNoise(p * kMountainMaskFrequency, mask));
    if (m <= 0.0f)
      return 0.0f; // exact: the product below would be zero anyway
    return kMountainAmplitude * m * ridged(p * kMountainFrequency, 4, 2.1f, 0.5f, mountains);
  }

  float shellMask(float r) const {
    return smoothstep01(kShellInner, kShellInner + kShellFade, r) *
           (1.0f - smoothstep01(kShellOuter - kShellFade, kShellOuter, r));
  }

  // Largest ellipsoid falloff over the islands (before the wobble noise).
  float islandBest(glm::vec3 p) const {
    float best = -1.0f;
    for (int i = 0; i < islandCount; ++i) {
      const glm::vec3 q = p - islands[i].center;
      const float a = glm::dot(q, islands[i].up);
      const float tangential2 = glm::dot(q, q) - a * a;
      const float f =
          1.0f - tangential2 * islands[i].invSize2 - (a * a) / (kIslandThickness * kIslandThickness);
      best = std::max(best, f);
    }
    return best;
  }
  static bool islandOut(float best) { return best <= -kIslandWobble * 1.1f; } // the wobble cannot lift it
  static float islandFinish(float best, float wobble) {
    const float f = best + kIslandWobble * wobble;
    return f > 0.0f ? kIslandMass * f : 0.0f;
  }
  float islandMass(glm::vec3 p) const {
    const float best = islandBest(p);
    return islandOut(best) ? 0.0f : islandFinish(best, gradientNoise(p * 0.45f, shape));
  }

  // The per-sample reference (generateReference, tests): every noise call evaluated from scratch.
  float density(glm::vec3 p) const {
    const float r = std::sqrt(glm::dot(p, p));
    float d = r - kPlanetRadius - heightFbm(p) - ridgedMountains(p);
    const float shell = shellMask(r);
    if (shell > 0.0f)
      d -= islandMass(p) * shell;
    return d;
  }
};

// One x-row of density() with every noise layer as a NoiseLine: the same float operations in the same
// order (so the same bits), but the lattice hashes are paid per lattice cell instead of per sample,
// which was most of the generation time.
class RowEvaluator {
public:
  RowEvaluator(const Generator& gen, float wy, float wz) : gen_(gen) {
    octaveLines(hills_, wy * kHillFrequency, wz * kHillFrequency, 2.0f, gen.hills);
    octaveLines(mountains_, wy * kMountainFrequency, wz * kMountainFrequency, 2.1f, gen.mountains);
    mask_ = NoiseLine(wy * kMountainMaskFrequency, wz * kMountainMaskFrequency, gen.mask);
    shape_ = NoiseLine(wy * 0.45f, wz * 0.45f, gen.shape);
  }

  float density(glm::vec3 p) {
    const float r = std::sqrt(glm::dot(p, p));
    float d = r - kPlanetRadius - kHillAmplitude * fbm(p.x * kHillFrequency) - ridgedMountains(p.x);
    const float shell = gen_.shellMask(r);
    if (shell > 0.0f)
      d -= islandMass(p) * shell;
    return d;
  }

private:
  static constexpr int kOctaves = 4;
  static void octaveLines(NoiseLine (&lines)[kOctaves], float y, float z, float lacunarity,
                          std::uint32_t seed) {
    for (int o = 0; o < kOctaves; ++o) {
      lines[o] = NoiseLine(y, z, seed + 0x632BE5ABu * static_cast<std::uint32_t>(o));
      y *= lacunarity;
      z *= lacunarity;
    }
  }
  float fbm(float x) { // noise.cpp fbm(p, 4, 2, 0.5, hills) along the row
    float sum = 0.0f, amp = 1.0f, norm = 0.0f;
    for (int o = 0; o < kOctaves; ++o) {
      sum += amp * hills_[o].at(x);
      norm += amp;
      amp *= 0.5f;
      x *= 2.0f;
    }
    return norm > 0.0f ? sum / norm : 0.0f;
  }
  float ridgedRow(float x) { // noise.cpp ridged(p, 4, 2.1, 0.5, mountains) along the row
    float sum = 0.0f, amp = 1.0f, norm = 0.0f, weight = 1.0f;
    for (int o = 0; o < kOctaves; ++o) {
      float n = mountains_[o].at(x);
      n = 1.0f - (n < 0.0f ? -n : n);
      n *= n;
      sum += n * amp * weight;
      norm += amp;
      weight = n * 2.0f;
      weight = weight > 1.0f ? 1.0f : weight;
      amp *= 0.5f;
      x *= 2.1f;
    }
    return norm > 0.0f ? sum / norm : 0.0f;
  }
  float ridgedMountains(float x) {
    const float m = smoothstep01(0.05f, 0.4f, mask_.at(x * kMountainMaskFrequency));
    if (m <= 0.0f)
      return 0.0f;
    return kMountainAmplitude * m * ridgedRow(x * kMountainFrequency);
  }
  float islandMass(glm::vec3 p) {
    const float best = gen_.islandBest(p);
    return Generator::islandOut(best) ? 0.0f : Generator::islandFinish(best, shape_.at(p.x * 0.45f));
  }

  const Generator& gen_;
  NoiseLine hills_[kOctaves], mountains_[kOctaves], mask_, shape_;
};

bool finite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace

PlanetDensity::PlanetDensity(int n) : n_(n), cell_(0.0f) {
  if (n < kMinGrid || n > kMaxGrid) {
    throw std::invalid_argument("PlanetDensity: grid size " + std::to_string(n) + " outside [" +
                                std::to_string(kMinGrid) + ", " + std::to_string(kMaxGrid) + "]");
  }
  cell_ = 2.0f * kVolumeHalfExtent / static_cast<float>(n - 1);
  data_.assign(static_cast<std::size_t>(n) * n * n, kBorderDensity);
}

void PlanetDensity::generate(std::uint64_t seed, int threads) {
  seed_ = seed;
  const Generator gen(seed);
  // One z-slab per task; every sample depends only on its own position, so any split gives the same bytes.
  parallelFor(n_, threads, [&](int z) {
    for (int y = 0; y < n_; ++y) {
      float* row = &at(0, y, z);
      if (z == 0 || z == n_ - 1 || y == 0 || y == n_ - 1) {
        std::fill(row, row + n_, kBorderDensity);
        continue;
      }
      const glm::vec3 w0 = worldOf({0, y, z});
      RowEvaluator eval(gen, w0.y, w0.z);
      row[0] = row[n_ - 1] = kBorderDensity;
      for (int x = 1; x < n_ - 1; ++x)
        row[x] = eval.density(worldOf({x, y, z}));
    }
  });
  markAllDirty();
}

void PlanetDensity::generateReference(std::uint64_t seed) {
  seed_ = seed;
  const Generator gen(seed);
  for (int z = 0; z < n_; ++z) {
    for (int y = 0; y < n_; ++y) {
      const bool borderYZ = z == 0 || z == n_ - 1 || y == 0 || y == n_ - 1;
      for (int x = 0; x < n_; ++x) {
        const bool border = borderYZ || x == 0 || x == n_ - 1;
        at(x, y, z) = border ? kBorderDensity : gen.density(worldOf({x, y, z}));
      }
    }
  }
  markAllDirty();
}

bool PlanetDensity::edit(glm::vec3 center, float radius, float strength) {
  if (!finite(center) || !std::isfinite(radius) || !std::isfinite(strength) || radius <= 0.0f)
    return false;
  const glm::vec3 g0 = (center - glm::vec3(radius) - origin()) / cell_;
  const glm::vec3 g1 = (center + glm::vec3(radius) - origin()) / cell_;
  // Interior samples only: the outer ring stays +kBorderDensity so the mesh always closes.
  glm::ivec3 lo, hi;
  for (int a = 0; a < 3; ++a) {
    lo[a] = static_cast<int>(std::max(1.0f, std::ceil(std::min(g0[a], 1e6f))));
    hi[a] = static_cast<int>(std::min(static_cast<float>(n_ - 2), std::floor(std::max(g1[a], -1e6f)))) + 1;
  }
  const DirtyBox touched{lo, hi};
  if (touched.empty())
    return true;
  const float invRadius = 1.0f / radius;
  for (int z = lo.z; z < hi.z; ++z) {
    for (int y = lo.y; y < hi.y; ++y) {
      for (int x = lo.x; x < hi.x; ++x) {
        const glm::vec3 d = worldOf({x, y, z}) - center;
        const float dist = std::sqrt(glm::dot(d, d));
        if (dist >= radius)
          continue;
        const float t = 1.0f - dist * invRadius;
        at(x, y, z) -= strength * (t * t * (3.0f - 2.0f * t));
      }
    }
  }
  if (dirty_.empty()) {
    dirty_ = touched;
  } else {
    dirty_.min = glm::min(dirty_.min, touched.min);
    dirty_.max = glm::max(dirty_.max, touched.max);
  }
  return true;
}

float PlanetDensity::sampleDensity(glm::vec3 p) const {
  const glm::vec3 g = (p - origin()) / cell_;
  const float last = static_cast<float>(n_ - 1);
  // Written so NaN fails the test and lands in "outside".
  if (!(g.x >= 0.0f && g.y >= 0.0f && g.z >= 0.0f && g.x <= last && g.y <= last && g.z <= last)) {
    return kBorderDensity;
  }
  const int x = std::min(static_cast<int>(g.x), n_ - 2);
  const int y = std::min(static_cast<int>(g.y), n_ - 2);
  const int z = std::min(static_cast<int>(g.z), n_ - 2);
  const float fx = g.x - static_cast<float>(x), fy = g.y - static_cast<float>(y),
              fz = g.z - static_cast<float>(z);
  auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
  const float c00 = lerp(at(x, y, z), at(x + 1, y, z), fx);
  const float c10 = lerp(at(x, y + 1, z), at(x + 1, y + 1, z), fx);
  const float c01 = lerp(at(x, y, z + 1), at(x + 1, y, z + 1), fx);
  const float c11 = lerp(at(x, y + 1, z + 1), at(x + 1, y + 1, z + 1), fx);
  return lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz);
}

glm::vec3 PlanetDensity::gradient(glm::vec3 p) const {
  const float h = cell_;
  const float inv = 1.0f / (2.0f * h);
  return glm::vec3(sampleDensity(p + glm::vec3(h, 0, 0)) - sampleDensity(p - glm::vec3(h, 0, 0)),
                   sampleDensity(p + glm::vec3(0, h, 0)) - sampleDensity(p - glm::vec3(0, h, 0)),
                   sampleDensity(p + glm::vec3(0, 0, h)) - sampleDensity(p - glm::vec3(0, 0, h))) *
         inv;
}

std::optional<RayHit> PlanetDensity::raycast(glm::vec3 origin, glm::vec3 dir, float maxDist) const {
  if (!finite(origin) || !finite(dir) || !std::isfinite(maxDist) || maxDist <= 0.0f)
    return std::nullopt;
  const float len = std::sqrt(glm::dot(dir, dir));
  if (!(len > 1e-20f) || !std::isfinite(len))
    return std::nullopt;
  dir /= len;

  // Clip to the volume box (slab test): outside it the field is constant air, so nothing to find there.
  float t0 = 0.0f, t1 = maxDist;
  for (int a = 0; a < 3; ++a) {
    if (dir[a] == 0.0f) {
      if (origin[a] < -kVolumeHalfExtent || origin[a] > kVolumeHalfExtent)
        return std::nullopt;
      continue;
    }
    float ta = (-kVolumeHalfExtent - origin[a]) / dir[a];
    float tb = (kVolumeHalfExtent - origin[a]) / dir[a];
    if (ta > tb)
      std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1)
    return std::nullopt;

  auto densityAt = [&](float t) { return sampleDensity(origin + dir * t); };
  auto makeHit = [&](float t) {
    const glm::vec3 p = origin + dir * t;
    glm::vec3 n = gradient(p);
    const float nl = std::sqrt(glm::dot(n, n));
    n = nl > 1e-20f ? n / nl : -dir;
    return RayHit{p, n, t};
  };

  float prevT = t0;
  float prevD = densityAt(t0);
  if (prevD < 0.0f)
    return makeHit(t0); // started inside solid: the hit is where we stand
  const float step = 0.5f * cell_;
  for (int i = 1;; ++i) {
    const float t = std::min(t0 + step * static_cast<float>(i), t1);
    const float d = densityAt(t);
    if (d < 0.0f) {
      float lo = prevT, hi = t, dLo = prevD, dHi = d;
      for (int b = 0; b < 5; ++b) {
        const float mid = 0.5f * (lo + hi);
        const float dm = densityAt(mid);
        if (dm < 0.0f) {
          hi = mid;
          dHi = dm;
        } else {
          lo = mid;
          dLo = dm;
        }
      }
      // The bracket is now 1/64 cell; a final secant step puts the hit on the interpolated surface.
      const float denom = dLo - dHi;
      const float tHit = denom > 0.0f ? lo + (hi - lo) * (dLo / denom) : 0.5f * (lo + hi);
      return makeHit(tHit);
    }
    if (t >= t1)
      break;
    prevT = t;
    prevD = d;
  }
  return std::nullopt;
}

} // namespace terranaut::planet
