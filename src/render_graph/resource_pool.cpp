// ResourcePool: linear scans are deliberate; a frame holds a few dozen transients at most.
#include "render_graph/resource_pool.h"

#include <string>

namespace terranaut::render_graph {

ResourcePool::ResourcePool(Backend& backend, int maxIdleFrames)
    : backend_(backend), maxIdleFrames_(maxIdleFrames) {}

ResourcePool::~ResourcePool() {
  for (Entry& e : entries_)
    if (e.id != 0)
      destroy(e);
}

void ResourcePool::destroy(Entry& e) {
  if (e.kind == ResourceKind::Texture)
    backend_.destroyTexture(e.id);
  else
    backend_.destroyBuffer(e.id);
  e.id = 0;
}

int ResourcePool::findFree(ResourceKind kind, const TextureDesc* t, const BufferDesc* b) const {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = entries_[i];
    if (e.id == 0 || e.inUse || e.kind != kind)
      continue;
    if (t ? e.texture == *t : e.buffer == *b)
      return static_cast<int>(i);
  }
  return -1;
}

int ResourcePool::emptySlot() {
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].id == 0)
      return static_cast<int>(i);
  entries_.emplace_back();
  return static_cast<int>(entries_.size() - 1);
}

// One path for both kinds: reuse a free entry with an equal desc, else create into an empty slot.
int ResourcePool::acquire(ResourceKind kind, const TextureDesc* t, const BufferDesc* b,
                          std::string_view label) {
  PoolCounters& counters = kind == ResourceKind::Texture ? textureCounters_ : bufferCounters_;
  int slot = findFree(kind, t, b);
  if (slot >= 0) {
    ++counters.reused;
  } else {
    const std::string name = "rg:" + std::string(label);
    const std::uint32_t id = t ? backend_.createTexture(*t, name) : backend_.createBuffer(*b, name);
    slot = emptySlot();
    Entry& e = entries_[static_cast<std::size_t>(slot)];
    e = Entry{};
    e.kind = kind;
    if (t)
      e.texture = *t;
    else
      e.buffer = *b;
    e.id = id;
    ++counters.created;
  }
  Entry& e = entries_[static_cast<std::size_t>(slot)];
  e.inUse = true;
  e.lastUsedFrame = frame_;
  if (e.holderFrame != frame_)
    e.lastHolder = -1; // previous frames' work is finished
  e.holderFrame = frame_;
  return slot;
}

int ResourcePool::acquireTexture(const TextureDesc& desc, std::string_view label) {
  return acquire(ResourceKind::Texture, &desc, nullptr, label);
}

int ResourcePool::acquireBuffer(const BufferDesc& desc, std::string_view label) {
  return acquire(ResourceKind::Buffer, nullptr, &desc, label);
}

void ResourcePool::release(int slot) {
  entries_[static_cast<std::size_t>(slot)].inUse = false;
}

void ResourcePool::collect() {
  for (Entry& e : entries_) {
    if (e.id == 0 || e.inUse)
      continue;
    if (e.lastUsedFrame + static_cast<std::uint64_t>(maxIdleFrames_) >= frame_)
      continue;
    ++(e.kind == ResourceKind::Texture ? textureCounters_ : bufferCounters_).destroyed;
    destroy(e);
  }
}

int ResourcePool::live(ResourceKind kind) const {
  int n = 0;
  for (const Entry& e : entries_)
    n += (e.id != 0 && e.kind == kind);
  return n;
}

} // namespace terranaut::render_graph
