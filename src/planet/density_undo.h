// DensityUndo: stroke-granular undo/redo of the CPU density, byte-exact. While a stroke is open, every
// edit first calls capture() with the box it is about to write; the first time an 8^3 brick is touched in
// the stroke its current (= before-stroke) samples are copied. endStroke() compresses those copies
// (planet/word_codec.h) into one entry. undo() swaps the entry's bricks with the field, so the entry then
// holds the after-image and moves to the redo stack (and back on redo). Entries are bounded by a byte
// budget: the oldest are dropped first. A new stroke clears the redo stack.
#pragma once

#include "planet/planet_density.h"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

namespace terranaut::planet {

inline constexpr std::size_t kDefaultUndoBudget = 256u << 20; // bytes of compressed history

class DensityUndo {
public:
  static constexpr int kBrick = 8; // samples per brick edge

  explicit DensityUndo(std::size_t budgetBytes = kDefaultUndoBudget) : budget_(budgetBytes) {}

  void beginStroke(const PlanetDensity& d); // no-op while a stroke is open
  void capture(const PlanetDensity& d,
               const DirtyBox& box); // before writing box; ignored with no open stroke
  bool endStroke();                  // false (and nothing pushed) if the stroke captured nothing
  bool strokeOpen() const { return open_; }

  bool undo(PlanetDensity& d); // closes an open stroke first; false when there is nothing to undo
  bool redo(PlanetDensity& d);
  void clear(); // R and load: the history no longer describes this field

  std::size_t undoDepth() const { return undo_.size(); }
  std::size_t redoDepth() const { return redo_.size(); }
  std::size_t bytes() const { return bytes_; } // compressed entries held
  std::size_t budget() const { return budget_; }
  std::size_t droppedStrokes() const { return dropped_; }
  std::size_t lastEntryBytes() const { return lastEntryBytes_; } // of the latest endStroke(), for the report

private:
  struct Entry {
    int grid = 0;
    std::vector<std::uint32_t> bricks; // brick indices, ascending
    std::vector<std::byte> compressed; // the bricks' samples in that order, word_codec frame
    std::size_t cost() const { return compressed.size() + bricks.size() * sizeof(std::uint32_t) + 64; }
  };
  bool swapIn(PlanetDensity& d, Entry& e); // writes e's image into d and stores d's samples in e
  void enforceBudget();
  DirtyBox brickBox(int grid, std::uint32_t brick) const;

  std::size_t budget_;
  std::size_t bytes_ = 0;
  std::size_t dropped_ = 0;
  std::size_t lastEntryBytes_ = 0;
  std::deque<Entry> undo_; // back = newest
  std::deque<Entry> redo_; // back = next to redo
  bool open_ = false;
  int grid_ = 0;
  std::vector<std::uint8_t> captured_;    // per brick, this stroke
  std::vector<std::uint32_t> openBricks_; // capture order
  std::vector<float> openSamples_;        // kBrick^3 per captured brick (clipped bricks padded)
};

} // namespace terranaut::planet
