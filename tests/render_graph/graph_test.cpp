// Render graph core without GL (NullBackend): culling, renaming, imports, ordering, every error case,
// PassResources resolution, the blackboard and the Graphviz dump.
#include "graph_fixture.h"

#include <sstream>

using namespace terranaut::render_graph;
using namespace terranaut::render_graph::graph_testing;

namespace {

const TextureDesc kHdr{GL_TEXTURE_2D, GL_RGBA16F, 64, 32, 1, 1};
struct One {
  TextureHandle t;
};
struct GraphTest : GraphFixture {};

} // namespace

TEST_F(GraphTest, PassWhoseOutputNobodyReadsIsCulled) {
  RenderGraph g(runtime);
  TextureHandle out = g.importTexture("backbuffer", kHdr, 42);
  g.addPass<One>(
      "unused", [&](PassBuilder& b, One& d) { d.t = b.write(b.create("tmp", kHdr), Usage::ColorAttachment); },
      noop);
  g.addPass<Empty>(
      "present", [&](PassBuilder& b, Empty&) { out = b.write(out, Usage::ColorAttachment); }, noop);
  g.compile();
  EXPECT_TRUE(g.isCulled("unused"));
  EXPECT_FALSE(g.isCulled("present"));
  EXPECT_EQ(g.executionOrder(), std::vector<std::string>{"present"});
}

TEST_F(GraphTest, ChainsFeedingNothingAreCulledTransitively) {
  RenderGraph g(runtime);
  TextureHandle a, b2;
  g.addPass<Empty>(
      "a", [&](PassBuilder& b, Empty&) { a = b.write(b.create("ta", kHdr), Usage::StorageWrite); }, noop);
  g.addPass<Empty>(
      "b",
      [&](PassBuilder& b, Empty&) {
        b.read(a, Usage::Sampled);
        b2 = b.write(b.create("tb", kHdr), Usage::ColorAttachment);
      },
      noop);
  g.addPass<Empty>(
      "c",
      [&](PassBuilder& b, Empty&) {
        b.read(b2, Usage::Sampled);
        (void)b.write(b.create("tc", kHdr), Usage::ColorAttachment);
      },
      noop);
  g.compile();
  EXPECT_TRUE(g.isCulled("a"));
  EXPECT_TRUE(g.isCulled("b"));
  EXPECT_TRUE(g.isCulled("c"));
  EXPECT_TRUE(g.executionOrder().empty());
  EXPECT_EQ(backend.liveTextures, 0); // culled transients are never allocated
}

TEST_F(GraphTest, ImportKeepsItsProducersAlive) {
  RenderGraph g(runtime);
  BufferHandle indirect = g.importBuffer("indirect", {64}, 7);
  TextureHandle tmp;
  g.addPass<Empty>(
      "density",
      [&](PassBuilder& b, Empty&) { tmp = b.write(b.create("density", kHdr), Usage::StorageWrite); }, noop);
  g.addPass<Empty>(
      "march",
      [&](PassBuilder& b, Empty&) {
        b.read(tmp, Usage::StorageRead);
        indirect = b.write(indirect, Usage::SsboWrite);
      },
      noop);
  g.addPass<Empty>(
      "reader-only", [&](PassBuilder& b, Empty&) { b.read(indirect, Usage::IndirectArgs); }, noop);
  g.compile();
  EXPECT_FALSE(g.isCulled("density"));
  EXPECT_FALSE(g.isCulled("march"));
  EXPECT_TRUE(g.isCulled("reader-only")); // reading an import alone produces nothing
}

