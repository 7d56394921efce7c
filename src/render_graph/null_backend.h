// NullBackend: a GPU-less Backend for tests and benchmarks. Hands out fake ids, counts live objects,
// logs barriers/debug groups, and simulates timestamp queries that become available N frames late.
#pragma once
#include "render_graph/backend.h"

#include <string>
#include <unordered_map>
#include <vector>

namespace terranaut::render_graph {

class NullBackend final : public Backend {
public:
  struct Event {
    enum class Kind { Barrier, Push, Pop } kind;
    GLbitfield bits = 0;
    std::string name;
  };

  std::uint32_t createTexture(const TextureDesc& desc, std::string_view label) override;
  void destroyTexture(std::uint32_t id) override;
  std::uint32_t createBuffer(const BufferDesc& desc, std::string_view label) override;
  void destroyBuffer(std::uint32_t id) override;

  void memoryBarrier(GLbitfield bits) override;
  void pushDebugGroup(std::string_view name) override;
  void popDebugGroup() override;

  bool supportsTimestamps() const override { return timestamps; }
  std::uint32_t createTimestampQuery() override;
  void destroyQuery(std::uint32_t query) override;
  void writeTimestamp(std::uint32_t query) override;
  bool queryAvailable(std::uint32_t query) override;
  std::uint64_t queryResultNs(std::uint32_t query) override;

  void finish() override { ++finishCalls; }
  void beginFrame() override { ++frame; }
  // A fence stands for "the GPU finished frame F": waiting on it makes every query of frames <= F
  // available, however large queryLatencyFrames is.
  std::uint32_t insertFence() override;
  void waitFence(std::uint32_t fence) override;
  void destroyFence(std::uint32_t fence) override { fences_.erase(fence); }

  // Knobs and observations for tests.
  bool recordEvents = true;
  bool timestamps = true;
  int queryLatencyFrames = 1;          // a timestamp is readable this many frames after it was written
  std::uint64_t nsPerTimestamp = 1000; // each timestamp is this much later than the previous one
  std::vector<Event> events;
  int liveTextures = 0;
  int liveBuffers = 0;
  int liveQueries = 0;
  int finishCalls = 0;
  int resultReadsBeforeAvailable = 0; // must stay 0: reading early would stall a real GPU
  std::uint64_t frame = 0;
  int fenceWaits = 0;
  std::uint64_t framesCompleteThrough = 0; // 0: none yet; frames count from 1 (beginFrame)

private:
  struct QueryState {
    std::uint64_t writtenFrame = 0;
    std::uint64_t value = 0;
    bool written = false;
  };
  std::uint32_t nextId_ = 1;
  std::uint64_t clockNs_ = 0;
  std::unordered_map<std::uint32_t, QueryState> queries_;
  std::unordered_map<std::uint32_t, std::uint64_t> fences_; // fence -> the frame it follows
};

} // namespace terranaut::render_graph
