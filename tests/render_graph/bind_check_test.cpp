// The bind check (render_graph/bind_check.h): a pass that binds or attaches a graph resource its setup
// did not declare (or clears, copies or uploads by name) fails with a message naming the pass and the
// resource, through ScopedBindings and raw glBind* alike; declared resources and a pass's private objects
// pass; off, nothing is checked.
#include "common/gl_test_context.h"
#include "gl/bind_guard.h"
#include "gl/bindings.h"
#include "gl/debug_output.h"
#include "gl/texture.h"
#include "render_graph/bind_check.h"
#include "render_graph/gl_backend.h"
#include "render_graph/render_graph.h"

#include <gtest/gtest.h>

#include <string>

using namespace terranaut;
using namespace terranaut::render_graph;

namespace {

const TextureDesc kDesc{GL_TEXTURE_2D, GL_RGBA8, 4, 4, 1, 1};

struct Pair {
  TextureHandle a, b;
};

// "Producer" writes two graph textures; "Consumer" declares a read of `a` only and then runs `bind`
// with the GL names of a, b and a private texture; "Keeper" reads b afterwards. Returns the execute() error,
// "" when none.
template <class Bind> std::string run(bool guard, Bind bind) {
  GlBackend backend(false);
  GraphRuntime runtime(backend, RuntimeOptions{TimingMode::Off});
  runtime.setBindGuard(guard);
  gl::Texture mine(kDesc, "private");
  const GLuint mineId = mine.id();
  RenderGraph g(runtime);
  const Pair& made = g.addPass<Pair>(
      "Producer",
      [&](PassBuilder& b, Pair& d) {
        d.a = b.write(b.create("a", kDesc), Usage::TransferWrite);
        d.b = b.write(b.create("b", kDesc), Usage::TransferWrite);
      },
      [](const Pair& d, PassResources& res) {
        const GLubyte zero[4] = {};
        glClearTexImage(res.texture(d.a), 0, GL_RGBA, GL_UNSIGNED_BYTE, zero);
        glClearTexImage(res.texture(d.b), 0, GL_RGBA, GL_UNSIGNED_BYTE, zero);
      });
  const Pair producedHandles = made;
  struct Use {
    TextureHandle a;
    GLuint bId;
  };
  std::uint32_t bId = 0;
  g.addPass<Use>(
      "Consumer",
      [&](PassBuilder& b, Use& d) {
        d.a = b.read(producedHandles.a, Usage::Sampled);
        b.sideEffect();
      },
      [&](const Use& d, PassResources& res) { bind(res.texture(d.a), bId, mineId); });
  // A later reader keeps b alive (and its GL name a graph resource) while Consumer runs.
  g.addPass<Use>(
      "Keeper",
      [&](PassBuilder& b, Use&) {
        b.read(producedHandles.b, Usage::Sampled);
        b.sideEffect();
      },
      [](const Use&, PassResources&) {});
  // b's GL name is resolved after compile (pool assignment) so Consumer's callback can see it.
  g.compile();
  bId = g.physicalId(producedHandles.b);
  try {
    g.execute();
  } catch (const RenderGraphError& e) {
    return e.what();
  }
  return {};
}

} // namespace

TEST(BindCheck, DeclaredAndPrivateBindsPass) {
  REQUIRE_GL();
  const auto realBind = glad_glBindTextureUnit;
  EXPECT_EQ(run(true,
                [](GLuint a, GLuint, GLuint mine) {
                  gl::ScopedBindings bind;
                  bind.texture(0, a).texture(1, mine).image(0, mine, GL_READ_ONLY, GL_RGBA8);
                }),
            "");
  EXPECT_EQ(glad_glBindTextureUnit, realBind) << "the guard's wrappers must be gone after execute()";
  EXPECT_NO_GL_ERRORS();
}

TEST(BindCheck, UndeclaredGraphTextureFailsThePass) {
  REQUIRE_GL();
  const auto realBind = glad_glBindImageTexture;
  const std::string helper = run(true, [](GLuint, GLuint b, GLuint) {
    gl::ScopedBindings bind;
    bind.texture(2, b);
  });
  EXPECT_NE(helper.find("pass 'Consumer' binds graph texture 'b'"), std::string::npos) << helper;
  EXPECT_NE(helper.find("glBindTextureUnit"), std::string::npos) << helper;
  // Raw calls are caught too: the check sits on glad's entry points, not only on ScopedBindings.
  const std::string raw = run(true, [](GLuint, GLuint b, GLuint) {
    glBindImageTexture(0, b, 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA8);
  });
  EXPECT_NE(raw.find("pass 'Consumer' binds graph texture 'b'"), std::string::npos) << raw;
  EXPECT_NE(raw.find("glBindImageTexture"), std::string::npos) << raw;
  EXPECT_EQ(glad_glBindImageTexture, realBind) << "a failing pass must still restore the entry points";
  glBindTextureUnit(2, 0);
  EXPECT_NO_GL_ERRORS();
}

