// Render-graph CPU overhead per frame: build + compile + execute of a 20-pass frame on the
// NullBackend (issue 4 budget: well under 0.1 ms). Pool and timer ring are warm, as in a real frame.
#include "render_graph/null_backend.h"
#include "render_graph/render_graph.h"

#include <benchmark/benchmark.h>

#include <string>

using namespace terranaut::render_graph;

namespace {

struct PassData {
  TextureHandle in, out;
  BufferHandle buf;
};

const char* const kNames[] = {"ProbeMC",   "Shadow0",  "Shadow1",   "Shadow2",  "Shadow3",
                              "GBuffer",   "Skinned",  "GTAO",      "GTAOBlur", "Sky",
                              "Lighting",  "Exposure", "Gizmo",     "Clouds",   "TAA",
                              "BloomDown", "BloomUp",  "Composite", "Hud",      "Present"};

void buildFrame(RenderGraph& g, std::uint32_t backbufferId, std::uint32_t indirectId) {
  const TextureDesc hdr{GL_TEXTURE_2D, GL_RGBA16F, 1920, 1080, 1, 1};
  const TextureDesc shadow{GL_TEXTURE_2D_ARRAY, GL_DEPTH_COMPONENT32F, 2048, 2048, 4, 1};
  BufferHandle indirect = g.importBuffer("indirect", {256}, indirectId);
  TextureHandle back = g.importTexture("backbuffer", hdr, backbufferId);
  TextureHandle cur{};
  TextureHandle shadowMap{};
  for (int i = 0; i < 20; ++i) {
    g.addPass<PassData>(
        kNames[i],
        [&](PassBuilder& b, PassData& d) {
          if (i == 0) {
            d.buf = indirect = b.write(indirect, Usage::SsboWrite);
          } else if (i <= 4) {
            b.read(indirect, Usage::IndirectArgs);
            if (i == 1)
              shadowMap = b.create("shadow", shadow);
            d.out = shadowMap = b.write(shadowMap, Usage::DepthAttachment);
          } else if (i == 5) {
            b.read(indirect, Usage::IndirectArgs);
            d.out = cur = b.write(b.create("gbuffer", hdr), Usage::ColorAttachment);
          } else if (i == 19) {
            d.in = b.read(cur, Usage::Sampled);
            d.out = back = b.write(back, Usage::ColorAttachment);
          } else {
            d.in = b.read(cur, Usage::Sampled);
            if (i == 10)
              b.read(shadowMap, Usage::Sampled);
            d.out = cur =
                b.write(b.create(kNames[i], hdr), i % 3 ? Usage::StorageWrite : Usage::ColorAttachment);
          }
        },
        [](const PassData& d, PassResources& r) {
          benchmark::DoNotOptimize(d.out.valid() ? r.texture(d.out) : r.buffer(d.buf));
        });
  }
}

void BM_RenderGraphFrame20Passes(benchmark::State& state) {
  NullBackend backend;
  backend.recordEvents = false;
  GraphRuntime runtime(backend);
  for (auto _ : state) {
    RenderGraph g(runtime);
    buildFrame(g, 1000, 1001);
    g.execute();
    benchmark::ClobberMemory();
  }
  state.counters["textures_created"] = static_cast<double>(runtime.pool().textureCounters().created);
}
BENCHMARK(BM_RenderGraphFrame20Passes)->Unit(benchmark::kMicrosecond);

void BM_RenderGraphCompileOnly20Passes(benchmark::State& state) {
  NullBackend backend;
  backend.recordEvents = false;
  GraphRuntime runtime(backend);
  for (auto _ : state) {
    RenderGraph g(runtime);
    buildFrame(g, 1000, 1001);
    g.compile();
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_RenderGraphCompileOnly20Passes)->Unit(benchmark::kMicrosecond);

} // namespace
