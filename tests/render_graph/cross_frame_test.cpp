// Cross-frame hazards (NullBackend): each executed graph leaves its imported objects' last stores and
// accesses in the GraphRuntime, and the next graph importing them derives the barriers from those,
// including the bits the earlier graph already issued. Also the per-mip writes, the transfer /
// host-readback / present usages, desc() in setup and createTexture outside a pass.
#include "graph_fixture.h"

using namespace terranaut::render_graph;
using namespace terranaut::render_graph::graph_testing;

namespace {

const TextureDesc kTex{GL_TEXTURE_2D, GL_RGBA16F, 32, 32, 1, 1};
const TextureDesc kChain{GL_TEXTURE_2D, GL_RGBA16F, 32, 32, 1, 4};
constexpr std::uint32_t kHistoryId = 7, kVertsId = 8;
struct CrossFrameTest : GraphFixture {
  // Frame 1: a compute pass image-stores into the persistent texture and SSBO-writes the buffer.
  void writerFrame() {
    RenderGraph g(runtime);
    TextureHandle t = g.importTexture("history", kTex, kHistoryId);
    BufferHandle v = g.importBuffer("verts", {1024}, kVertsId);
    g.addPass<Empty>(
        "store",
        [&](PassBuilder& b, Empty&) {
          t = b.write(t, Usage::StorageWrite);
          v = b.write(v, Usage::SsboWrite);
          b.sideEffect();
        },
        noop);
    g.execute();
  }
  // Frame 2: one pass that (optionally) declares the reads of both.
  GLbitfield readerFrame(bool declareTexture, bool declareBuffer) {
    RenderGraph g(runtime);
    TextureHandle t = g.importTexture("history", kTex, kHistoryId);
    BufferHandle v = g.importBuffer("verts", {1024}, kVertsId);
    g.addPass<Empty>(
        "read",
        [&](PassBuilder& b, Empty&) {
          if (declareTexture)
            b.read(t, Usage::Sampled);
          if (declareBuffer)
            b.read(v, Usage::IndirectArgs);
          b.sideEffect();
        },
        noop);
    g.execute();
    return g.barriersBefore("read");
  }
};

} // namespace

TEST_F(CrossFrameTest, TwoGraphsInARowGetTheBarrierOfLastFramesStores) {
  writerFrame();
  EXPECT_EQ(readerFrame(true, true), GLbitfield(GL_TEXTURE_FETCH_BARRIER_BIT | GL_COMMAND_BARRIER_BIT));
  EXPECT_EQ(barrierEventBefore("read"), GLbitfield(GL_TEXTURE_FETCH_BARRIER_BIT | GL_COMMAND_BARRIER_BIT));
  // Issued once: the third frame reads through the same paths and needs nothing.
  backend.events.clear();
  EXPECT_EQ(readerFrame(true, true), 0u);
  EXPECT_EQ(barrierEventBefore("read"), 0u);
}

TEST_F(CrossFrameTest, TheBitsComeFromTheDeclaredReads) {
  // Without the declared reads the same frames get no barrier: the bits above are derived from them.
  writerFrame();
  EXPECT_EQ(readerFrame(false, true), GLbitfield(GL_COMMAND_BARRIER_BIT));
  writerFrame();
  EXPECT_EQ(readerFrame(true, false), GLbitfield(GL_TEXTURE_FETCH_BARRIER_BIT));
  writerFrame();
  EXPECT_EQ(readerFrame(false, false), 0u);
}

TEST_F(CrossFrameTest, OnlyExecutedGraphsCarry) {
  {
    RenderGraph g(runtime);
    TextureHandle t = g.importTexture("history", kTex, kHistoryId);
    g.addPass<Empty>(
        "store",
        [&](PassBuilder& b, Empty&) {
          t = b.write(t, Usage::StorageWrite);
          b.sideEffect();
        },
        noop);
    g.compile(); // never executed: nothing happened on the GPU
  }
  EXPECT_EQ(runtime.carried(ResourceKind::Texture, kHistoryId), nullptr);
  EXPECT_EQ(readerFrame(true, false), 0u);
}

