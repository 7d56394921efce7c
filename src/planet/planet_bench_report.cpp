// Planet --bench lines: what the goal table needs, measured the way the game runs it.
#include "planet/planet_bench_report.h"

#include "gl/objects.h"
#include "planet/planet_density.h"
#include "planet/planet_gpu.h"

#include <nlohmann/json.hpp>

#include <chrono>

namespace terranaut::planet {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// One brush stroke, edit to remeshed chunks: CPU edit + recount + upload + the touched chunks' march.
// GPU part by timer query (or glFinish on llvmpipe); the CPU part by the steady clock.
nlohmann::json editLine(PlanetGpu& gpu, PlanetDensity& density, int radiusCells, bool finishCpu) {
  const float radius = static_cast<float>(radiusCells) * density.cellSize();
  const glm::vec3 centre(0.3f, kPlanetRadius, 0.2f);
  constexpr int kStrokes = 8;
  double cpuMs = 0.0, gpuMs = 0.0;
  std::size_t chunks = 0;
  gl::Query query(GL_TIME_ELAPSED, "planet.editTimer");
  for (int i = 0; i < kStrokes; ++i) {
    glFinish();
    const auto t0 = std::chrono::steady_clock::now();
    density.edit(centre, radius, (i % 2 ? -0.5f : 0.5f));
    gpu.sync(density);
    chunks += gpu.lastRemesh().jobs;
    cpuMs += msSince(t0);
    const auto t1 = std::chrono::steady_clock::now();
    if (!finishCpu)
      glBeginQuery(GL_TIME_ELAPSED, query.id());
    gpu.dispatchMarchNow(false);
    if (!finishCpu) {
      glEndQuery(GL_TIME_ELAPSED);
      gpuMs += static_cast<double>(query.result()) * 1e-6;
    } else {
      glFinish();
      gpuMs += msSince(t1);
    }
  }
  return {{"item", "planet_edit"},
          {"grid", density.size()},
          {"radius_cells", radiusCells},
          {"cpu_ms", cpuMs / kStrokes},
          {"gpu_ms", gpuMs / kStrokes},
          {"chunks", static_cast<double>(chunks) / kStrokes},
          {"timing", finishCpu ? "finish-cpu" : "gpu-timer-query"}};
}

} // namespace

std::string planetBenchLines(const gl::ShaderLoader& loader, std::uint64_t seed, bool finishCpu,
                             const std::vector<int>& grids) {
  std::string out;
  for (int n : grids) {
    PlanetDensity d(n);
    const auto g0 = std::chrono::steady_clock::now();
    d.generate(seed);
    const double generateMs = msSince(g0);
    PlanetGpu gpu(loader, n);
    gpu.sync(d);
    const double ms = measureMarchMs(gpu, n >= 256 ? 3 : 10, finishCpu);
    out += nlohmann::json{{"item", "planet_march"},
                          {"grid", n},
                          {"gpu_ms", ms},
                          {"generate_ms", generateMs},
                          {"triangles", gpu.triangleCount()},
                          {"chunks", gpu.chunks().count()},
                          {"timing", finishCpu ? "finish-cpu" : "gpu-timer-query"}}
               .dump() +
           "\n";
    for (int r : {2, 4, 8})
      out += editLine(gpu, d, r, finishCpu).dump() + "\n";
    out += nlohmann::json{{"item", "planet_memory"},
                          {"grid", n},
                          {"mesh_pool_bytes", gpu.poolBytes()},
                          {"mesh_bytes", gpu.meshBytes()},
                          {"density_bytes", d.data().size() * sizeof(float)},
                          {"pool_used_vertices", gpu.pool().usedVertices()},
                          {"pool_vertices", gpu.pool().capacity()}}
               .dump() +
           "\n";
  }
  return out;
}

} // namespace terranaut::planet
