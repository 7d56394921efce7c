// RangeAllocator: first-fit sub-allocation of one pooled buffer in element units (PlanetGpu's chunk
// vertex ranges). Engine-free bookkeeping only; freed neighbours coalesce so sculpting that grows and
// shrinks chunks does not fragment the pool into unusable slivers.
#pragma once

#include <cstdint>
#include <map>
#include <optional>

namespace terranaut::planet {

class RangeAllocator {
public:
  explicit RangeAllocator(std::uint64_t capacity = 0);

  // Lowest offset with `size` free elements; nullopt when no free run is long enough. size 0 -> nullopt.
  std::optional<std::uint64_t> allocate(std::uint64_t size);
  // Returns [offset, offset + size) to the free list; must be a range allocate() handed out.
  void release(std::uint64_t offset, std::uint64_t size);

  std::uint64_t capacity() const { return capacity_; }
  std::uint64_t used() const { return used_; }
  std::uint64_t largestFree() const;
  std::size_t freeRuns() const { return free_.size(); }

private:
  std::uint64_t capacity_;
  std::uint64_t used_ = 0;
  std::map<std::uint64_t, std::uint64_t> free_; // offset -> length, disjoint and never adjacent
};

} // namespace terranaut::planet
