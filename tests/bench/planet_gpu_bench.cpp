// GPU marching cubes (cs_march + cs_write_indirect) on the default planet at N = 64/128/256, and the
// dirty-row upload of one brush edit. Headless EGL/OSMesa. llvmpipe's timer queries are not meaningful,
// so the default is glFinish + steady clock; TERRANAUT_BENCH_GPU_TIMERS=1 uses GL_TIME_ELAPSED.
#include "gl/shader_loader.h"
#include "terranaut_paths.h"
#include "planet/planet_density.h"
#include "planet/planet_gpu.h"
#include "platform/gl_context.h"

#include "bench/bench_gl.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>

namespace {
using namespace terranaut;

bool gpuTimers() {
  const char* v = std::getenv("TERRANAUT_BENCH_GPU_TIMERS");
  return v && std::string(v) == "1";
}

void BM_PlanetGpuMarch(benchmark::State& state) {
  if (!bench::glContext()) {
    state.SkipWithError("no headless GL context");
    return;
  }
  const int n = static_cast<int>(state.range(0));
  const gl::ShaderLoader loader(std::string(TERRANAUT_SOURCE_DIR) + "/glsl");
  planet::PlanetDensity density(n);
  density.generate(planet::kDefaultSeed);
  planet::PlanetGpu gpu(loader, n);
  gpu.sync(density);
  for (auto _ : state) {
    const double ms = planet::measureMarchMs(gpu, 1, !gpuTimers());
    state.SetIterationTime(ms * 1e-3);
  }
  state.counters["triangles"] = static_cast<double>(gpu.readMesh().size() / 3);
}
BENCHMARK(BM_PlanetGpuMarch)->Arg(64)->Arg(128)->Arg(256)->UseManualTime()->Unit(benchmark::kMillisecond);

// One brush stroke's frame cost on the upload side: edit + sync (rows of the dirty box) + glFinish.
void BM_PlanetGpuEditUpload(benchmark::State& state) {
  if (!bench::glContext()) {
    state.SkipWithError("no headless GL context");
    return;
  }
  const int n = static_cast<int>(state.range(0));
  const gl::ShaderLoader loader(std::string(TERRANAUT_SOURCE_DIR) + "/glsl");
  planet::PlanetDensity density(n);
  density.generate(planet::kDefaultSeed);
  planet::PlanetGpu gpu(loader, n);
  gpu.sync(density);
  float sign = 1.0f;
  std::size_t bytes = 0;
  for (auto _ : state) {
    density.edit(glm::vec3(0.0f, planet::kPlanetRadius, 0.0f), 4.0f, sign * 0.5f);
    sign = -sign;
    const auto t0 = std::chrono::steady_clock::now();
    gpu.sync(density);
    glFinish();
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    bytes = gpu.lastUpload().bytes;
  }
  state.counters["upload_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_PlanetGpuEditUpload)->Arg(64)->Arg(256)->UseManualTime()->Unit(benchmark::kMicrosecond);

} // namespace