TEST_F(GraphTest, SideEffectPassIsKeptWithItsInputs) {
  RenderGraph g(runtime);
  TextureHandle t;
  g.addPass<Empty>(
      "producer", [&](PassBuilder& b, Empty&) { t = b.write(b.create("t", kHdr), Usage::ColorAttachment); },
      noop);
  g.addPass<Empty>(
      "readback",
      [&](PassBuilder& b, Empty&) {
        b.read(t, Usage::Sampled);
        b.sideEffect();
      },
      noop);
  g.addPass<Empty>(
      "nothing", [&](PassBuilder&, Empty&) {}, noop);
  g.compile();
  EXPECT_FALSE(g.isCulled("producer"));
  EXPECT_FALSE(g.isCulled("readback"));
  EXPECT_TRUE(g.isCulled("nothing"));
}

TEST_F(GraphTest, WriteRenamesAndOldHandleIsStale) {
  RenderGraph g(runtime);
  TextureHandle v1, v2;
  g.addPass<Empty>(
      "first", [&](PassBuilder& b, Empty&) { v1 = b.write(b.create("hdr", kHdr), Usage::ColorAttachment); },
      noop);
  g.addPass<Empty>(
      "second", [&](PassBuilder& b, Empty&) { v2 = b.write(v1, Usage::ColorAttachment); }, noop);
  EXPECT_NE(v1, v2);
  g.addPass<Empty>(
      "late",
      [&](PassBuilder& b, Empty&) {
        b.read(v1, Usage::Sampled);
        b.sideEffect();
      },
      noop);
  const std::string msg = compileError(g);
  EXPECT_NE(msg.find("pass 'late'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("stale handle of 'hdr'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("pass 'second'"), std::string::npos) << msg; // who wrote the newer version
}

TEST_F(GraphTest, TwoWritersOfTheSameVersionIsAnError) {
  RenderGraph g(runtime);
  TextureHandle out = g.importTexture("out", kHdr, 1);
  g.addPass<Empty>(
      "w1", [&](PassBuilder& b, Empty&) { (void)b.write(out, Usage::ColorAttachment); }, noop);
  g.addPass<Empty>(
      "w2", [&](PassBuilder& b, Empty&) { (void)b.write(out, Usage::ColorAttachment); }, noop);
  const std::string msg = compileError(g);
  EXPECT_NE(msg.find("pass 'w2'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("stale"), std::string::npos) << msg;
}

TEST_F(GraphTest, ReadBeforeWriteIsAnError) {
  RenderGraph g(runtime);
  g.addPass<Empty>(
      "eager",
      [&](PassBuilder& b, Empty&) {
        b.read(b.create("gbuffer.albedo", kHdr), Usage::Sampled);
        b.sideEffect();
      },
      noop);
  const std::string msg = compileError(g);
  EXPECT_NE(msg.find("pass 'eager' reads 'gbuffer.albedo' before any pass wrote it"), std::string::npos)
      << msg;
}

TEST_F(GraphTest, UnknownInvalidAndForeignHandlesAreErrors) {
  TextureHandle foreign;
  {
    RenderGraph old(runtime);
    foreign = old.importTexture("old", kHdr, 3);
  }
  RenderGraph g(runtime);
  TextureHandle real = g.importTexture("real", kHdr, 4);
  TextureHandle forged{real.index + 100, real.epoch};
  BufferHandle wrongKind{real.index, real.epoch}; // a texture's index used as a buffer
  g.addPass<Empty>(
      "user",
      [&](PassBuilder& b, Empty&) {
        b.read(TextureHandle{}, Usage::Sampled);
        b.read(foreign, Usage::Sampled);
        b.read(forged, Usage::Sampled);
        b.read(wrongKind, Usage::SsboRead);
        b.sideEffect();
      },
      noop);
  const std::string msg = compileError(g);
  EXPECT_NE(msg.find("4 error(s)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("pass 'user': read(): invalid (default-constructed) texture handle"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("belongs to another graph"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown texture handle"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown buffer handle"), std::string::npos) << msg;
}

TEST_F(GraphTest, UsageMustMatchAccessAndKind) {
  RenderGraph g(runtime);
  TextureHandle t = g.importTexture("t", kHdr, 4);
  BufferHandle buf = g.importBuffer("buf", {16}, 5);
  g.addPass<Empty>(
      "bad",
      [&](PassBuilder& b, Empty&) {
        b.read(t, Usage::StorageWrite);      // write usage on read()
        (void)b.write(buf, Usage::SsboRead); // read usage on write()
        b.read(buf, Usage::Sampled);         // texture usage on a buffer
      },
      noop);
  const std::string msg = compileError(g);
  EXPECT_NE(msg.find("read() of 't' with usage StorageWrite"), std::string::npos) << msg;
  EXPECT_NE(msg.find("write() of 'buf' with usage SsboRead"), std::string::npos) << msg;
  EXPECT_NE(msg.find("read() of 'buf' with usage Sampled"), std::string::npos) << msg;
}

TEST_F(GraphTest, ReadingOwnOutputIsACycle) {
  RenderGraph g(runtime);
  TextureHandle out = g.importTexture("out", kHdr, 9);
  g.addPass<Empty>(
      "loop",
      [&](PassBuilder& b, Empty&) {
        out = b.write(out, Usage::StorageWrite);
        b.read(out, Usage::Sampled);
      },
      noop);
  const std::string msg = compileError(g);
  EXPECT_NE(msg.find("cycle: pass 'loop' reads 'out'"), std::string::npos) << msg;
}

TEST_F(GraphTest, DuplicatePassNamesAreAnError) {
  RenderGraph g(runtime);
  g.addPass<Empty>(
      "same", [](PassBuilder& b, Empty&) { b.sideEffect(); }, noop);
  g.addPass<Empty>(
      "same", [](PassBuilder& b, Empty&) { b.sideEffect(); }, noop);
  EXPECT_NE(compileError(g).find("duplicate pass name 'same'"), std::string::npos);
}

TEST_F(GraphTest, ExecuteRunsInOrderAndResolvesDeclaredHandlesOnly) {
  RenderGraph g(runtime);
  TextureHandle out = g.importTexture("out", kHdr, 77);
  std::vector<std::string> ran;
  std::uint32_t resolvedOut = 0, resolvedTmp = 0;
  int tmpWidth = 0;
  const One& a = g.addPass<One>(
      "a", [&](PassBuilder& b, One& d) { d.t = b.write(b.create("tmp", kHdr), Usage::ColorAttachment); },
      [&](const One& d, PassResources& r) {
        ran.push_back("a");
        resolvedTmp = r.texture(d.t);
        tmpWidth = r.desc(d.t).width;
      });
  struct BData {
    TextureHandle in, out;
  };
  g.addPass<BData>(
      "b",
      [&](PassBuilder& b, BData& d) {
        d.in = b.read(a.t, Usage::Sampled);
        d.out = out = b.write(out, Usage::ColorAttachment);
      },
      [&](const BData& d, PassResources& r) {
        ran.push_back("b");
        resolvedOut = r.texture(d.out);
        EXPECT_EQ(r.texture(d.in), resolvedTmp);
      });
  g.addPass<Empty>(
      "c", [&](PassBuilder& b, Empty&) { b.sideEffect(); },
      [&](const Empty&, PassResources& r) {
        ran.push_back("c");
        EXPECT_THROW(r.texture(out), RenderGraphError); // never declared by "c"
      });
  g.execute();
  EXPECT_EQ(ran, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(resolvedOut, 77u);
  EXPECT_NE(resolvedTmp, 0u);
  EXPECT_EQ(tmpWidth, 64);
  // Debug groups are balanced and named.
  int depth = 0;
  std::vector<std::string> pushed;
  for (const auto& e : backend.events) {
    if (e.kind == NullBackend::Event::Kind::Push) {
      ++depth;
      pushed.push_back(e.name);
    }
    if (e.kind == NullBackend::Event::Kind::Pop)
      --depth;
    EXPECT_GE(depth, 0);
  }
  EXPECT_EQ(depth, 0);
  EXPECT_EQ(pushed, ran);
}

TEST_F(GraphTest, BlackboardCarriesResultsBetweenPasses) {
  struct GBufferData {
    TextureHandle albedo;
    TextureHandle depth;
  };
  RenderGraph g(runtime);
  Blackboard& bb = g.blackboard();
  EXPECT_FALSE(bb.has<GBufferData>());
  EXPECT_EQ(bb.tryGet<GBufferData>(), nullptr);
  EXPECT_THROW(bb.get<GBufferData>(), RenderGraphError);
  g.addPass<Empty>(
      "gbuffer",
      [&](PassBuilder& b, Empty&) {
        auto& gb = bb.add<GBufferData>();
        gb.albedo = b.write(b.create("albedo", kHdr), Usage::ColorAttachment);
        gb.depth = b.write(b.create("depth", {GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, 64, 32, 1, 1}),
                           Usage::DepthAttachment);
      },
      noop);
  ASSERT_TRUE(bb.has<GBufferData>());
  bool sawDepth = false;
  g.addPass<Empty>(
      "lighting",
      [&](PassBuilder& b, Empty&) {
        const auto& gb = bb.get<GBufferData>();
        b.read(gb.albedo, Usage::Sampled);
        b.read(gb.depth, Usage::Sampled);
        b.sideEffect();
      },
      [&](const Empty&, PassResources& r) {
        sawDepth = r.desc(bb.get<GBufferData>().depth).format == GL_DEPTH_COMPONENT32F;
      });
  g.execute();
  EXPECT_FALSE(g.isCulled("gbuffer"));
  EXPECT_TRUE(sawDepth);
  bb.add<int>(5);
  bb.add<int>(6); // replaces
  EXPECT_EQ(bb.get<int>(), 6);
}

TEST_F(GraphTest, GraphvizShowsPassesResourcesUsagesAndCulling) {
  RenderGraph g(runtime);
  BufferHandle indirect = g.importBuffer("indirect", {64}, 5);
  g.addPass<Empty>(
      "ProbeMC", [&](PassBuilder& b, Empty&) { indirect = b.write(indirect, Usage::SsboWrite); }, noop);
  g.addPass<Empty>(
      "GBuffer",
      [&](PassBuilder& b, Empty&) {
        b.read(indirect, Usage::IndirectArgs);
        b.sideEffect();
      },
      noop);
  g.addPass<Empty>(
      "Orphan",
      [&](PassBuilder& b, Empty&) { (void)b.write(b.create("junk", kHdr), Usage::ColorAttachment); }, noop);
  g.compile();
  std::ostringstream os;
  g.dumpGraphviz(os);
  const std::string dot = os.str();
  EXPECT_EQ(dot.rfind("digraph RenderGraph {", 0), 0u);
  EXPECT_NE(dot.find("label=\"ProbeMC\""), std::string::npos) << dot;
  EXPECT_NE(dot.find("label=\"GBuffer\\n(side effect)\\nbarrier: GL_COMMAND_BARRIER_BIT\""),
            std::string::npos)
      << dot;
  EXPECT_NE(dot.find("indirect v1"), std::string::npos) << dot;
  EXPECT_NE(dot.find("[label=\"SsboWrite\"]"), std::string::npos) << dot;
  EXPECT_NE(dot.find("[label=\"IndirectArgs\"]"), std::string::npos) << dot;
  EXPECT_NE(dot.find("shape=box"), std::string::npos);
  EXPECT_NE(dot.find("shape=ellipse"), std::string::npos);
  // The culled pass is drawn grey.
  const std::size_t orphan = dot.find("label=\"Orphan\"");
  ASSERT_NE(orphan, std::string::npos);
  const std::string orphanLine = dot.substr(orphan, dot.find('\n', orphan) - orphan);
  EXPECT_NE(orphanLine.find("fillcolor=\"#e0e0e0\""), std::string::npos) << orphanLine;
}
