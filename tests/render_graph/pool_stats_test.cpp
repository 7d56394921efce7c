// Transient pooling (lifetimes, reuse inside a frame and across frames, idle collection) and the
// per-pass statistics fed by the non-blocking GPU timer ring and the glFinish timing mode.
#include "render_graph/null_backend.h"
#include "render_graph/render_graph.h"

#include <gtest/gtest.h>

using namespace terranaut::render_graph;

namespace {

const TextureDesc kA{GL_TEXTURE_2D, GL_RGBA16F, 128, 64, 1, 1};
const TextureDesc kB{GL_TEXTURE_2D, GL_R8, 128, 64, 1, 1};
struct Empty {};
auto noop = [](const Empty&, PassResources&) {};

// blur-style chain: x -> (a) -> y -> (b) -> z -> (c) -> out. x and z never overlap.
struct Chain {
  TextureHandle x, y, z;
};
Chain buildChain(RenderGraph& g, const TextureDesc& zDesc) {
  Chain c;
  TextureHandle out = g.importTexture("out", kA, 500);
  g.addPass<Empty>(
      "a", [&](PassBuilder& b, Empty&) { c.x = b.write(b.create("x", kA), Usage::ColorAttachment); }, noop);
  g.addPass<Empty>(
      "b",
      [&](PassBuilder& b, Empty&) {
        b.read(c.x, Usage::Sampled);
        c.y = b.write(b.create("y", kA), Usage::ColorAttachment);
      },
      noop);
  g.addPass<Empty>(
      "c",
      [&](PassBuilder& b, Empty&) {
        b.read(c.y, Usage::Sampled);
        c.z = b.write(b.create("z", zDesc), Usage::StorageWrite);
      },
      noop);
  g.addPass<Empty>(
      "d",
      [&](PassBuilder& b, Empty&) {
        b.read(c.z, Usage::Sampled);
        out = b.write(out, Usage::ColorAttachment);
      },
      noop);
  return c;
}

} // namespace

TEST(ResourcePool, NonOverlappingEqualDescsShareOneTextureWithinAFrame) {
  NullBackend backend;
  GraphRuntime runtime(backend);
  RenderGraph g(runtime);
  Chain c = buildChain(g, kA);
  g.compile();
  EXPECT_EQ(g.lifetime(c.x), (std::pair<int, int>{0, 1}));
  EXPECT_EQ(g.lifetime(c.y), (std::pair<int, int>{1, 2}));
  EXPECT_EQ(g.lifetime(c.z), (std::pair<int, int>{2, 3}));
  EXPECT_EQ(g.physicalId(c.x), g.physicalId(c.z)); // x is dead when z is born
  EXPECT_NE(g.physicalId(c.x), g.physicalId(c.y)); // overlapping at pass b
  EXPECT_NE(g.physicalId(c.y), g.physicalId(c.z)); // overlapping at pass c
  EXPECT_EQ(runtime.pool().textureCounters().created, 2u);
  EXPECT_EQ(runtime.pool().textureCounters().reused, 1u);
  EXPECT_EQ(backend.liveTextures, 2);
}

TEST(ResourcePool, DifferentDescsNeverShare) {
  NullBackend backend;
  GraphRuntime runtime(backend);
  RenderGraph g(runtime);
  Chain c = buildChain(g, kB);
  g.compile();
  EXPECT_NE(g.physicalId(c.x), g.physicalId(c.z));
  EXPECT_EQ(runtime.pool().textureCounters().created, 3u);
  EXPECT_EQ(runtime.pool().textureCounters().reused, 0u);
}

