// ScopedBindings: record what was bound, unbind exactly that.
#include "gl/bindings.h"

#include <bit>
#include <stdexcept>
#include <string>

namespace terranaut::gl {

namespace {
std::uint32_t bit(GLuint slot) {
  if (slot >= 32)
    throw std::out_of_range("ScopedBindings: slot " + std::to_string(slot) + " >= 32");
  return 1u << slot;
}
template <class Fn> void forEachSlot(std::uint32_t mask, Fn fn) {
  for (; mask; mask &= mask - 1)
    fn(static_cast<GLuint>(std::countr_zero(mask)));
}
} // namespace

ScopedBindings& ScopedBindings::texture(GLuint unit, GLuint texture, GLuint sampler) {
  glBindTextureUnit(unit, texture);
  textures_ |= bit(unit);
  if (sampler || (samplers_ & bit(unit))) {
    glBindSampler(unit, sampler);
    samplers_ |= bit(unit);
  }
  return *this;
}

ScopedBindings& ScopedBindings::image(GLuint unit, GLuint texture, GLenum access, GLenum format, GLint level,
                                      GLboolean layered) {
  glBindImageTexture(unit, texture, level, layered, 0, access, format);
  images_ |= bit(unit);
  return *this;
}

ScopedBindings& ScopedBindings::uniformBuffer(GLuint slot, GLuint buffer) {
  glBindBufferBase(GL_UNIFORM_BUFFER, slot, buffer);
  uniforms_ |= bit(slot);
  return *this;
}

ScopedBindings& ScopedBindings::storageBuffer(GLuint slot, GLuint buffer) {
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, slot, buffer);
  storage_ |= bit(slot);
  return *this;
}

ScopedBindings::~ScopedBindings() {
  forEachSlot(textures_, [](GLuint u) { glBindTextureUnit(u, 0); });
  forEachSlot(samplers_, [](GLuint u) { glBindSampler(u, 0); });
  forEachSlot(images_, [](GLuint u) { glBindImageTexture(u, 0, 0, GL_FALSE, 0, GL_READ_ONLY, GL_R8); });
  forEachSlot(uniforms_, [](GLuint s) { glBindBufferBase(GL_UNIFORM_BUFFER, s, 0); });
  forEachSlot(storage_, [](GLuint s) { glBindBufferBase(GL_SHADER_STORAGE_BUFFER, s, 0); });
}

} // namespace terranaut::gl
