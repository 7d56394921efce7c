// Chunked GPU marching cubes (cs_march + cs_write_commands) on the default planet at N = 64/128/256 with
// 16^3 and 32^3 chunks, the edit-to-remesh of one brush stroke per radius, and the dirty-row upload. Headless
// EGL/OSMesa. llvmpipe's timer queries are not meaningful, so the default is glFinish + steady clock;
// TERRANAUT_BENCH_GPU_TIMERS=1 uses GL_TIME_ELAPSED.
#include "gl/shader_loader.h"
#include "planet/planet_density.h"
#include "planet/planet_gpu.h"
#include "platform/gl_context.h"
#include "terranaut_paths.h"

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

// Full re-march of every non-empty chunk (args: N, chunk cells).
void BM_PlanetGpuMarch(benchmark::State& state) {
  if (!bench::glContext()) {
    state.SkipWithError("no headless GL context");
    return;
  }
  const int n = static_cast<int>(state.range(0));
  const gl::ShaderLoader loader(std::string(TERRANAUT_SOURCE_DIR) + "/glsl");
  planet::PlanetDensity density(n);
  density.generate(planet::kDefaultSeed);
  planet::PlanetGpu gpu(loader, n, {static_cast<int>(state.range(1)), 0});
  gpu.sync(density);
  for (auto _ : state) {
    const double ms = planet::measureMarchMs(gpu, 1, !gpuTimers());
    state.SetIterationTime(ms * 1e-3);
  }
  state.counters["triangles"] = static_cast<double>(gpu.triangleCount());
  state.counters["pool_MB"] = static_cast<double>(gpu.poolBytes()) / (1 << 20);
}
BENCHMARK(BM_PlanetGpuMarch)
    ->ArgsProduct({{64, 128, 256}, {16, 32}})
    ->ArgNames({"N", "chunk"})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// A brush stroke from edit to remeshed chunks on the GPU: CPU edit + recount + upload + march of the
// touched chunks + glFinish (args: N, radius in cells, chunk cells). Alternating add / carve in place.
void BM_PlanetGpuEditRemesh(benchmark::State& state) {
  if (!bench::glContext()) {
    state.SkipWithError("no headless GL context");
    return;
  }
  const int n = static_cast<int>(state.range(0));
  const gl::ShaderLoader loader(std::string(TERRANAUT_SOURCE_DIR) + "/glsl");
  planet::PlanetDensity density(n);
  density.generate(planet::kDefaultSeed);
  planet::PlanetGpu gpu(loader, n, {static_cast<int>(state.range(2)), 0});
  gpu.sync(density);
  gpu.dispatchMarchNow(false);
  glFinish();
  const float radius = static_cast<float>(state.range(1)) * density.cellSize();
  const glm::vec3 centre(0.3f, planet::kPlanetRadius, 0.2f);
  float sign = 1.0f;
  std::size_t jobs = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    density.edit(centre, radius, 0.5f * sign);
    sign = -sign;
    gpu.sync(density);
    jobs = gpu.lastRemesh().jobs;
    gpu.dispatchMarchNow(false);
    glFinish();
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["chunks"] = static_cast<double>(jobs);
}
BENCHMARK(BM_PlanetGpuEditRemesh)
    ->ArgsProduct({{64, 256}, {2, 4, 8}, {16, 32}})
    ->ArgNames({"N", "radiusCells", "chunk"})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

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
