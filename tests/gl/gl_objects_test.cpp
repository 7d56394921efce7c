// RAII owners: creation, labels, moves, and that every name is released (live counter returns).
#include "common/gl_test_context.h"
#include "common/test_paths.h"
#include "gl/buffer.h"
#include "gl/debug_output.h"
#include "gl/object_label.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "gl/shader_loader.h"
#include "gl/texture.h"

#include <gtest/gtest.h>

using namespace terranaut;

TEST(GlObjects, OwnersReleaseEveryName) {
  REQUIRE_GL();
  const int before = gl::liveObjectCount();
  {
    gl::Buffer b({.size = 64, .label = "t.buffer"});
    gl::Texture t2({GL_TEXTURE_2D, GL_RGBA8, 16, 16}, "t.2d");
    gl::Texture ta({GL_TEXTURE_2D_ARRAY, GL_DEPTH_COMPONENT32F, 16, 16, 4}, "t.array");
    gl::Texture t3({GL_TEXTURE_3D, GL_R16F, 8, 8, 8}, "t.3d");
    gl::Texture tc({GL_TEXTURE_CUBE_MAP, GL_RGBA16F, 8, 8, 1, 2}, "t.cube");
    gl::Sampler s({}, "t.sampler");
    gl::Framebuffer f("t.fbo");
    gl::Query q(GL_TIME_ELAPSED, "t.query");
    gl::Fence fence = gl::Fence::insert();
    EXPECT_EQ(gl::liveObjectCount(), before + 9);
    EXPECT_TRUE(glIsBuffer(b.id()));
    char label[64] = {};
    glGetObjectLabel(GL_TEXTURE, t2.id(), sizeof label, nullptr, label);
    EXPECT_STREQ(label, "t.2d");
    gl::Buffer moved = std::move(b);
    EXPECT_EQ(b.id(), 0u);
    EXPECT_TRUE(glIsBuffer(moved.id()));
    f.attachColor(0, t2.id());
    EXPECT_TRUE(f.complete());
    EXPECT_TRUE(fence.wait(1'000'000'000ull));
  }
  EXPECT_EQ(gl::liveObjectCount(), before);
  EXPECT_NO_GL_ERRORS();
}

// The per-kind counters (issue 17 soak): each owner counts under its own kind, and a compiled
// program's shader objects are gone once it is linked.
TEST(GlObjects, CountersArePerKind) {
  REQUIRE_GL();
  using K = gl::ObjectKind;
  const auto before = gl::liveObjectCounts();
  auto delta = [&before](K k) { return gl::liveObjectCount(k) - before[static_cast<std::size_t>(k)]; };
  {
    gl::Buffer b({.size = 16, .label = "k.buffer"});
    gl::Buffer b2({.size = 16, .label = "k.buffer2"});
    gl::Texture t({GL_TEXTURE_2D, GL_RGBA8, 4, 4}, "k.tex");
    gl::Sampler s({}, "k.sampler");
    gl::Framebuffer f("k.fbo");
    gl::Query q(GL_TIME_ELAPSED, "k.query");
    gl::VertexArray v("k.vao");
    gl::Fence fence = gl::Fence::insert();
    const gl::ShaderLoader loader(terranaut::testing::sourceDir() / "tests/data/shaders");
    gl::Program p = gl::Program::compute(loader, "main.comp.glsl");
    EXPECT_TRUE(p.id() != 0); // outside a ProgramBatch the link is checked in the constructor
    EXPECT_EQ(delta(K::Buffer), 2);
    EXPECT_EQ(delta(K::Texture), 1);
    EXPECT_EQ(delta(K::Sampler), 1);
    EXPECT_EQ(delta(K::Framebuffer), 1);
    EXPECT_EQ(delta(K::Query), 1);
    EXPECT_EQ(delta(K::VertexArray), 1);
    EXPECT_EQ(delta(K::Fence), 1);
    EXPECT_EQ(delta(K::Program), 1);
    EXPECT_EQ(delta(K::Shader), 0);   // deleted after the link
    gl::Texture moved = std::move(t); // a move transfers, it does not count
    EXPECT_EQ(delta(K::Texture), 1);
  }
  EXPECT_EQ(gl::liveObjectCounts(), before);
  EXPECT_EQ(gl::objectKindName(gl::ObjectKind::VertexArray), "vertex_array");
  EXPECT_NO_GL_ERRORS();
}

// One RAII idiom (gl/unique_name.h): a moved-from owner holds nothing, a move-assign deletes the name
// it replaces, and a self-move keeps the name. Checked on every owner kind through the live counters.
template <class T, class Make> void checkMoveSemantics(gl::ObjectKind kind, Make make) {
  const int before = gl::liveObjectCount(kind);
  {
    T a = make();
    T b = make();
    const GLuint aId = a.id();
    const GLuint bId = b.id();
    ASSERT_NE(aId, 0u);
    EXPECT_EQ(gl::liveObjectCount(kind), before + 2);
    T c(std::move(a));
    EXPECT_EQ(a.id(), 0u); // moved-from owns nothing
    EXPECT_FALSE(static_cast<bool>(a));
    EXPECT_EQ(c.id(), aId);
    EXPECT_EQ(gl::liveObjectCount(kind), before + 2); // a move transfers, it does not count
    c = std::move(b);                                 // deletes aId
    EXPECT_EQ(gl::liveObjectCount(kind), before + 1);
    EXPECT_EQ(c.id(), bId);
    EXPECT_EQ(b.id(), 0u);
    T& self = c;
    c = std::move(self); // self-move: keeps the name
    EXPECT_EQ(c.id(), bId);
    EXPECT_EQ(gl::liveObjectCount(kind), before + 1);
    a = std::move(c); // into a moved-from owner: nothing to delete
    EXPECT_EQ(a.id(), bId);
    EXPECT_EQ(gl::liveObjectCount(kind), before + 1);
  }
  EXPECT_EQ(gl::liveObjectCount(kind), before);
}

TEST(GlObjects, MoveAssignReleasesTheOldName) {
  REQUIRE_GL();
  using K = gl::ObjectKind;
  checkMoveSemantics<gl::Buffer>(K::Buffer, [] { return gl::Buffer({.size = 16, .label = "m.buf"}); });
  checkMoveSemantics<gl::Texture>(K::Texture, [] {
    return gl::Texture({GL_TEXTURE_2D, GL_RGBA8, 4, 4}, "m.tex");
  });
  checkMoveSemantics<gl::Sampler>(K::Sampler, [] { return gl::Sampler({}, "m.sampler"); });
  checkMoveSemantics<gl::Framebuffer>(K::Framebuffer, [] { return gl::Framebuffer("m.fbo"); });
  checkMoveSemantics<gl::Query>(K::Query, [] { return gl::Query(GL_TIME_ELAPSED, "m.query"); });
  checkMoveSemantics<gl::VertexArray>(K::VertexArray, [] { return gl::VertexArray("m.vao"); });
  const gl::ShaderLoader loader(terranaut::testing::sourceDir() / "tests/data/shaders");
  checkMoveSemantics<gl::Program>(K::Program,
                                  [&loader] { return gl::Program::compute(loader, "main.comp.glsl"); });
  EXPECT_NO_GL_ERRORS();
}

// The desc and size travel with the name; the moved-from owner is left empty.
TEST(GlObjects, MoveCarriesDescAndSize) {
  REQUIRE_GL();
  gl::Texture t({GL_TEXTURE_2D, GL_RGBA16F, 8, 4}, "d.tex");
  gl::Texture u;
  u = std::move(t);
  EXPECT_EQ(u.desc().width, 8);
  EXPECT_EQ(u.desc().format, static_cast<GLenum>(GL_RGBA16F));
  EXPECT_EQ(t.desc(), gl::TextureDesc{});
  gl::Buffer b({.size = 32, .label = "d.buf"});
  gl::Buffer c;
  c = std::move(b);
  EXPECT_EQ(c.size(), 32u);
  EXPECT_EQ(b.size(), 0u);
  EXPECT_NO_GL_ERRORS();
}

TEST(GlObjects, BufferRoundTrip) {
  REQUIRE_GL();
  std::vector<int> data{1, 2, 3, 4};
  gl::Buffer b({.size = 16, .flags = GL_DYNAMIC_STORAGE_BIT, .data = data.data(), .label = "t.rt"});
  auto back = b.readAll<int>();
  EXPECT_EQ(back, data);
  b.clearToZero();
  EXPECT_EQ(b.readAll<int>(), std::vector<int>(4, 0));
  EXPECT_NO_GL_ERRORS();
}

TEST(GlDebug, CallbackCountsErrorsWithGroup) {
  REQUIRE_GL();
  {
    gl::ScopedDebugGroup g("deliberate-error");
    glBindBuffer(0xFFFF, 0); // GL_INVALID_ENUM on purpose
  }
  glFinish();
  EXPECT_EQ(gl::debugErrorCount(), 1);
  gl::resetDebugCounts();
  EXPECT_EQ(gl::debugErrorCount(), 0);
}
