// ChunkPool: engine-free bookkeeping of the pooled terrain vertex buffer. Each chunk owns one range
// (first, capacity) sized from the host's exact table count of its triangles (chunk_grid.h), so the GPU
// march writes into a range that always fits and the host never reads a count back. A chunk that outgrows
// its range moves; one that empties frees it; when no free run is long enough the pool must grow
// (PlanetGpu re-lays every chunk out in a bigger buffer). If it cannot grow, chunks that do not fit keep
// their old range and mesh (the last good one) and stay pending until an edit frees room.
#pragma once

#include "planet/range_allocator.h"

#include <cstdint>
#include <vector>

namespace terranaut::planet {

class ChunkPool {
public:
  struct Chunk {
    std::uint32_t triangles = 0; // the host's count of the current field
    std::uint64_t first = 0;     // vertex offset of the range
    std::uint64_t capacity = 0;  // vertices, a multiple of 3; 0 = no range
    bool pending = false;        // to be marched
  };
  struct Job {
    int chunk;
    std::uint64_t first, capacity;
    std::uint32_t triangles;
  };

  // Vertices reserved for t triangles: 1/4 + 16 triangles of slack, so a brush that grows a chunk a little
  // re-marches it in place instead of moving it.
  static std::uint64_t reserveFor(std::uint32_t triangles);

  explicit ChunkPool(int chunkCount);

  // New counts for the listed chunks; each becomes pending.
  void setCounts(const std::vector<int>& chunks, const std::vector<std::uint32_t>& triangles);
  // Puts a chunk back in the pending set (a scheduled job that was not recorded yet).
  void markPending(int chunk) { chunks_[static_cast<std::size_t>(chunk)].pending = true; }
  // Keeps, moves or frees each pending chunk's range. Returns 0 when every pending chunk fits; otherwise
  // the capacity (vertices) a fresh layout of every chunk needs: the caller grows the pool and relayout()s.
  std::uint64_t place();
  // Drops every range and lays every non-empty chunk out from 0 in a pool of `capacity` vertices (which
  // must be at least layoutVertices()); every chunk becomes pending.
  void relayout(std::uint64_t capacity);
  std::uint64_t layoutVertices() const; // sum of reserveFor over all chunks

  // Pending chunks whose range holds their triangles, non-empty ones first (nonEmpty of them); they stop
  // being pending. Chunks that did not fit stay pending.
  std::vector<Job> takeJobs(std::size_t& nonEmpty);
  // Every non-empty chunk as a job (benchmarks re-march the whole planet); pending state untouched.
  std::vector<Job> allJobs() const;

  const Chunk& chunk(int i) const { return chunks_[static_cast<std::size_t>(i)]; }
  int count() const { return static_cast<int>(chunks_.size()); }
  std::uint64_t capacity() const { return alloc_.capacity(); }
  std::uint64_t usedVertices() const { return alloc_.used(); }
  std::uint64_t triangles() const { return triangles_; }
  std::size_t pendingCount() const;
  std::size_t unplacedCount() const; // pending chunks whose range is too small (pool full)

private:
  bool fits(const Chunk& c) const { return 3ull * c.triangles <= c.capacity; }
  std::vector<Chunk> chunks_;
  RangeAllocator alloc_;
  std::uint64_t triangles_ = 0;
};

} // namespace terranaut::planet
