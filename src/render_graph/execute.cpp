// RenderGraph::execute(): barriers, debug group, bind check, CPU and GPU timing around each surviving pass,
// then the imported objects' outstanding hazards handed to the runtime for the next graph.
#include "render_graph/bind_check.h"
#include "render_graph/render_graph.h"

#include <optional>

#include <chrono>

namespace terranaut::render_graph {

namespace {
using Clock = std::chrono::steady_clock;
double msBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// Pops the debug group even when a pass throws, so the GL debug stack stays balanced.
struct DebugGroup {
  Backend& backend;
  DebugGroup(Backend& b, std::string_view name) : backend(b) { backend.pushDebugGroup(name); }
  ~DebugGroup() { backend.popDebugGroup(); }
  DebugGroup(const DebugGroup&) = delete;
  DebugGroup& operator=(const DebugGroup&) = delete;
};
} // namespace

void RenderGraph::execute() {
  compile();
  Backend& backend = runtime_.backend();
  PassStatsTable& stats = runtime_.stats();
  const TimingMode mode = runtime_.timing();
  const bool gpuQueries = mode == TimingMode::GpuQueries && backend.supportsTimestamps();
  const int frameStats = stats.indexOf(GraphRuntime::kFrameStatsName);
  const bool guard = runtime_.bindGuard();
  const std::vector<std::uint64_t> graphNames =
      guard ? PassBindCheck::frameNames(*this) : std::vector<std::uint64_t>{};

  runtime_.paceFrame();
  backend.beginFrame();
  if (gpuQueries)
    runtime_.timers().beginFrame(stats, frameStats);

  const Clock::time_point frameStart = Clock::now();
  for (int pi : order_) {
    PassNode& p = passes_[static_cast<std::size_t>(pi)];
    if (p.statsIndex < 0)
      p.statsIndex = stats.indexOf(p.name);
    if (p.barriers)
      backend.memoryBarrier(p.barriers);
    DebugGroup group(backend, p.name);
    if (gpuQueries)
      runtime_.timers().begin(p.statsIndex);
    if (mode == TimingMode::FinishCpu)
      backend.finish();

    PassResources resources(*this, pi);
    const Clock::time_point t0 = Clock::now();
    {
      std::optional<PassBindCheck> check;
      if (guard)
        check.emplace(*this, pi, graphNames);
      p.callback->run(resources);
    }
    const Clock::time_point t1 = Clock::now();

    if (mode == TimingMode::FinishCpu) {
      backend.finish(); // the pass's GPU work is done once this returns
      stats.recordGpu(p.statsIndex, msBetween(t0, Clock::now()));
    }
    if (gpuQueries)
      runtime_.timers().end();
    stats.recordCpu(p.statsIndex, msBetween(t0, t1));
  }
  const Clock::time_point frameEnd = Clock::now();
  stats.recordCpu(frameStats, msBetween(frameStart, frameEnd));
  if (mode == TimingMode::FinishCpu)
    stats.recordGpu(frameStats, msBetween(frameStart, frameEnd));
  // Only now did the accesses happen: the next graph importing these objects starts from them.
  for (Carry& c : carryOut_)
    runtime_.carry(c.kind, c.id, std::move(c.hazards));
  carryOut_.clear();
  runtime_.endFrame();
  runtime_.countFrame();
}

} // namespace terranaut::render_graph