TEST(ResourcePool, SecondFrameCreatesNothingAndIdleEntriesAreFreed) {
  NullBackend backend;
  GraphRuntime runtime(backend, RuntimeOptions{.poolMaxIdleFrames = 2});
  {
    RenderGraph g(runtime);
    buildChain(g, kA);
    g.execute();
  }
  const auto afterFirst = runtime.pool().textureCounters();
  {
    RenderGraph g(runtime);
    buildChain(g, kA);
    g.execute();
  }
  EXPECT_EQ(runtime.pool().textureCounters().created, afterFirst.created);
  EXPECT_EQ(runtime.pool().textureCounters().reused, afterFirst.reused + 3);
  EXPECT_EQ(backend.liveTextures, 2);

  // Frames that need no transients: entries survive maxIdleFrames frames, then go.
  for (int frame = 0; frame < 2; ++frame) {
    RenderGraph g(runtime);
    g.addPass<Empty>(
        "idle", [](PassBuilder& b, Empty&) { b.sideEffect(); }, noop);
    g.execute();
    EXPECT_EQ(backend.liveTextures, 2) << frame;
  }
  RenderGraph g(runtime);
  g.addPass<Empty>(
      "idle", [](PassBuilder& b, Empty&) { b.sideEffect(); }, noop);
  g.execute();
  EXPECT_EQ(backend.liveTextures, 0);
  EXPECT_EQ(runtime.pool().textureCounters().destroyed, 2u);
}

TEST(ResourcePool, TransientBuffersArePooledToo) {
  NullBackend backend;
  GraphRuntime runtime(backend);
  for (int frame = 0; frame < 2; ++frame) {
    RenderGraph g(runtime);
    BufferHandle b1;
    g.addPass<Empty>(
        "fill",
        [&](PassBuilder& b, Empty&) { b1 = b.write(b.create("hist", BufferDesc{1024}), Usage::SsboWrite); },
        noop);
    g.addPass<Empty>(
        "use",
        [&](PassBuilder& b, Empty&) {
          b.read(b1, Usage::SsboRead);
          b.sideEffect();
        },
        noop);
    g.execute();
    EXPECT_NE(g.physicalId(b1), 0u);
  }
  EXPECT_EQ(runtime.pool().bufferCounters().created, 1u);
  EXPECT_EQ(runtime.pool().bufferCounters().reused, 1u);
  EXPECT_EQ(backend.liveBuffers, 1);
}

namespace {
void timedFrame(GraphRuntime& runtime) {
  RenderGraph g(runtime);
  g.addPass<Empty>(
      "p0", [](PassBuilder& b, Empty&) { b.sideEffect(); }, noop);
  g.addPass<Empty>(
      "p1", [](PassBuilder& b, Empty&) { b.sideEffect(); }, noop);
  g.addPass<Empty>(
      "culled", [](PassBuilder&, Empty&) {}, noop);
  g.execute();
}
} // namespace

TEST(PassStats, GpuTimesArriveLateFromTheRingWithoutStalling) {
  NullBackend backend;
  backend.queryLatencyFrames = 2;
  backend.nsPerTimestamp = 250'000; // each pass spans one tick: 0.25 ms
  GraphRuntime runtime(backend, RuntimeOptions{.timerFrames = 4});
  for (int i = 0; i < 10; ++i)
    timedFrame(runtime);
  EXPECT_EQ(backend.resultReadsBeforeAvailable, 0);
  const PassStats p0 = runtime.stats().summary("p0");
  EXPECT_EQ(p0.cpu.samples, 10u);
  // A frame's queries are read when its slot comes back (4 frames later): frames 0..5 harvested.
  EXPECT_EQ(p0.gpu.samples, 6u);
  EXPECT_NEAR(p0.gpu.medianMs, 0.25, 1e-9);
  EXPECT_NEAR(p0.gpu.p95Ms, 0.25, 1e-9);
  EXPECT_NEAR(p0.gpu.lastMs, 0.25, 1e-9);
  // Frame total spans p0 begin .. p1 end: three ticks.
  EXPECT_NEAR(runtime.stats().summary(GraphRuntime::kFrameStatsName).gpu.medianMs, 0.75, 1e-9);
  EXPECT_FALSE(runtime.stats().has("culled"));
  EXPECT_EQ(runtime.timers().dropped(), 0u);
  // Order of names is execution order (the HUD lists them this way).
  EXPECT_EQ(runtime.stats().names(),
            (std::vector<std::string>{std::string(GraphRuntime::kFrameStatsName), "p0", "p1"}));
}

