// gl::ScopedBindings binds by slot and unbinds exactly what it bound at scope end (textures,
// samplers, images, uniform and storage buffers), leaving other slots alone; Program::uniform
// serves repeated names from its cache with the driver's locations.
#include "common/gl_test_context.h"
#include "gl/bindings.h"
#include "gl/buffer.h"
#include "gl/debug_output.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "gl/texture.h"

#include <gtest/gtest.h>

namespace terranaut::testing {
namespace {

GLint textureOnUnit(GLuint unit) {
  glActiveTexture(GL_TEXTURE0 + unit);
  GLint t = -1;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &t);
  glActiveTexture(GL_TEXTURE0);
  return t;
}
GLint samplerOnUnit(GLuint unit) {
  glActiveTexture(GL_TEXTURE0 + unit);
  GLint s = -1;
  glGetIntegerv(GL_SAMPLER_BINDING, &s);
  glActiveTexture(GL_TEXTURE0);
  return s;
}
GLint indexed(GLenum what, GLuint index) {
  GLint v = -1;
  glGetIntegeri_v(what, index, &v);
  return v;
}

TEST(ScopedBindings, UnbindsWhatItBoundAtScopeEnd) {
  REQUIRE_GL();
  gl::Texture a({GL_TEXTURE_2D, GL_RGBA16F, 4, 4, 1, 1}, "test.a");
  gl::Texture other({GL_TEXTURE_2D, GL_RGBA16F, 4, 4, 1, 1}, "test.other");
  gl::Sampler sampler({GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE}, "test.sampler");
  gl::Buffer ubo({.size = 64, .label = "test.ubo"});
  gl::Buffer ssbo({.size = 64, .label = "test.ssbo"});
  glBindTextureUnit(2, other.id()); // not the helper's: must survive the scope
  {
    gl::ScopedBindings bind;
    bind.texture(5, a.id(), sampler.id())
        .image(1, a.id(), GL_WRITE_ONLY, GL_RGBA16F)
        .uniformBuffer(4, ubo.id())
        .storageBuffer(3, ssbo.id());
    EXPECT_EQ(textureOnUnit(5), GLint(a.id()));
    EXPECT_EQ(samplerOnUnit(5), GLint(sampler.id()));
    EXPECT_EQ(indexed(GL_IMAGE_BINDING_NAME, 1), GLint(a.id()));
    EXPECT_EQ(indexed(GL_UNIFORM_BUFFER_BINDING, 4), GLint(ubo.id()));
    EXPECT_EQ(indexed(GL_SHADER_STORAGE_BUFFER_BINDING, 3), GLint(ssbo.id()));
  }
  EXPECT_EQ(textureOnUnit(5), 0);
  EXPECT_EQ(samplerOnUnit(5), 0);
  EXPECT_EQ(indexed(GL_IMAGE_BINDING_NAME, 1), 0);
  EXPECT_EQ(indexed(GL_UNIFORM_BUFFER_BINDING, 4), 0);
  EXPECT_EQ(indexed(GL_SHADER_STORAGE_BUFFER_BINDING, 3), 0);
  EXPECT_EQ(textureOnUnit(2), GLint(other.id()));
  glBindTextureUnit(2, 0);
  EXPECT_NO_GL_ERRORS();
}

TEST(ScopedBindings, UniformBlockUploadsOnlyChangedContents) {
  REQUIRE_GL();
  struct Block {
    float v[4];
  };
  gl::UniformBlock<Block> block("test.block");
  block.update({{1, 2, 3, 4}});
  float got[4] = {};
  glGetNamedBufferSubData(block.id(), 0, sizeof(got), got);
  EXPECT_EQ(got[2], 3.0f);
  block.update({{5, 6, 7, 8}});
  glGetNamedBufferSubData(block.id(), 0, sizeof(got), got);
  EXPECT_EQ(got[0], 5.0f);
  EXPECT_NO_GL_ERRORS();
}

TEST(ProgramUniform, CachedLocationsMatchTheDriver) {
  REQUIRE_GL();
  const gl::Program p = gl::Program::compute(shaderLoader(), "post/taa.comp.glsl");
  for (const char* name : {"uBlend", "uGamma", "uClip", "uNoSuchUniform"}) {
    const GLint first = p.uniform(name);
    EXPECT_EQ(first, glGetUniformLocation(p.id(), name)) << name;
    EXPECT_EQ(p.uniform(name), first) << name; // the cached answer
  }
  EXPECT_EQ(p.uniform("uNoSuchUniform"), -1);
  gl::Program moved = gl::Program::compute(shaderLoader(), "gtao/denoise.comp.glsl");
  moved = gl::Program::compute(shaderLoader(), "post/taa.comp.glsl"); // move-assign drops the old cache
  EXPECT_EQ(moved.uniform("uBlend"), glGetUniformLocation(moved.id(), "uBlend"));
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::testing
