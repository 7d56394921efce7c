// Render graph on a real (headless) GL context: a compute pass writes indirect args, vertices and an
// image; a draw consumes them via glDrawArraysIndirect. The graph's derived barrier is what orders them.
#include "common/gl_test_context.h"
#include "gl/buffer.h"
#include "gl/debug_output.h"
#include "gl/objects.h"
#include "gl/texture.h"
#include "render_graph/gl_backend.h"
#include "render_graph/render_graph.h"

#include <gtest/gtest.h>

#include <array>
#include <string>

using namespace terranaut;
using namespace terranaut::render_graph;

namespace {

constexpr const char* kCompute = R"(#version 450
layout(local_size_x = 1) in;
layout(std430, binding = 0) writeonly buffer Indirect { uint cmd[4]; };
layout(std430, binding = 1) writeonly buffer Verts { vec4 pos[3]; };
layout(binding = 0, rgba8) writeonly uniform image2D scratch;
void main() {
  pos[0] = vec4(-1.0, -1.0, 0.0, 1.0);
  pos[1] = vec4(3.0, -1.0, 0.0, 1.0);
  pos[2] = vec4(-1.0, 3.0, 0.0, 1.0);
  cmd[0] = 3u; cmd[1] = 1u; cmd[2] = 0u; cmd[3] = 0u;
  imageStore(scratch, ivec2(0), vec4(0.0, 1.0, 0.0, 1.0));
})";
constexpr const char* kVertex = R"(#version 450
layout(std430, binding = 1) readonly buffer Verts { vec4 pos[]; };
void main() { gl_Position = pos[gl_VertexID]; })";
constexpr const char* kFragment = R"(#version 450
layout(binding = 0) uniform sampler2D scratch;
layout(location = 0) out vec4 color;
void main() { color = vec4(1.0, texelFetch(scratch, ivec2(0), 0).g, 0.0, 1.0); })";

GLuint compileProgram(std::initializer_list<std::pair<GLenum, const char*>> stages, std::string& log) {
  GLuint program = glCreateProgram();
  for (auto [type, src] : stages) {
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char buf[2048] = {};
      glGetShaderInfoLog(s, sizeof buf, nullptr, buf);
      log += buf;
    }
    glAttachShader(program, s);
    glDeleteShader(s);
  }
  glLinkProgram(program);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) {
    char buf[2048] = {};
    glGetProgramInfoLog(program, sizeof buf, nullptr, buf);
    log += buf;
  }
  return program;
}

struct Fixture {
  gl::Buffer indirect{{.size = 16, .flags = GL_DYNAMIC_STORAGE_BIT, .label = "t.rg.indirect"}};
  gl::Buffer verts{{.size = 3 * 16, .flags = GL_DYNAMIC_STORAGE_BIT, .label = "t.rg.verts"}};
  gl::Texture target{{GL_TEXTURE_2D, GL_RGBA8, 8, 8, 1, 1}, "t.rg.target"};
  gl::Framebuffer fbo{"t.rg.fbo"};
  gl::VertexArray vao{"t.rg.vao"};
  GLuint compute = 0;
  GLuint draw = 0;
  std::string log;
  Fixture() {
    indirect.clearToZero();
    verts.clearToZero();
    fbo.attachColor(0, target.id());
    fbo.setDrawBuffers({GL_COLOR_ATTACHMENT0});
    compute = compileProgram({{GL_COMPUTE_SHADER, kCompute}}, log);
    draw = compileProgram({{GL_VERTEX_SHADER, kVertex}, {GL_FRAGMENT_SHADER, kFragment}}, log);
  }
  ~Fixture() {
    glDeleteProgram(compute);
    glDeleteProgram(draw);
  }
  std::array<unsigned char, 4> centre() {
    std::array<unsigned char, 8 * 8 * 4> px{};
    glGetTextureImage(target.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(px.size()), px.data());
    const std::size_t i = (4 * 8 + 4) * 4;
    return {px[i], px[i + 1], px[i + 2], px[i + 3]};
  }
};

struct MarchData {
  BufferHandle indirect, verts;
  TextureHandle scratch;
};
struct DrawData {
  BufferHandle indirect, verts;
  TextureHandle scratch, target;
};