TEST(PassStats, QueriesSlowerThanTheRingAreDroppedNotWaitedFor) {
  NullBackend backend;
  backend.queryLatencyFrames = 100;
  GraphRuntime runtime(backend, RuntimeOptions{.timerFrames = 3});
  for (int i = 0; i < 8; ++i)
    timedFrame(runtime);
  EXPECT_EQ(backend.resultReadsBeforeAvailable, 0);
  EXPECT_EQ(runtime.stats().summary("p0").gpu.samples, 0u);
  EXPECT_EQ(runtime.timers().dropped(), 2u * 5u); // frames 0..4's slots came round, 2 passes each
  EXPECT_LE(backend.liveQueries, 3 * 4);          // the ring reuses its queries
}

// A GPU far behind the CPU (a discrete driver with no vsync queues frames): with framesInFlight one
// less than the ring, execute() waits for the frame that far back, so its slot's queries have landed
// when the slot comes round and nothing is dropped.
TEST(PassStats, BoundedFramesInFlightHarvestEveryTimerWhenTheGpuLags) {
  NullBackend backend;
  backend.queryLatencyFrames = 100;
  GraphRuntime runtime(backend, RuntimeOptions{.timerFrames = 4, .framesInFlight = 3});
  for (int i = 0; i < 10; ++i)
    timedFrame(runtime);
  EXPECT_EQ(backend.resultReadsBeforeAvailable, 0);
  EXPECT_EQ(runtime.timers().dropped(), 0u);
  EXPECT_EQ(runtime.stats().summary("p0").gpu.samples, 6u); // frames 0..5's slots came round
  EXPECT_EQ(backend.fenceWaits, 10 - 3);                    // frames 3..9 waited for frames 0..6
  EXPECT_EQ(backend.framesCompleteThrough, 7u);             // frame numbers count from 1
}

TEST(PassStats, FinishModeTimesWithGlFinishAndNoQueries) {
  NullBackend backend;
  GraphRuntime runtime(backend, RuntimeOptions{.timing = TimingMode::FinishCpu});
  for (int i = 0; i < 3; ++i)
    timedFrame(runtime);
  EXPECT_EQ(backend.liveQueries, 0);
  EXPECT_EQ(backend.finishCalls, 3 * 2 * 2); // before and after each surviving pass
  const PassStats p1 = runtime.stats().summary("p1");
  EXPECT_EQ(p1.gpu.samples, 3u);
  EXPECT_GE(p1.gpu.medianMs, 0.0);
  EXPECT_THROW(runtime.stats().summary("nope"), RenderGraphError);
}

TEST(PassStats, MedianAndP95UseTheRecordedHistory) {
  PassStatsTable table(100);
  const int i = table.indexOf("pass");
  for (int v = 1; v <= 20; ++v)
    table.recordCpu(i, v); // 1..20 ms
  const PassStats s = table.summary("pass");
  EXPECT_EQ(s.cpu.samples, 20u);
  EXPECT_DOUBLE_EQ(s.cpu.lastMs, 20.0);
  EXPECT_DOUBLE_EQ(s.cpu.medianMs, 10.5);
  EXPECT_DOUBLE_EQ(s.cpu.p95Ms, 19.0); // nearest rank: ceil(0.95 * 20) = 19th
  PassStatsTable small(4);
  const int j = small.indexOf("p");
  for (int v = 1; v <= 10; ++v)
    small.recordCpu(j, v); // only 7..10 remain
  EXPECT_DOUBLE_EQ(small.summary("p").cpu.medianMs, 8.5);
}
