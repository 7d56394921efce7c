// Backend: the only door from the render graph to the GPU. The core (ordering, culling, pooling,
// barrier derivation, timer ring) talks to this; GlBackend does GL, NullBackend records for tests.
#pragma once
#include "render_graph/types.h"

#include <cstdint>
#include <string_view>

namespace terranaut::render_graph {

class Backend {
public:
  virtual ~Backend() = default;

  // Physical resources for the transient pool; the returned id is what passes bind (a GL name).
  virtual std::uint32_t createTexture(const TextureDesc& desc, std::string_view label) = 0;
  virtual void destroyTexture(std::uint32_t id) = 0;
  virtual std::uint32_t createBuffer(const BufferDesc& desc, std::string_view label) = 0;
  virtual void destroyBuffer(std::uint32_t id) = 0;

  virtual void memoryBarrier(GLbitfield bits) = 0;
  virtual void pushDebugGroup(std::string_view name) = 0;
  virtual void popDebugGroup() = 0;

  // GPU timestamps (glQueryCounter GL_TIMESTAMP). queryAvailable must never block; queryResultNs is
  // only called after queryAvailable returned true.
  virtual bool supportsTimestamps() const = 0;
  virtual std::uint32_t createTimestampQuery() = 0;
  virtual void destroyQuery(std::uint32_t query) = 0;
  virtual void writeTimestamp(std::uint32_t query) = 0;
  virtual bool queryAvailable(std::uint32_t query) = 0;
  virtual std::uint64_t queryResultNs(std::uint32_t query) = 0;

  virtual void finish() = 0; // glFinish, for the FinishCpu timing mode
  virtual void beginFrame() {}

  // Frame pacing (RuntimeOptions::framesInFlight): a fence after a frame's commands, and a client wait
  // for it. Ids are the backend's; 0 is "no fence" and waiting on it returns at once.
  virtual std::uint32_t insertFence() { return 0; }
  virtual void waitFence(std::uint32_t fence) { (void)fence; }
  virtual void destroyFence(std::uint32_t fence) { (void)fence; }
};

} // namespace terranaut::render_graph