TEST_F(CrossFrameTest, BarrierIssuedLaterInTheWritingFrameCoversTheNextFrame) {
  // The store is followed in the same frame by a sampled read (TEXTURE_FETCH issued there), so the
  // next frame's fetch needs nothing, but its image load still needs SHADER_IMAGE_ACCESS.
  {
    RenderGraph g(runtime);
    TextureHandle t = g.importTexture("history", kTex, kHistoryId);
    g.addPass<Empty>(
        "store", [&](PassBuilder& b, Empty&) { t = b.write(t, Usage::StorageWrite); }, noop);
    g.addPass<Empty>(
        "sample",
        [&](PassBuilder& b, Empty&) {
          b.read(t, Usage::Sampled);
          b.sideEffect();
        },
        noop);
    g.execute();
    EXPECT_EQ(g.barriersBefore("sample"), GLbitfield(GL_TEXTURE_FETCH_BARRIER_BIT));
  }
  const std::vector<CarriedHazard>* c = runtime.carried(ResourceKind::Texture, kHistoryId);
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->size(), 1u);
  EXPECT_TRUE((*c)[0].store);
  EXPECT_EQ((*c)[0].storeCovered, GLbitfield(GL_TEXTURE_FETCH_BARRIER_BIT));
  RenderGraph g(runtime);
  TextureHandle t = g.importTexture("history", kTex, kHistoryId);
  g.addPass<Empty>(
      "fetch",
      [&](PassBuilder& b, Empty&) {
        b.read(t, Usage::Sampled);
        b.sideEffect();
      },
      noop);
  g.addPass<Empty>(
      "load",
      [&](PassBuilder& b, Empty&) {
        b.read(t, Usage::StorageRead);
        b.sideEffect();
      },
      noop);
  g.compile();
  EXPECT_EQ(g.barriersBefore("fetch"), 0u);
  EXPECT_EQ(g.barriersBefore("load"), GLbitfield(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT));
}

TEST_F(CrossFrameTest, WriteAfterLastFramesReadIsBarriered) {
  // Last frame's draw pulled the vertices; this frame's march overwrites them.
  {
    RenderGraph g(runtime);
    BufferHandle v = g.importBuffer("verts", {1024}, kVertsId);
    g.addPass<Empty>(
        "draw",
        [&](PassBuilder& b, Empty&) {
          b.read(v, Usage::VertexPull);
          b.sideEffect();
        },
        noop);
    g.execute();
  }
  RenderGraph g(runtime);
  BufferHandle v = g.importBuffer("verts", {1024}, kVertsId);
  g.addPass<Empty>(
      "march",
      [&](PassBuilder& b, Empty&) {
        v = b.write(v, Usage::SsboWrite);
        b.sideEffect();
      },
      noop);
  g.compile();
  EXPECT_EQ(g.barriersBefore("march"), GLbitfield(GL_SHADER_STORAGE_BARRIER_BIT));
}

TEST_F(CrossFrameTest, TwoImportsOfOneObjectShareItsHazards) {
  RenderGraph g(runtime);
  TextureHandle a = g.importTexture("lut.forSky", kTex, 3);
  TextureHandle b2 = g.importTexture("lut.forAerial", kTex, 3);
  g.addPass<Empty>(
      "bake",
      [&](PassBuilder& b, Empty&) {
        a = b.write(a, Usage::StorageWrite);
        b.sideEffect();
      },
      noop);
  g.addPass<Empty>(
      "aerial",
      [&](PassBuilder& b, Empty&) {
        b.read(b2, Usage::Sampled);
        b.sideEffect();
      },
      noop);
  g.compile();
  EXPECT_EQ(g.barriersBefore("aerial"), GLbitfield(GL_TEXTURE_FETCH_BARRIER_BIT));
}

