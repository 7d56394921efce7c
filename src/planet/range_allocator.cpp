// RangeAllocator: ordered free list with coalescing on release.
#include "planet/range_allocator.h"

#include <algorithm>
#include <cassert>
#include <iterator>

namespace terranaut::planet {

RangeAllocator::RangeAllocator(std::uint64_t capacity) : capacity_(capacity) {
  if (capacity > 0)
    free_.emplace(0, capacity);
}

std::optional<std::uint64_t> RangeAllocator::allocate(std::uint64_t size) {
  if (size == 0)
    return std::nullopt;
  for (auto it = free_.begin(); it != free_.end(); ++it) {
    if (it->second < size)
      continue;
    const std::uint64_t offset = it->first, rest = it->second - size;
    free_.erase(it);
    if (rest > 0)
      free_.emplace(offset + size, rest);
    used_ += size;
    return offset;
  }
  return std::nullopt;
}

void RangeAllocator::release(std::uint64_t offset, std::uint64_t size) {
  if (size == 0)
    return;
  assert(offset + size <= capacity_ && used_ >= size);
  used_ -= size;
  auto next = free_.lower_bound(offset);
  if (next != free_.begin()) {
    auto prev = std::prev(next);
    if (prev->first + prev->second == offset) { // merge into the run before
      offset = prev->first;
      size += prev->second;
      free_.erase(prev);
    }
  }
  if (next != free_.end() && offset + size == next->first) { // and the run after
    size += next->second;
    free_.erase(next);
  }
  free_.emplace(offset, size);
}

std::uint64_t RangeAllocator::largestFree() const {
  std::uint64_t best = 0;
  for (const auto& [offset, size] : free_)
    best = std::max(best, size);
  return best;
}

} // namespace terranaut::planet
