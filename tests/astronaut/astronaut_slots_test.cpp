// The astronaut shaders' literal bindings against their C++ mirror (src/astronaut/gpu/skin_layout.h),
// as the driver reports them after linking: the base-colour sampler's unit and every skinning SSBO
// binding of the skin kernel and of the G-buffer vertex shader.
#include "astronaut/gpu/skin_layout.h"
#include "common/gl_test_context.h"
#include "gl/debug_output.h"
#include "gl/program.h"

#include <gtest/gtest.h>

namespace terranaut::testing {
namespace {
namespace ag = astronaut::gpu;

GLint storageBinding(const gl::Program& p, const char* block) {
  const GLuint index = glGetProgramResourceIndex(p.id(), GL_SHADER_STORAGE_BLOCK, block);
  EXPECT_NE(index, GL_INVALID_INDEX) << block;
  const GLenum prop = GL_BUFFER_BINDING;
  GLint binding = -1;
  if (index != GL_INVALID_INDEX)
    glGetProgramResourceiv(p.id(), GL_SHADER_STORAGE_BLOCK, index, 1, &prop, 1, nullptr, &binding);
  return binding;
}

TEST(AstronautSlots, ShadersBindWhereTheCppMirrorSays) {
  REQUIRE_GL();
  const gl::Program draw =
      gl::Program::graphics(shaderLoader(), "astronaut/astronaut.vert.glsl", "astronaut/astronaut.frag.glsl");
  const GLint loc = glGetUniformLocation(draw.id(), "uBaseColorTex");
  ASSERT_GE(loc, 0);
  GLint unit = -1;
  glGetUniformiv(draw.id(), loc, &unit);
  EXPECT_EQ(unit, GLint(ag::kBaseColorUnit));
  EXPECT_EQ(storageBinding(draw, "Skinned"), GLint(ag::kSkinned));
  EXPECT_EQ(storageBinding(draw, "PrevSkinned"), GLint(ag::kPrevSkinned));
  EXPECT_EQ(storageBinding(draw, "Uvs"), GLint(ag::kUvs));

  const gl::Program skin = gl::Program::compute(shaderLoader(), "astronaut/skin.comp.glsl");
  EXPECT_EQ(storageBinding(skin, "BindPositions"), GLint(ag::kBindPositions));
  EXPECT_EQ(storageBinding(skin, "BindNormals"), GLint(ag::kBindNormals));
  EXPECT_EQ(storageBinding(skin, "Joints"), GLint(ag::kJoints));
  EXPECT_EQ(storageBinding(skin, "Weights"), GLint(ag::kWeights));
  EXPECT_EQ(storageBinding(skin, "PaletteBase"), GLint(ag::kPaletteBase));
  EXPECT_EQ(storageBinding(skin, "Palette"), GLint(ag::kPalette));
  EXPECT_EQ(storageBinding(skin, "Skinned"), GLint(ag::kSkinned));
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::testing
