// benchReport implementation.
#include "app/bench_report.h"

#include "render_graph/render_graph.h"

namespace terranaut::app {

nlohmann::json benchReport(const render_graph::PassStatsTable& stats, const BenchInfo& info) {
  nlohmann::json j;
  j["backend"] = info.backend;
  j["renderer"] = info.renderer;
  j["timing"] = info.timing;
  j["size"] = std::to_string(info.width) + "x" + std::to_string(info.height);
  j["frames"] = info.frames;
  j["triangles"] = info.triangles;
  j["marches"] = info.marches;
  nlohmann::json passes = nlohmann::json::object();
  for (const auto& name : stats.names()) {
    const auto s = stats.summary(name);
    nlohmann::json p = {{"cpu_ms_median", s.cpu.medianMs}, {"cpu_ms_p95", s.cpu.p95Ms},
                        {"gpu_ms_median", s.gpu.medianMs}, {"gpu_ms_p95", s.gpu.p95Ms},
                        {"samples", s.cpu.samples},        {"gpu_samples", s.gpu.samples}};
    if (name == render_graph::GraphRuntime::kFrameStatsName)
      j["frame"] = p;
    else
      passes[name] = p;
  }
  j["passes"] = passes;
  return j;
}

} // namespace terranaut::app
