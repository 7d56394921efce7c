// Barrier derivation: the usage-pair table for every transition, and the bits the compiled graph
// issues (union per pass, no repeats once issued, imports, write-after-read, pooled aliasing).
#include "graph_fixture.h"
#include "render_graph/barriers.h"

using namespace terranaut::render_graph;
using namespace terranaut::render_graph::graph_testing;

namespace {

const TextureDesc kTex{GL_TEXTURE_2D, GL_RGBA16F, 32, 32, 1, 1};

constexpr Usage kTextureUsages[] = {Usage::Sampled,         Usage::StorageRead,     Usage::StorageWrite,
                                    Usage::ColorAttachment, Usage::DepthAttachment, Usage::TransferRead,
                                    Usage::TransferWrite,   Usage::HostRead,        Usage::Present};
constexpr Usage kBufferUsages[] = {Usage::SsboRead,      Usage::SsboWrite,  Usage::Uniform,
                                   Usage::IndirectArgs,  Usage::VertexPull, Usage::TransferRead,
                                   Usage::TransferWrite, Usage::HostRead};

// Expected bits written out by hand from GL 4.6 §7.13.2 (see barriers.cpp), not computed.
GLbitfield expectedTexture(Usage before, Usage after) {
  GLbitfield bits = 0;
  if (before == Usage::StorageWrite) {
    if (after == Usage::Sampled)
      bits = GL_TEXTURE_FETCH_BARRIER_BIT;
    if (after == Usage::StorageRead || after == Usage::StorageWrite)
      bits = GL_SHADER_IMAGE_ACCESS_BARRIER_BIT;
    if (after == Usage::ColorAttachment || after == Usage::DepthAttachment)
      bits = GL_FRAMEBUFFER_BARRIER_BIT;
    if (after == Usage::TransferRead || after == Usage::TransferWrite)
      bits = GL_TEXTURE_UPDATE_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT;
    if (after == Usage::HostRead)
      bits = GL_TEXTURE_UPDATE_BARRIER_BIT | GL_PIXEL_BUFFER_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT;
    if (after == Usage::Present)
      bits = GL_TEXTURE_FETCH_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT;
  }
  if (after == Usage::StorageWrite)
    bits |= GL_SHADER_IMAGE_ACCESS_BARRIER_BIT; // WAR / WAW
  return bits;
}
GLbitfield expectedBuffer(Usage before, Usage after) {
  GLbitfield bits = 0;
  if (before == Usage::SsboWrite) {
    if (after == Usage::SsboRead || after == Usage::SsboWrite || after == Usage::VertexPull)
      bits = GL_SHADER_STORAGE_BARRIER_BIT;
    if (after == Usage::IndirectArgs)
      bits = GL_COMMAND_BARRIER_BIT;
    if (after == Usage::Uniform)
      bits = GL_UNIFORM_BARRIER_BIT;
    if (after == Usage::TransferRead || after == Usage::TransferWrite || after == Usage::HostRead)
      bits = GL_BUFFER_UPDATE_BARRIER_BIT;
  }
  if (after == Usage::SsboWrite)
    bits |= GL_SHADER_STORAGE_BARRIER_BIT;
  return bits;
}

struct BarrierTest : GraphFixture {};

} // namespace

TEST(BarrierTable, NamedTransitionsFromTheBrief) {
  EXPECT_EQ(barrierBits(Usage::StorageWrite, Usage::Sampled), GLbitfield(GL_TEXTURE_FETCH_BARRIER_BIT));
  EXPECT_EQ(barrierBits(Usage::StorageWrite, Usage::StorageRead),
            GLbitfield(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT));
  EXPECT_EQ(barrierBits(Usage::SsboWrite, Usage::IndirectArgs), GLbitfield(GL_COMMAND_BARRIER_BIT));
  EXPECT_EQ(barrierBits(Usage::SsboWrite, Usage::VertexPull), GLbitfield(GL_SHADER_STORAGE_BARRIER_BIT));
  EXPECT_EQ(barrierBits(Usage::SsboWrite, Usage::Uniform), GLbitfield(GL_UNIFORM_BARRIER_BIT));
  EXPECT_EQ(barrierBits(Usage::StorageWrite, Usage::DepthAttachment), GLbitfield(GL_FRAMEBUFFER_BARRIER_BIT));
  // Fixed-function writes are implicitly ordered with later reads, whatever the read path.
  EXPECT_EQ(barrierBits(Usage::ColorAttachment, Usage::Sampled), 0u);
  EXPECT_EQ(barrierBits(Usage::ColorAttachment, Usage::StorageRead), 0u);
  EXPECT_EQ(barrierBits(Usage::DepthAttachment, Usage::Sampled), 0u);
  EXPECT_EQ(barrierBitsToString(GL_COMMAND_BARRIER_BIT | GL_UNIFORM_BARRIER_BIT),
            "GL_UNIFORM_BARRIER_BIT | GL_COMMAND_BARRIER_BIT");
}

