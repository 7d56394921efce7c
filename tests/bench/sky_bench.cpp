// Sky and IBL costs on the headless context: atmosphere LUT rebuild, per-frame sky at 640x360, and
// the DynamicSky bake. Wall-clocked with glFinish on both sides (llvmpipe's timer queries lie).
#include "gl/shader_loader.h"
#include "passes/dynamic_sky.h"
#include "passes/frame_inputs.h"
#include "platform/gl_context.h"
#include "terranaut_paths.h"

#include "bench/bench_gl.h"

#include <benchmark/benchmark.h>
#include <glm/gtc/matrix_transform.hpp>

#include <chrono>
#include <cstdlib>
#include <memory>

namespace {
using namespace terranaut;

void BM_AtmosphereLuts(benchmark::State& state) {
  if (!bench::glContext())
    return state.SkipWithError("no headless GL context");
  gl::ShaderLoader loader(std::string(TERRANAUT_SOURCE_DIR) + "/glsl");
  passes::Atmosphere atm(loader);
  bench::timeFinished(state, [&] {
    atm.setPlanet(20.0f, 12.0f); // marks the LUTs dirty
    atm.updateLutsIfDirty();
  });
}
BENCHMARK(BM_AtmosphereLuts)->UseManualTime()->Unit(benchmark::kMillisecond);

void BM_DynamicSkyBake(benchmark::State& state) {
  if (!bench::glContext())
    return state.SkipWithError("no headless GL context");
  gl::ShaderLoader loader(std::string(TERRANAUT_SOURCE_DIR) + "/glsl");
  passes::Atmosphere atm(loader);
  passes::DynamicSky sky(loader, atm);
  atm.updateLutsIfDirty();
  const glm::vec3 pos(0.0f, 21.5f, 0.0f);
  bench::timeFinished(state, [&] { sky.bake(glm::normalize(glm::vec3(0.43f, 0.9f, 0.0f)), pos); });
}
BENCHMARK(BM_DynamicSkyBake)->UseManualTime()->Unit(benchmark::kMillisecond);

void BM_SkyFrame(benchmark::State& state) {
  if (!bench::glContext())
    return state.SkipWithError("no headless GL context");
  gl::ShaderLoader loader(std::string(TERRANAUT_SOURCE_DIR) + "/glsl");
  passes::Atmosphere atm(loader);
  atm.updateLutsIfDirty();
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  gl::Texture hdr({GL_TEXTURE_2D, GL_RGBA16F, w, h}, "bench.hdr");
  gl::Texture depth({GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, w, h}, "bench.depth");
  const float zero = 0.0f;
  glClearTexImage(depth.id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, &zero);
  passes::ViewUniforms v{};
  v.cameraPos = glm::vec4(0.0f, 21.5f, 0.0f, 20.0f);
  v.towardSun = glm::vec4(glm::normalize(glm::vec3(0.43f, 0.9f, 0.0f)), 1.0f);
  const glm::mat4 proj = passes::reverseZPerspective(1.0f, float(w) / float(h), 0.1f);
  v.invViewProj = glm::inverse(proj * glm::lookAt(glm::vec3(v.cameraPos), glm::vec3(1, 21.5f, 0), {0, 1, 0}));
  gl::Buffer ubo({.size = sizeof(v), .data = &v, .label = "bench.view"});
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo.id());
  bench::timeFinished(state, [&] {
    atm.dispatchSkyViewFromViewBlock();
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    atm.dispatchSky(hdr.id(), depth.id(), w, h);
  });
}
BENCHMARK(BM_SkyFrame)->Args({640, 360})->Args({1920, 1080})->UseManualTime()->Unit(benchmark::kMillisecond);

} // namespace
