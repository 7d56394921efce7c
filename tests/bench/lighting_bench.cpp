// Lighting-pipeline frame on the fixed test-sphere scene (headless EGL/OSMesa). Per-pass times come
// from the graph's FinishCpu mode (glFinish around each pass): llvmpipe's timer queries are not
// meaningful. Counters report the median ms of each pass over the run.
#include "gl/shader_loader.h"
#include "passes/renderer.h"
#include "passes/test_sphere_drawer.h"
#include "platform/gl_context.h"
#include "terranaut_paths.h"

#include "bench/bench_gl.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>

namespace {
using namespace terranaut;

void BM_LightingFrame(benchmark::State& state) {
  if (!bench::glContext()) {
    state.SkipWithError("no headless GL context");
    return;
  }
  const glm::ivec2 size(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  gl::ShaderLoader loader(std::string(TERRANAUT_SOURCE_DIR) + "/glsl");
  passes::RendererOptions o;
  // TERRANAUT_BENCH_GPU_TIMERS=1 on real GPUs: timestamp queries instead of glFinish per pass.
  const char* gpuTimers = std::getenv("TERRANAUT_BENCH_GPU_TIMERS");
  o.timing = gpuTimers && std::string(gpuTimers) == "1" ? render_graph::TimingMode::GpuQueries
                                                        : render_graph::TimingMode::FinishCpu;
  o.shadowResolution = static_cast<int>(state.range(2));
  passes::Renderer renderer(loader, size, o);
  passes::TestSphereDrawer spheres(
      loader, {{glm::vec3(0.0f), 20.0f, glm::vec3(0.45f, 0.55f, 0.35f), 0.85f, 0.0f, {64, 128}},
               {glm::vec3(0.0f, 21.7f, 0.0f), 1.8f, glm::vec3(0.8f, 0.35f, 0.25f), 0.35f, 0.0f, {24, 48}}});
  renderer.addGeometry(&spheres);
  passes::FrameInputs in;
  in.camera.position = glm::vec3(1.5f, 25.0f, 9.0f);
  in.camera.forward = glm::normalize(glm::vec3(0.0f, 21.0f, 0.0f) - in.camera.position);
  in.towardSun = glm::normalize(glm::vec3(0.55f, 0.8f, 0.35f));
  in.disableHorizonFade = true;
  in.brush.visible = true;
  in.brush.center = glm::vec3(-2.5f, 20.3f, 2.5f);
  in.brush.radius = 2.0f;
  for (auto _ : state) {
    renderer.render(in);
    ++in.frame;
  }
  for (const std::string& name : renderer.stats().names())
    state.counters[name + "_ms"] = renderer.stats().summary(name).gpu.medianMs;
}
BENCHMARK(BM_LightingFrame)
    ->Args({640, 360, 1024})
    ->Args({640, 360, 2048})
    ->Args({1920, 1080, 2048})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(30);
} // namespace
