// GlBackend: the render graph's Backend over a current GL 4.5+ context (DSA textures and buffers,
// glMemoryBarrier, KHR_debug groups, GL_TIMESTAMP queries). Owns the pool's objects as RAII wrappers.
#pragma once
#include "gl/buffer.h"
#include "gl/objects.h"
#include "gl/texture.h"
#include "render_graph/backend.h"
#include "render_graph/render_graph.h"

#include <unordered_map>

namespace terranaut::render_graph {

class GlBackend final : public Backend {
public:
  // timestamps=false for drivers whose timer queries are meaningless (llvmpipe): use FinishCpu then.
  explicit GlBackend(bool timestamps = true) : timestamps_(timestamps) {}

  std::uint32_t createTexture(const TextureDesc& desc, std::string_view label) override;
  void destroyTexture(std::uint32_t id) override { textures_.erase(id); }
  std::uint32_t createBuffer(const BufferDesc& desc, std::string_view label) override;
  void destroyBuffer(std::uint32_t id) override { buffers_.erase(id); }

  void memoryBarrier(GLbitfield bits) override { glMemoryBarrier(bits); }
  void pushDebugGroup(std::string_view name) override;
  void popDebugGroup() override;

  bool supportsTimestamps() const override { return timestamps_; }
  std::uint32_t createTimestampQuery() override;
  void destroyQuery(std::uint32_t query) override { queries_.erase(query); }
  void writeTimestamp(std::uint32_t query) override { glQueryCounter(query, GL_TIMESTAMP); }
  bool queryAvailable(std::uint32_t query) override;
  std::uint64_t queryResultNs(std::uint32_t query) override;
  void finish() override { glFinish(); }
  std::uint32_t insertFence() override;
  void waitFence(std::uint32_t fence) override;
  void destroyFence(std::uint32_t fence) override { fences_.erase(fence); }

private:
  bool timestamps_;
  std::uint32_t nextFence_ = 1;
  std::unordered_map<std::uint32_t, gl::Fence> fences_;
  std::unordered_map<std::uint32_t, gl::Texture> textures_;
  std::unordered_map<std::uint32_t, gl::Buffer> buffers_;
  std::unordered_map<std::uint32_t, gl::Query> queries_;
};

// One-off GPU work outside the frame (start-up bakes, benchmarks, tests, the sky bake's steps) through
// a graph of its own, so its barriers are derived like the frame's. The frame's runtime does not see
// what it touched, so run() ends with a full barrier: everything it wrote is visible to whatever comes
// next. Keep one alive across runs over the same objects: its runtime carries their hazards (already
// covered by that closing barrier) so a later run derives only what is new.
class ImmediateGraph {
public:
  ImmediateGraph() : runtime_(backend_, RuntimeOptions{TimingMode::Off}) {}
  ImmediateGraph(const ImmediateGraph&) = delete;
  ImmediateGraph& operator=(const ImmediateGraph&) = delete;
  template <class Build> void run(Build&& build) {
    RenderGraph graph(runtime_);
    build(graph);
    graph.execute();
    backend_.memoryBarrier(GL_ALL_BARRIER_BITS);
    runtime_.coverCarried(GL_ALL_BARRIER_BITS);
  }
  GraphRuntime& runtime() { return runtime_; }

private:
  GlBackend backend_{false};
  GraphRuntime runtime_;
};

} // namespace terranaut::render_graph