TEST(BarrierTable, EveryPairMatchesTheSpecTable) {
  for (Usage b : kTextureUsages)
    for (Usage a : kTextureUsages)
      EXPECT_EQ(barrierBits(b, a, ResourceKind::Texture), expectedTexture(b, a))
          << toString(b) << " -> " << toString(a);
  for (Usage b : kBufferUsages)
    for (Usage a : kBufferUsages)
      EXPECT_EQ(barrierBits(b, a, ResourceKind::Buffer), expectedBuffer(b, a))
          << toString(b) << " -> " << toString(a);
  // Kind-specific usages never pair across kinds.
  EXPECT_EQ(barrierBits(Usage::StorageWrite, Usage::SsboRead), 0u);
  EXPECT_EQ(barrierBits(Usage::SsboWrite, Usage::Present, ResourceKind::Buffer), 0u);
}

// The compiled graph issues the table's bits for every producer -> consumer pair.
TEST_F(BarrierTest, GraphIssuesTableBitsForEveryTextureTransition) {
  for (Usage before : kTextureUsages) {
    for (Usage after : kTextureUsages) {
      RenderGraph g(runtime);
      TextureHandle t = g.importTexture("t", kTex, 10);
      g.addPass<Empty>(
          "first",
          [&](PassBuilder& b, Empty&) {
            if (isWrite(before))
              t = b.write(t, before);
            else
              b.read(t, before);
            b.sideEffect();
          },
          noop);
      g.addPass<Empty>(
          "second",
          [&](PassBuilder& b, Empty&) {
            if (isWrite(after))
              t = b.write(t, after);
            else
              b.read(t, after);
            b.sideEffect();
          },
          noop);
      g.compile();
      EXPECT_EQ(g.barriersBefore("second"), expectedTexture(before, after))
          << toString(before) << " -> " << toString(after) << ": "
          << barrierBitsToString(g.barriersBefore("second"));
      EXPECT_EQ(g.barriersBefore("first"), 0u); // an import's earlier writes are finished
    }
  }
}

TEST_F(BarrierTest, GraphIssuesTableBitsForEveryBufferTransition) {
  for (Usage before : kBufferUsages) {
    for (Usage after : kBufferUsages) {
      RenderGraph g(runtime);
      BufferHandle buf = g.importBuffer("buf", {256}, 11);
      g.addPass<Empty>(
          "first",
          [&](PassBuilder& b, Empty&) {
            if (isWrite(before))
              buf = b.write(buf, before);
            else
              b.read(buf, before);
            b.sideEffect();
          },
          noop);
      g.addPass<Empty>(
          "second",
          [&](PassBuilder& b, Empty&) {
            if (isWrite(after))
              buf = b.write(buf, after);
            else
              b.read(buf, after);
            b.sideEffect();
          },
          noop);
      g.compile();
      EXPECT_EQ(g.barriersBefore("second"), expectedBuffer(before, after))
          << toString(before) << " -> " << toString(after) << ": "
          << barrierBitsToString(g.barriersBefore("second"));
    }
  }
}

TEST_F(BarrierTest, UnionPerPassAndNoRepeatOnceIssued) {
  RenderGraph g(runtime);
  BufferHandle indirect = g.importBuffer("indirect", {64}, 1);
  BufferHandle verts = g.importBuffer("verts", {4096}, 2);
  TextureHandle img;
  g.addPass<Empty>(
      "compute",
      [&](PassBuilder& b, Empty&) {
        indirect = b.write(indirect, Usage::SsboWrite);
        verts = b.write(verts, Usage::SsboWrite);
        img = b.write(b.create("img", kTex), Usage::StorageWrite);
      },
      noop);
  g.addPass<Empty>(
      "draw",
      [&](PassBuilder& b, Empty&) {
        b.read(indirect, Usage::IndirectArgs);
        b.read(verts, Usage::VertexPull);
        b.read(img, Usage::Sampled);
        b.sideEffect();
      },
      noop);
  g.addPass<Empty>(
      "shadow",
      [&](PassBuilder& b, Empty&) {
        b.read(indirect, Usage::IndirectArgs);
        b.read(verts, Usage::VertexPull);
        b.sideEffect();
      },
      noop);
  g.execute();
  EXPECT_EQ(g.barriersBefore("compute"), 0u);
  EXPECT_EQ(g.barriersBefore("draw"), GLbitfield(GL_COMMAND_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT |
                                                 GL_TEXTURE_FETCH_BARRIER_BIT));
  EXPECT_EQ(g.barriersBefore("shadow"), 0u); // already issued after the compute
  // Exactly one glMemoryBarrier call, before the draw's debug group.
  int barriers = 0;
  for (std::size_t i = 0; i < backend.events.size(); ++i) {
    if (backend.events[i].kind != NullBackend::Event::Kind::Barrier)
      continue;
    ++barriers;
    ASSERT_LT(i + 1, backend.events.size());
    EXPECT_EQ(backend.events[i + 1].name, "draw");
  }
  EXPECT_EQ(barriers, 1);
}