// Calls that name a texture without binding it (clear, copy, upload, read-back) are checked too: a clear
// or copy into an undeclared graph texture is as much a hazard as a bind.
TEST(BindCheck, UndeclaredGraphTextureNamedByClearOrCopyFailsThePass) {
  REQUIRE_GL();
  const GLubyte zero[4] = {};
  const std::string clear =
      run(true, [&](GLuint, GLuint b, GLuint) { glClearTexImage(b, 0, GL_RGBA, GL_UNSIGNED_BYTE, zero); });
  EXPECT_NE(clear.find("pass 'Consumer' binds graph texture 'b'"), std::string::npos) << clear;
  EXPECT_NE(clear.find("glClearTexImage"), std::string::npos) << clear;
  const std::string copy = run(true, [](GLuint a, GLuint b, GLuint) {
    glCopyImageSubData(a, GL_TEXTURE_2D, 0, 0, 0, 0, b, GL_TEXTURE_2D, 0, 0, 0, 0, 4, 4, 1);
  });
  EXPECT_NE(copy.find("glCopyImageSubData (destination)"), std::string::npos) << copy;
  const std::string upload = run(true, [&](GLuint, GLuint b, GLuint) {
    glTextureSubImage2D(b, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, zero);
  });
  EXPECT_NE(upload.find("glTextureSubImage2D"), std::string::npos) << upload;
  // Declared and private textures may be named freely.
  EXPECT_EQ(run(true,
                [&](GLuint a, GLuint, GLuint mine) {
                  glClearTexImage(mine, 0, GL_RGBA, GL_UNSIGNED_BYTE, zero);
                  glCopyImageSubData(a, GL_TEXTURE_2D, 0, 0, 0, 0, mine, GL_TEXTURE_2D, 0, 0, 0, 0, 4, 4, 1);
                }),
            "");
  EXPECT_NO_GL_ERRORS();
}

TEST(BindCheck, OffChecksNothing) {
  REQUIRE_GL();
  EXPECT_EQ(run(false,
                [](GLuint, GLuint b, GLuint) {
                  glBindTextureUnit(2, b);
                  glBindTextureUnit(2, 0);
                }),
            "");
  EXPECT_NO_GL_ERRORS();
}

// The tile lists' readers (src/passes/tile_classify.h) bind a graph buffer as the dispatch-indirect
// buffer: glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER) of an undeclared one fails the pass like any bind,
// and passes once the reader declares it IndirectArgs.
static std::string bindDispatchIndirect(bool declared) {
  GlBackend backend(false);
  GraphRuntime runtime(backend, RuntimeOptions{TimingMode::Off});
  runtime.setBindGuard(true);
  RenderGraph g(runtime);
  struct Args {
    BufferHandle args;
  };
  const Args& made = g.addPass<Args>(
      "Producer",
      [&](PassBuilder& b, Args& d) {
        d.args = b.write(b.create("args", BufferDesc{16}), Usage::TransferWrite);
      },
      [](const Args& d, PassResources& res) {
        glClearNamedBufferData(res.buffer(d.args), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
      });
  const BufferHandle args = made.args;
  GLuint id = 0; // resolved after compile (pool assignment)
  g.addPass<Args>(
      "Dispatcher",
      [&](PassBuilder& b, Args&) {
        if (declared)
          b.read(args, Usage::IndirectArgs);
        b.sideEffect();
      },
      [&](const Args&, PassResources&) {
        glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, id);
        glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
      });
  g.addPass<Args>( // keeps the buffer alive while Dispatcher runs
      "Keeper",
      [&](PassBuilder& b, Args&) {
        b.read(args, Usage::IndirectArgs);
        b.sideEffect();
      },
      [](const Args&, PassResources&) {});
  g.compile();
  id = g.physicalId(args);
  try {
    g.execute();
  } catch (const RenderGraphError& e) {
    return e.what();
  }
  return {};
}

TEST(BindCheck, UndeclaredDispatchIndirectBufferFailsThePass) {
  REQUIRE_GL();
  const std::string error = bindDispatchIndirect(false);
  EXPECT_NE(error.find("Dispatcher"), std::string::npos) << error;
  EXPECT_NE(error.find("buffer 'args'"), std::string::npos) << error;
  EXPECT_NE(error.find("glBindBuffer"), std::string::npos) << error;
  EXPECT_EQ(bindDispatchIndirect(true), "");
  EXPECT_NO_GL_ERRORS();
}