TEST_F(CrossFrameTest, PerMipWritesBarrierOnlyTheLevelsTheyTouch) {
  // A downsample chain: each pass samples level n-1 and stores level n.
  RenderGraph g(runtime);
  TextureHandle src = g.importTexture("hdr", kTex, 20);
  TextureHandle chain = g.createTexture("chain", kChain);
  g.addPass<Empty>(
      "down0",
      [&](PassBuilder& b, Empty&) {
        b.read(src, Usage::Sampled);
        chain = b.write(chain, Usage::StorageWrite, Subresource::mip(0));
      },
      noop);
  for (int level = 1; level < 4; ++level)
    g.addPass<Empty>(
        "down" + std::to_string(level),
        [&](PassBuilder& b, Empty&) {
          b.read(chain, Usage::Sampled, Subresource::mip(level - 1));
          chain = b.write(chain, Usage::StorageWrite, Subresource::mip(level));
        },
        noop);
  g.addPass<Empty>(
      "whole",
      [&](PassBuilder& b, Empty&) {
        b.read(chain, Usage::Sampled);
        b.sideEffect();
      },
      noop);
  g.compile();
  EXPECT_EQ(g.barriersBefore("down0"), 0u);
  // Fetch of the level just stored; no image-access bit: the stored level was never touched before.
  for (const char* pass : {"down1", "down2", "down3"})
    EXPECT_EQ(g.barriersBefore(pass), GLbitfield(GL_TEXTURE_FETCH_BARRIER_BIT)) << pass;
  EXPECT_EQ(g.barriersBefore("whole"), GLbitfield(GL_TEXTURE_FETCH_BARRIER_BIT));
}

TEST_F(CrossFrameTest, WholeTextureWriteAfterPerMipReadsIsWriteAfterRead) {
  RenderGraph g(runtime);
  TextureHandle chain = g.importTexture("chain", kChain, 21);
  g.addPass<Empty>(
      "readMip2",
      [&](PassBuilder& b, Empty&) {
        b.read(chain, Usage::Sampled, Subresource::mip(2));
        b.sideEffect();
      },
      noop);
  g.addPass<Empty>(
      "storeMip1",
      [&](PassBuilder& b, Empty&) { chain = b.write(chain, Usage::StorageWrite, Subresource::mip(1)); },
      noop);
  g.addPass<Empty>(
      "storeAll", [&](PassBuilder& b, Empty&) { chain = b.write(chain, Usage::StorageWrite); }, noop);
  g.compile();
  EXPECT_EQ(g.barriersBefore("storeMip1"), 0u); // level 1 untouched so far
  EXPECT_EQ(g.barriersBefore("storeAll"), GLbitfield(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT));
}

TEST_F(CrossFrameTest, TransferHostReadAndPresentUsages) {
  RenderGraph g(runtime);
  BufferHandle hist = g.importBuffer("histogram", {1024}, 30);
  BufferHandle readback = g.importBuffer("readback", {16}, 31);
  TextureHandle out = g.importTexture("output", kTex, 32);
  g.addPass<Empty>(
      "histogram", [&](PassBuilder& b, Empty&) { hist = b.write(hist, Usage::SsboWrite); }, noop);
  g.addPass<Empty>(
      "copy",
      [&](PassBuilder& b, Empty&) {
        b.read(hist, Usage::TransferRead);
        readback = b.write(readback, Usage::TransferWrite);
        b.sideEffect();
      },
      noop);
  g.addPass<Empty>(
      "composite", [&](PassBuilder& b, Empty&) { out = b.write(out, Usage::StorageWrite); }, noop);
  g.present(out);
  g.execute();
  EXPECT_EQ(g.barriersBefore("copy"), GLbitfield(GL_BUFFER_UPDATE_BARRIER_BIT));
  EXPECT_EQ(
      g.barriersBefore("Present"),
      GLbitfield(GL_TEXTURE_FETCH_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT));
  EXPECT_EQ(g.executionOrder().back(), "Present");

  // Next frame: the clear needs nothing (the copy already issued BUFFER_UPDATE after last frame's
  // stores); the composite's store must wait for the outside world's read of the presented image.
  RenderGraph g2(runtime);
  hist = g2.importBuffer("histogram", {1024}, 30);
  out = g2.importTexture("output", kTex, 32);
  g2.addPass<Empty>(
      "clear",
      [&](PassBuilder& b, Empty&) {
        hist = b.write(hist, Usage::TransferWrite);
        b.sideEffect();
      },
      noop);
  g2.addPass<Empty>(
      "composite", [&](PassBuilder& b, Empty&) { out = b.write(out, Usage::StorageWrite); }, noop);
  g2.present(out);
  g2.compile();
  EXPECT_EQ(g2.barriersBefore("clear"), 0u);
  EXPECT_EQ(g2.barriersBefore("composite"), GLbitfield(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT));
}

