// DensityUndo: brick capture, compression, swap-based undo/redo, budget (see density_undo.h).
#include "planet/density_undo.h"

#include "planet/word_codec.h"

#include <algorithm>
#include <bit>
#include <numeric>

namespace terranaut::planet {
namespace {

constexpr int kB = DensityUndo::kBrick;
constexpr std::size_t kBrickSamples = static_cast<std::size_t>(kB) * kB * kB;
constexpr int kUndoZstdLevel = 1; // strokes end mid-game: favour speed, the fields still compress ~5x

int bricksPerAxis(int grid) {
  return (grid + kB - 1) / kB;
}

// A brick's samples (clipped to the grid) in a kBrick^3 buffer. A clipped brick keeps that layout; the
// slots outside the grid are padding and never written back.
std::size_t slot(const DirtyBox& b, int x, int y, int z) {
  return static_cast<std::size_t>((x - b.min.x) + kB * ((y - b.min.y) + kB * (z - b.min.z)));
}
void readBrick(const PlanetDensity& d, const DirtyBox& b, float* buf) {
  for (int z = b.min.z; z < b.max.z; ++z)
    for (int y = b.min.y; y < b.max.y; ++y)
      for (int x = b.min.x; x < b.max.x; ++x)
        buf[slot(b, x, y, z)] = d.at(x, y, z);
}
void writeBrick(PlanetDensity& d, const DirtyBox& b, const float* buf) {
  for (int z = b.min.z; z < b.max.z; ++z)
    for (int y = b.min.y; y < b.max.y; ++y)
      for (int x = b.min.x; x < b.max.x; ++x)
        d.at(x, y, z) = buf[slot(b, x, y, z)];
}

} // namespace

DirtyBox DensityUndo::brickBox(int grid, std::uint32_t brick) const {
  const int per = bricksPerAxis(grid);
  const int b = static_cast<int>(brick);
  const glm::ivec3 lo = glm::ivec3(b % per, (b / per) % per, b / (per * per)) * kB;
  return {lo, glm::min(lo + glm::ivec3(kB), glm::ivec3(grid))};
}

void DensityUndo::beginStroke(const PlanetDensity& d) {
  if (open_)
    return;
  open_ = true;
  grid_ = d.size();
  const int per = bricksPerAxis(grid_);
  captured_.assign(static_cast<std::size_t>(per) * per * per, 0);
  openBricks_.clear();
  openSamples_.clear();
}

void DensityUndo::capture(const PlanetDensity& d, const DirtyBox& box) {
  if (!open_ || box.empty() || d.size() != grid_)
    return;
  const glm::ivec3 lo = glm::max(box.min, glm::ivec3(0)) / kB;
  const glm::ivec3 hi = (glm::min(box.max, glm::ivec3(grid_)) - 1) / kB;
  const int per = bricksPerAxis(grid_);
  for (int z = lo.z; z <= hi.z; ++z)
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x; x <= hi.x; ++x) {
        const auto idx = static_cast<std::uint32_t>(x + per * (y + per * z));
        if (captured_[idx])
          continue;
        captured_[idx] = 1;
        openBricks_.push_back(idx);
        openSamples_.resize(openSamples_.size() + kBrickSamples, 0.0f);
        readBrick(d, brickBox(grid_, idx), openSamples_.data() + openSamples_.size() - kBrickSamples);
      }
}

bool DensityUndo::endStroke() {
  if (!open_)
    return false;
  open_ = false;
  if (openBricks_.empty())
    return false;
  // Ascending brick order: the entry's layout is then independent of the order the stroke wandered in.
  std::vector<std::size_t> order(openBricks_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return openBricks_[a] < openBricks_[b]; });
  Entry e;
  e.grid = grid_;
  std::vector<std::uint32_t> words;
  words.reserve(openSamples_.size());
  for (std::size_t k : order) {
    e.bricks.push_back(openBricks_[k]);
    const float* s = openSamples_.data() + k * kBrickSamples;
    for (std::size_t i = 0; i < kBrickSamples; ++i)
      words.push_back(std::bit_cast<std::uint32_t>(s[i]));
  }
  compressWords(words, kUndoZstdLevel, e.compressed);
  openBricks_.clear();
  openSamples_.clear();
  for (const Entry& r : redo_)
    bytes_ -= r.cost();
  redo_.clear();
  lastEntryBytes_ = e.cost();
  bytes_ += e.cost();
  undo_.push_back(std::move(e));
  enforceBudget();
  return true;
}

bool DensityUndo::swapIn(PlanetDensity& d, Entry& e) {
  if (d.size() != e.grid)
    return false;
  std::vector<std::uint32_t> words;
  if (!decompressWords(e.compressed, e.bricks.size() * kBrickSamples, words).empty())
    return false;
  std::vector<float> image(words.size()), current(words.size(), 0.0f);
  for (std::size_t i = 0; i < words.size(); ++i)
    image[i] = std::bit_cast<float>(words[i]);
  for (std::size_t k = 0; k < e.bricks.size(); ++k) {
    const DirtyBox b = brickBox(e.grid, e.bricks[k]);
    readBrick(d, b, current.data() + k * kBrickSamples);
    writeBrick(d, b, image.data() + k * kBrickSamples);
    d.markDirty(b);
  }
  bytes_ -= e.cost();
  for (std::size_t i = 0; i < current.size(); ++i)
    words[i] = std::bit_cast<std::uint32_t>(current[i]);
  e.compressed.clear();
  compressWords(words, kUndoZstdLevel, e.compressed);
  bytes_ += e.cost();
  return true;
}

bool DensityUndo::undo(PlanetDensity& d) {
  endStroke();
  if (undo_.empty())
    return false;
  Entry e = std::move(undo_.back());
  undo_.pop_back();
  if (!swapIn(d, e)) { // a grid change without clear(): this history is stale
    clear();
    return false;
  }
  redo_.push_back(std::move(e));
  enforceBudget();
  return true;
}

bool DensityUndo::redo(PlanetDensity& d) {
  endStroke();
  if (redo_.empty())
    return false;
  Entry e = std::move(redo_.back());
  redo_.pop_back();
  if (!swapIn(d, e)) {
    clear();
    return false;
  }
  undo_.push_back(std::move(e));
  enforceBudget();
  return true;
}

void DensityUndo::clear() {
  undo_.clear();
  redo_.clear();
  bytes_ = 0;
  open_ = false;
  openBricks_.clear();
  openSamples_.clear();
}

void DensityUndo::enforceBudget() {
  // Oldest first: the undo stack's front, then (only if redo alone is over budget) the far end of redo.
  while (bytes_ > budget_ && !undo_.empty()) {
    bytes_ -= undo_.front().cost();
    undo_.pop_front();
    ++dropped_;
  }
  while (bytes_ > budget_ && !redo_.empty()) {
    bytes_ -= redo_.front().cost();
    redo_.pop_front();
    ++dropped_;
  }
}

} // namespace terranaut::planet
