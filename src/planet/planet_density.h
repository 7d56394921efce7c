// PlanetDensity: the CPU density volume, single source of truth for the terrain (spec §1).
// N^3 float samples over a cube centred on the world origin; negative = solid, positive = air,
// isosurface at 0. Not thread-safe; owned by the game, read by the renderer's GPU mirror.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace terranaut::planet {

inline constexpr float kPlanetRadius = 20.0f;     // world units
inline constexpr float kVolumeHalfExtent = 32.0f; // the volume spans [-32, 32]^3 whatever N is
inline constexpr float kBorderDensity = 40.0f;    // outermost sample ring, forces a closed mesh
inline constexpr std::uint64_t kDefaultSeed = 1;  // the planet generate() builds unless told otherwise
// Bump whenever generate() gives different bytes for a seed: saves store their density as a difference
// from the regenerated seed planet and refuse to decode against another generator (game/save_file.h).
inline constexpr std::uint32_t kGeneratorVersion = 1;

// The grid a run starts with unless --grid says otherwise: 64 on a software renderer (llvmpipe remeshes
// on two CPU cores), 128 on a hardware GPU. requested > 0 wins.
inline int resolveGrid(int requested, bool softwareRenderer) {
  return requested > 0 ? requested : softwareRenderer ? 64 : 128;
}

// Integer box of sample indices, inclusive min, exclusive max. Empty when any max <= min.
struct DirtyBox {
  glm::ivec3 min{0};
  glm::ivec3 max{0};
  bool empty() const { return max.x <= min.x || max.y <= min.y || max.z <= min.z; }
};

struct RayHit {
  glm::vec3 position;
  glm::vec3 normal; // normalised density gradient (points into air)
  float distance;
};

class PlanetDensity {
public:
  static constexpr int kMinGrid = 32;
  static constexpr int kMaxGrid = 256;

  explicit PlanetDensity(int n = 64); // throws std::invalid_argument outside [kMinGrid, kMaxGrid]

  // threads = 0 uses every hardware thread; the bytes are the same for any thread count.
  void generate(std::uint64_t seed, int threads = 0);
  // The single-threaded per-sample evaluation generate() is an optimisation of (test oracle: same bytes).
  void generateReference(std::uint64_t seed);
  // Sphere brush with smoothstep falloff. strength > 0 adds material (density goes down).
  // Returns false (field untouched) for non-finite arguments or radius <= 0.
  bool edit(glm::vec3 center, float radius, float strength);

  float sampleDensity(glm::vec3 p) const; // trilinear, outside the volume = air (+kBorderDensity)
  glm::vec3 gradient(glm::vec3 p) const;  // central differences, one cell apart
  // Half-cell march, first negative crossing, 5 bisection steps. nullopt on miss or bad input.
  // The ray is clipped to the volume box first; dir need not be unit length (distance is in world units
  // along the normalised dir). After the bisection a secant step within the 1/64-cell bracket puts the
  // hit on the interpolated surface. An origin already inside solid hits at distance 0.
  std::optional<RayHit> raycast(glm::vec3 origin, glm::vec3 dir, float maxDist) const;

  int size() const { return n_; }
  float cellSize() const { return cell_; }
  glm::vec3 origin() const { return glm::vec3(-kVolumeHalfExtent); } // world position of sample (0,0,0)
  glm::vec3 worldOf(glm::ivec3 i) const { return origin() + glm::vec3(i) * cell_; }
  float at(int x, int y, int z) const { return data_[index(x, y, z)]; }
  float& at(int x, int y, int z) { return data_[index(x, y, z)]; }
  const std::vector<float>& data() const { return data_; } // index = x + n*(y + n*z)
  std::vector<float>& mutableData() { return data_; }      // for tests; call markAllDirty() after

  const DirtyBox& dirty() const { return dirty_; }
  bool isDirty() const { return !dirty_.empty(); }
  void clearDirty() { dirty_ = {}; }
  void markAllDirty() { dirty_ = {glm::ivec3(0), glm::ivec3(n_)}; }
  // Grows the dirty box by box (clamped to the grid): for kernels outside this class (planet/brushes.h,
  // undo).
  void markDirty(const DirtyBox& box) {
    const DirtyBox b{glm::max(box.min, glm::ivec3(0)), glm::min(box.max, glm::ivec3(n_))};
    if (b.empty())
      return;
    dirty_ = dirty_.empty() ? b : DirtyBox{glm::min(dirty_.min, b.min), glm::max(dirty_.max, b.max)};
  }
  std::uint64_t seed() const { return seed_; }

private:
  std::size_t index(int x, int y, int z) const {
    return static_cast<std::size_t>(x) +
           static_cast<std::size_t>(n_) *
               (static_cast<std::size_t>(y) + static_cast<std::size_t>(n_) * static_cast<std::size_t>(z));
  }
  int n_;
  float cell_;
  std::vector<float> data_;
  DirtyBox dirty_;
  std::uint64_t seed_ = 0;
};

} // namespace terranaut::planet