TEST_F(CrossFrameTest, HostReadAfterShaderStoreGetsTheUpdateBit) {
  RenderGraph g(runtime);
  BufferHandle state = g.importBuffer("exposure", {16}, 40);
  g.addPass<Empty>(
      "adapt", [&](PassBuilder& b, Empty&) { state = b.write(state, Usage::SsboWrite); }, noop);
  g.addPass<Empty>(
      "readback",
      [&](PassBuilder& b, Empty&) {
        b.read(state, Usage::HostRead);
        b.sideEffect();
      },
      noop);
  g.compile();
  EXPECT_EQ(g.barriersBefore("readback"), GLbitfield(GL_BUFFER_UPDATE_BARRIER_BIT));
}

TEST_F(CrossFrameTest, DescInSetupAndCreateOutsideAPass) {
  RenderGraph g(runtime);
  TextureHandle depth = g.importTexture("depth", {GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, 640, 360, 1, 1}, 50);
  TextureHandle hdr = g.createTexture("hdr", {GL_TEXTURE_2D, GL_RGBA16F, 640, 360, 1, 1});
  EXPECT_EQ(g.desc(hdr).format, GLenum(GL_RGBA16F));
  TextureHandle half;
  g.addPass<Empty>(
      "half",
      [&](PassBuilder& b, Empty&) {
        const TextureDesc& d = b.desc(depth);
        b.read(depth, Usage::Sampled);
        half =
            b.write(b.create("half", {GL_TEXTURE_2D, GL_RG16F, (d.width + 1) / 2, (d.height + 1) / 2, 1, 1}),
                    Usage::StorageWrite);
      },
      noop);
  g.addPass<Empty>(
      "sky",
      [&](PassBuilder& b, Empty&) {
        b.read(half, Usage::Sampled);
        hdr = b.write(hdr, Usage::StorageWrite);
        b.sideEffect();
      },
      noop);
  g.compile();
  EXPECT_EQ(g.desc(half).width, 320);
  EXPECT_EQ(g.desc(half).height, 180);
  EXPECT_NE(g.physicalId(hdr), 0u); // pooled like any transient
  EXPECT_EQ(g.executionOrder(), (std::vector<std::string>{"half", "sky"}));

  // A created resource read before any pass wrote it is still a read-before-write.
  RenderGraph bad(runtime);
  TextureHandle never = bad.createTexture("never", kTex);
  bad.addPass<Empty>(
      "reader",
      [&](PassBuilder& b, Empty&) {
        b.read(never, Usage::Sampled);
        b.sideEffect();
      },
      noop);
  EXPECT_THROW(bad.compile(), RenderGraphError);
}

TEST_F(CrossFrameTest, BarrierIssuedBetweenGraphsCoversTheCarriedHazards) {
  // ImmediateGraph's closing barrier (src/render_graph/gl_backend.h) goes to the runtime as
  // coverCarried: the next graph does not repeat those bits, and still issues the ones not covered.
  writerFrame();
  runtime.coverCarried(GL_TEXTURE_FETCH_BARRIER_BIT);
  EXPECT_EQ(readerFrame(true, true), GLbitfield(GL_COMMAND_BARRIER_BIT));
  writerFrame();
  runtime.coverCarried(GL_ALL_BARRIER_BITS);
  EXPECT_EQ(readerFrame(true, true), 0u);
}
