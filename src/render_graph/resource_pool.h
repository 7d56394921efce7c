// ResourcePool: physical textures/buffers behind the graph's transient resources, keyed by desc.
// Lives across frames; an entry is reused by any transient with an equal desc whose lifetime does not
// overlap, and destroyed after it sat unused for maxIdleFrames frames.
#pragma once
#include "render_graph/backend.h"

#include <cstdint>
#include <string_view>
#include <vector>

namespace terranaut::render_graph {

struct PoolCounters {
  std::uint64_t created = 0;   // physical objects made
  std::uint64_t reused = 0;    // acquisitions served by an existing object
  std::uint64_t destroyed = 0; // freed after idling
};

class ResourcePool {
public:
  explicit ResourcePool(Backend& backend, int maxIdleFrames = 3);
  ~ResourcePool();
  ResourcePool(const ResourcePool&) = delete;
  ResourcePool& operator=(const ResourcePool&) = delete;

  // Slot indices stay valid until the slot is collected (never while acquired).
  int acquireTexture(const TextureDesc& desc, std::string_view label);
  int acquireBuffer(const BufferDesc& desc, std::string_view label);
  void release(int slot);
  std::uint32_t id(int slot) const { return entries_[static_cast<std::size_t>(slot)].id; }

  // Marks the start of a frame's allocations; collect() frees what has idled too long.
  void beginFrame() { ++frame_; }
  void collect();

  // Per-slot state the barrier simulation carries across aliasing (who held it last this frame).
  int lastHolder(int slot) const { return entries_[static_cast<std::size_t>(slot)].lastHolder; }
  void setLastHolder(int slot, int resource) {
    entries_[static_cast<std::size_t>(slot)].lastHolder = resource;
  }

  const PoolCounters& textureCounters() const { return textureCounters_; }
  const PoolCounters& bufferCounters() const { return bufferCounters_; }
  int liveTextures() const { return live(ResourceKind::Texture); }
  int liveBuffers() const { return live(ResourceKind::Buffer); }

private:
  struct Entry {
    ResourceKind kind = ResourceKind::Texture;
    TextureDesc texture{};
    BufferDesc buffer{};
    std::uint32_t id = 0; // 0 = empty slot
    bool inUse = false;
    std::uint64_t lastUsedFrame = 0;
    std::uint64_t holderFrame = 0;
    int lastHolder = -1;
  };
  int acquire(ResourceKind kind, const TextureDesc* t, const BufferDesc* b, std::string_view label);
  int findFree(ResourceKind kind, const TextureDesc* t, const BufferDesc* b) const;
  int emptySlot();
  void destroy(Entry& e); // frees the GL object, empties the slot
  int live(ResourceKind kind) const;

  Backend& backend_;
  int maxIdleFrames_;
  std::uint64_t frame_ = 0;
  std::vector<Entry> entries_;
  PoolCounters textureCounters_;
  PoolCounters bufferCounters_;
};

} // namespace terranaut::render_graph