TEST_F(BarrierTest, ReadsOfAnUnbarrieredPathStillGetTheirBit) {
  // The first reader sampled; a later image load after the same store needs its own bit.
  RenderGraph g(runtime);
  TextureHandle img;
  g.addPass<Empty>(
      "store", [&](PassBuilder& b, Empty&) { img = b.write(b.create("img", kTex), Usage::StorageWrite); },
      noop);
  g.addPass<Empty>(
      "sample",
      [&](PassBuilder& b, Empty&) {
        b.read(img, Usage::Sampled);
        b.sideEffect();
      },
      noop);
  g.addPass<Empty>(
      "load",
      [&](PassBuilder& b, Empty&) {
        b.read(img, Usage::StorageRead);
        b.sideEffect();
      },
      noop);
  g.compile();
  EXPECT_EQ(g.barriersBefore("sample"), GLbitfield(GL_TEXTURE_FETCH_BARRIER_BIT));
  EXPECT_EQ(g.barriersBefore("load"), GLbitfield(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT));
}

TEST_F(BarrierTest, ImportWithoutEarlierGraphsStartsClean) {
  // Nothing executed on this runtime yet: an import's earlier (outside) writes count as finished.
  RenderGraph g(runtime);
  BufferHandle exposure = g.importBuffer("exposure", {16}, 3);
  g.addPass<Empty>(
      "lighting",
      [&](PassBuilder& b, Empty&) {
        b.read(exposure, Usage::Uniform);
        b.sideEffect();
      },
      noop);
  g.compile();
  EXPECT_EQ(g.barriersBefore("lighting"), 0u);
}

TEST_F(BarrierTest, WriteAfterReadOrdersAndBarriersTheWriter) {
  RenderGraph g(runtime);
  BufferHandle buf = g.importBuffer("buf", {64}, 5);
  g.addPass<Empty>(
      "reader",
      [&](PassBuilder& b, Empty&) {
        b.read(buf, Usage::VertexPull);
        b.sideEffect();
      },
      noop);
  g.addPass<Empty>(
      "writer", [&](PassBuilder& b, Empty&) { buf = b.write(buf, Usage::SsboWrite); }, noop);
  g.compile();
  EXPECT_EQ(g.executionOrder(), (std::vector<std::string>{"reader", "writer"}));
  EXPECT_EQ(g.barriersBefore("writer"), GLbitfield(GL_SHADER_STORAGE_BARRIER_BIT));
}

TEST_F(BarrierTest, AliasedPoolTextureCarriesTheHazardToTheNextOwner) {
  // "a" image-stores into a transient, "b" samples it; "c" then renders into a new transient with the
  // same desc, which reuses the same texture: the earlier store must be ordered before the new writes.
  RenderGraph g(runtime);
  TextureHandle t1, t2;
  TextureHandle out = g.importTexture("out", kTex, 99);
  g.addPass<Empty>(
      "a", [&](PassBuilder& b, Empty&) { t1 = b.write(b.create("t1", kTex), Usage::StorageWrite); }, noop);
  g.addPass<Empty>(
      "b",
      [&](PassBuilder& b, Empty&) {
        b.read(t1, Usage::Sampled);
        out = b.write(out, Usage::ColorAttachment);
      },
      noop);
  g.addPass<Empty>(
      "c", [&](PassBuilder& b, Empty&) { t2 = b.write(b.create("t2", kTex), Usage::ColorAttachment); }, noop);
  g.addPass<Empty>(
      "d",
      [&](PassBuilder& b, Empty&) {
        b.read(t2, Usage::Sampled);
        out = b.write(out, Usage::ColorAttachment);
      },
      noop);
  g.compile();
  ASSERT_EQ(g.physicalId(t1), g.physicalId(t2));
  EXPECT_EQ(g.barriersBefore("c"), GLbitfield(GL_FRAMEBUFFER_BARRIER_BIT));
  EXPECT_EQ(g.barriersBefore("d"), 0u);
}
