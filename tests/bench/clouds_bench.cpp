// PlanetClouds costs on the headless context: noise generation (start-up) and the per-frame march +
// composite at a given size and quality, and the cloud shadow map at a given size and step count.
// Wall-clocked with glFinish on both sides (llvmpipe's timer queries lie).
#include "gl/buffer.h"
#include "gl/shader_loader.h"
#include "passes/atmosphere.h"
#include "passes/clouds.h"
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

void BM_CloudNoiseGeneration(benchmark::State& state) {
  if (!bench::glContext())
    return state.SkipWithError("no headless GL context");
  gl::ShaderLoader loader(std::string(TERRANAUT_SOURCE_DIR) + "/glsl");
  passes::Atmosphere atm(loader);
  bench::timeFinished(state, [&] { passes::PlanetClouds clouds(loader, atm); });
}
BENCHMARK(BM_CloudNoiseGeneration)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(2);

// Camera on the surface looking 20 degrees above the horizon: about half the screen is cloud shell.
// Args: width, height, halfResolution, maxSteps.
void BM_CloudFrame(benchmark::State& state) {
  if (!bench::glContext())
    return state.SkipWithError("no headless GL context");
  gl::ShaderLoader loader(std::string(TERRANAUT_SOURCE_DIR) + "/glsl");
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  passes::CloudSettings s;
  s.quality.halfResolution = state.range(2) != 0;
  s.quality.maxSteps = static_cast<int>(state.range(3));
  s.quality.minSteps = std::min(s.quality.minSteps, s.quality.maxSteps);
  passes::Atmosphere atm(loader);
  atm.updateLutsIfDirty();
  passes::PlanetClouds clouds(loader, atm, s);
  gl::Texture hdr({GL_TEXTURE_2D, GL_RGBA16F, w, h}, "bench.hdr");
  gl::Texture depth({GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, w, h}, "bench.depth");
  const glm::ivec2 os = clouds.overlaySize({w, h});
  gl::Texture overlay({GL_TEXTURE_2D, GL_RGBA16F, os.x, os.y}, "bench.overlay");
  const float zero = 0.0f;
  glClearTexImage(depth.id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, &zero);
  passes::ViewUniforms v{};
  v.cameraPos = glm::vec4(0.0f, 21.5f, 0.0f, 20.0f);
  v.towardSun = glm::vec4(glm::normalize(glm::vec3(0.43f, 0.9f, 0.0f)), 3.0f);
  v.sunColor = glm::vec4(1.0f);
  const glm::mat4 proj = passes::reverseZPerspective(1.0f, float(w) / float(h), 0.1f);
  const glm::vec3 eye(v.cameraPos);
  v.invViewProj = glm::inverse(proj * glm::lookAt(eye, eye + glm::vec3(0.94f, 0.34f, 0.0f), {0, 1, 0}));
  gl::Buffer ubo({.size = sizeof(v), .data = &v, .label = "bench.view"});
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo.id());
  float time = 0.0f;
  bench::timeFinished(state, [&] {
    clouds.updateUniforms(time += 1.0f / 60.0f, 20.0f, glm::vec3(v.towardSun));
    clouds.dispatchMarch(overlay.id(), depth.id(), os);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    clouds.dispatchComposite(hdr.id(), depth.id(), overlay.id(), {w, h});
  });
}
BENCHMARK(BM_CloudFrame)
    ->Args({640, 360, 1, 64})
    ->Args({640, 360, 1, 32})
    ->Args({640, 360, 1, 8}) // llvmpipe: minSteps follows maxSteps down
    ->Args({640, 360, 0, 64})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// The sun-view cloud shadow map (the deferred lighting samples it). Args: map size, steps per ray.
void BM_CloudShadowMap(benchmark::State& state) {
  if (!bench::glContext())
    return state.SkipWithError("no headless GL context");
  gl::ShaderLoader loader(std::string(TERRANAUT_SOURCE_DIR) + "/glsl");
  passes::CloudSettings s;
  const int n = static_cast<int>(state.range(0));
  s.quality.shadowMapSize = n;
  s.quality.shadowSteps = static_cast<int>(state.range(1));
  passes::Atmosphere atm(loader);
  passes::PlanetClouds clouds(loader, atm, s);
  gl::Texture map({GL_TEXTURE_2D, GL_RGBA16F, n, n}, "bench.cloudShadow");
  const glm::vec3 sun = glm::normalize(glm::vec3(0.43f, 0.9f, 0.0f));
  float time = 0.0f;
  bench::timeFinished(state, [&] {
    clouds.updateUniforms(time += 1.0f / 60.0f, 20.0f, sun);
    clouds.dispatchShadowMap(map.id(), n);
  });
}
BENCHMARK(BM_CloudShadowMap)
    ->Args({128, 16})
    ->Args({64, 12})
    ->Args({256, 24})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

} // namespace
