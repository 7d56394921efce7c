// NullBackend: bookkeeping only; see null_backend.h.
#include "render_graph/null_backend.h"

#include <algorithm>

namespace terranaut::render_graph {

std::uint32_t NullBackend::createTexture(const TextureDesc&, std::string_view) {
  ++liveTextures;
  return nextId_++;
}
void NullBackend::destroyTexture(std::uint32_t) {
  --liveTextures;
}
std::uint32_t NullBackend::createBuffer(const BufferDesc&, std::string_view) {
  ++liveBuffers;
  return nextId_++;
}
void NullBackend::destroyBuffer(std::uint32_t) {
  --liveBuffers;
}

void NullBackend::memoryBarrier(GLbitfield bits) {
  if (recordEvents)
    events.push_back({Event::Kind::Barrier, bits, {}});
}
void NullBackend::pushDebugGroup(std::string_view name) {
  if (recordEvents)
    events.push_back({Event::Kind::Push, 0, std::string(name)});
}
void NullBackend::popDebugGroup() {
  if (recordEvents)
    events.push_back({Event::Kind::Pop, 0, {}});
}

std::uint32_t NullBackend::createTimestampQuery() {
  ++liveQueries;
  std::uint32_t id = nextId_++;
  queries_[id] = {};
  return id;
}
void NullBackend::destroyQuery(std::uint32_t query) {
  --liveQueries;
  queries_.erase(query);
}
void NullBackend::writeTimestamp(std::uint32_t query) {
  clockNs_ += nsPerTimestamp;
  queries_[query] = {frame, clockNs_, true};
}
bool NullBackend::queryAvailable(std::uint32_t query) {
  auto it = queries_.find(query);
  if (it == queries_.end() || !it->second.written)
    return false;
  return it->second.writtenFrame <= framesCompleteThrough ||
         frame >= it->second.writtenFrame + static_cast<std::uint64_t>(queryLatencyFrames);
}
std::uint32_t NullBackend::insertFence() {
  const std::uint32_t id = nextId_++;
  fences_[id] = frame;
  return id;
}
void NullBackend::waitFence(std::uint32_t fence) {
  ++fenceWaits;
  if (auto it = fences_.find(fence); it != fences_.end())
    framesCompleteThrough = std::max(framesCompleteThrough, it->second);
}
std::uint64_t NullBackend::queryResultNs(std::uint32_t query) {
  if (!queryAvailable(query))
    ++resultReadsBeforeAvailable;
  auto it = queries_.find(query);
  return it == queries_.end() ? 0 : it->second.value;
}

} // namespace terranaut::render_graph
