// ChunkPool: per-chunk range placement over a RangeAllocator (see chunk_pool.h for the policy).
#include "planet/chunk_pool.h"

#include <algorithm>

namespace terranaut::planet {

std::uint64_t ChunkPool::reserveFor(std::uint32_t triangles) {
  if (triangles == 0)
    return 0;
  return 3ull * (static_cast<std::uint64_t>(triangles) + triangles / 4u + 16u);
}

ChunkPool::ChunkPool(int chunkCount) : chunks_(static_cast<std::size_t>(std::max(chunkCount, 0))) {}

void ChunkPool::setCounts(const std::vector<int>& chunks, const std::vector<std::uint32_t>& triangles) {
  for (std::size_t i = 0; i < chunks.size() && i < triangles.size(); ++i) {
    Chunk& c = chunks_[static_cast<std::size_t>(chunks[i])];
    triangles_ = triangles_ - c.triangles + triangles[i];
    c.triangles = triangles[i];
    c.pending = true;
  }
}

std::uint64_t ChunkPool::place() {
  bool full = false;
  for (Chunk& c : chunks_) {
    if (!c.pending)
      continue;
    if (c.triangles == 0) { // emptied: give the range back
      alloc_.release(c.first, c.capacity);
      c.first = c.capacity = 0;
      continue;
    }
    if (fits(c))
      continue;
    const std::uint64_t want = reserveFor(c.triangles);
    const auto at = alloc_.allocate(want);
    if (!at) { // keep the old range (and its mesh) until the pool grows
      full = true;
      continue;
    }
    alloc_.release(c.first, c.capacity);
    c.first = *at;
    c.capacity = want;
  }
  return full ? layoutVertices() : 0;
}

std::uint64_t ChunkPool::layoutVertices() const {
  std::uint64_t total = 0;
  for (const Chunk& c : chunks_)
    total += reserveFor(c.triangles);
  return total;
}

void ChunkPool::relayout(std::uint64_t capacity) {
  alloc_ = RangeAllocator(std::max(capacity, layoutVertices()));
  for (Chunk& c : chunks_) {
    c.capacity = reserveFor(c.triangles);
    c.first = c.capacity ? *alloc_.allocate(c.capacity) : 0; // fits: capacity >= the sum of reserves
    c.pending = true;
  }
}

std::vector<ChunkPool::Job> ChunkPool::takeJobs(std::size_t& nonEmpty) {
  std::vector<Job> jobs, empty;
  for (std::size_t i = 0; i < chunks_.size(); ++i) {
    Chunk& c = chunks_[i];
    if (!c.pending || !fits(c))
      continue;
    c.pending = false;
    (c.triangles ? jobs : empty).push_back({static_cast<int>(i), c.first, c.capacity, c.triangles});
  }
  nonEmpty = jobs.size();
  jobs.insert(jobs.end(), empty.begin(), empty.end());
  return jobs;
}

std::vector<ChunkPool::Job> ChunkPool::allJobs() const {
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < chunks_.size(); ++i) {
    const Chunk& c = chunks_[i];
    if (c.triangles && fits(c))
      jobs.push_back({static_cast<int>(i), c.first, c.capacity, c.triangles});
  }
  return jobs;
}

std::size_t ChunkPool::pendingCount() const {
  return static_cast<std::size_t>(
      std::count_if(chunks_.begin(), chunks_.end(), [](const Chunk& c) { return c.pending; }));
}

std::size_t ChunkPool::unplacedCount() const {
  return static_cast<std::size_t>(std::count_if(chunks_.begin(), chunks_.end(),
                                                [this](const Chunk& c) { return c.pending && !fits(c); }));
}

} // namespace terranaut::planet