// One frame: "march" (compute) then "terrain" (indirect draw). declareReads=false models a pass that
// binds the buffers behind the graph's back.
const MarchData& buildFrame(RenderGraph& g, Fixture& f, bool declareReads) {
  const TextureDesc scratchDesc{GL_TEXTURE_2D, GL_RGBA8, 4, 4, 1, 1};
  BufferHandle indirect = g.importBuffer("indirect", {16}, f.indirect.id());
  BufferHandle verts = g.importBuffer("verts", {48}, f.verts.id());
  TextureHandle target = g.importTexture("target", f.target.desc(), f.target.id());
  const MarchData& march = g.addPass<MarchData>(
      "march",
      [&](PassBuilder& b, MarchData& d) {
        d.indirect = indirect = b.write(indirect, Usage::SsboWrite);
        d.verts = verts = b.write(verts, Usage::SsboWrite);
        d.scratch = b.write(b.create("scratch", scratchDesc), Usage::StorageWrite);
      },
      [prog = f.compute](const MarchData& d, PassResources& r) {
        glUseProgram(prog);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, r.buffer(d.indirect));
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, r.buffer(d.verts));
        glBindImageTexture(0, r.texture(d.scratch), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
        glDispatchCompute(1, 1, 1);
      });
  g.addPass<DrawData>(
      "terrain",
      [&](PassBuilder& b, DrawData& d) {
        if (declareReads) {
          d.indirect = b.read(indirect, Usage::IndirectArgs);
          d.verts = b.read(verts, Usage::VertexPull);
        }
        d.scratch = b.read(march.scratch, Usage::Sampled);
        d.target = target = b.write(target, Usage::ColorAttachment);
      },
      [&f, declareReads](const DrawData& d, PassResources& r) {
        glBindFramebuffer(GL_FRAMEBUFFER, f.fbo.id());
        glViewport(0, 0, 8, 8);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glUseProgram(f.draw);
        glBindVertexArray(f.vao.id());
        glBindTextureUnit(0, r.texture(d.scratch));
        const GLuint ind = declareReads ? r.buffer(d.indirect) : f.indirect.id();
        const GLuint vtx = declareReads ? r.buffer(d.verts) : f.verts.id();
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, vtx);
        glBindBuffer(GL_DRAW_INDIRECT_BUFFER, ind);
        glDrawArraysIndirect(GL_TRIANGLES, nullptr);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
      });
  return march;
}

} // namespace

TEST(RenderGraphGl, ComputeThenIndirectDrawIsCorrectWithTheDerivedBarrier) {
  REQUIRE_GL();
  Fixture f;
  ASSERT_TRUE(f.log.empty()) << f.log;
  GlBackend backend;
  GraphRuntime runtime(backend);
  RenderGraph g(runtime);
  const MarchData& march = buildFrame(g, f, /*declareReads=*/true);
  g.compile();
  EXPECT_TRUE(glIsTexture(g.physicalId(march.scratch))); // the pool made a real GL texture
  EXPECT_FALSE(g.isCulled("march"));                     // kept alive by the imported buffers it writes
  EXPECT_EQ(g.barriersBefore("terrain"), GLbitfield(GL_COMMAND_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT |
                                                    GL_TEXTURE_FETCH_BARRIER_BIT));
  g.execute();
  const auto px = f.centre();
  EXPECT_EQ(px[0], 255); // the indirect draw covered the target...
  EXPECT_EQ(px[1], 255); // ...and sampled the image the compute stored into a pooled texture
  EXPECT_EQ(px[2], 0);
  EXPECT_NO_GL_ERRORS();
}

TEST(RenderGraphGl, UndeclaredReadsGetNoBarrier) {
  // Without b.read(indirect, IndirectArgs) the graph cannot know the draw consumes the compute's
  // output: no COMMAND/SHADER_STORAGE bits are issued, so on a real GPU the draw may read stale
  // args. (The outcome of that race is driver-dependent, so only the missing bits are asserted.)
  REQUIRE_GL();
  Fixture f;
  ASSERT_TRUE(f.log.empty()) << f.log;
  GlBackend backend;
  GraphRuntime runtime(backend);
  RenderGraph g(runtime);
  buildFrame(g, f, /*declareReads=*/false);
  g.compile();
  EXPECT_EQ(g.barriersBefore("terrain"), GLbitfield(GL_TEXTURE_FETCH_BARRIER_BIT));
  EXPECT_NO_GL_ERRORS();
}

TEST(RenderGraphGl, TimersAndPoolAcrossFrames) {
  REQUIRE_GL();
  Fixture f;
  ASSERT_TRUE(f.log.empty()) << f.log;
  GlBackend backend;
  GraphRuntime runtime(backend, RuntimeOptions{.timerFrames = 3});
  for (int frame = 0; frame < 6; ++frame) {
    RenderGraph g(runtime);
    buildFrame(g, f, true);
    g.execute();
  }
  glFinish();
  EXPECT_EQ(runtime.pool().textureCounters().created, 1u); // the scratch image, made once
  EXPECT_EQ(runtime.pool().textureCounters().reused, 5u);
  EXPECT_EQ(runtime.stats().summary("terrain").cpu.samples, 6u);
  // Frames 0..2 came round again; their timestamps were read only if available (never waited for).
  EXPECT_EQ(runtime.timers().harvested() + runtime.timers().dropped(), 2u * 3u);
  EXPECT_NO_GL_ERRORS();
}
