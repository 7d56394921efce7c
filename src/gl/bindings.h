// Binding by named slot with scope-end unbinding. ScopedBindings binds textures (with a sampler),
// images and buffer ranges to the slots glsl/lib/slots.glsl names (C++ mirror: src/passes/slots.h)
// and unbinds exactly those at scope end, so no pass leaves a sampler or image behind for the next.
// UniformBlock<T> owns one std140 parameter block and uploads it only when its contents change.
#pragma once
#include "gl/buffer.h"
#include "gl/gl.h"

#include <cstdint>
#include <cstring>
#include <string_view>

namespace terranaut::gl {

class ScopedBindings {
public:
  ScopedBindings() = default;
  ~ScopedBindings();
  ScopedBindings(const ScopedBindings&) = delete;
  ScopedBindings& operator=(const ScopedBindings&) = delete;

  // `texture` for sampling at `unit`, through `sampler` (0: the texture's own parameters).
  ScopedBindings& texture(GLuint unit, GLuint texture, GLuint sampler = 0);
  // `texture`'s mip `level` as an image at `unit` (layered: every layer/face, for cube maps and 3D).
  ScopedBindings& image(GLuint unit, GLuint texture, GLenum access, GLenum format, GLint level = 0,
                        GLboolean layered = GL_FALSE);
  ScopedBindings& uniformBuffer(GLuint slot, GLuint buffer);
  ScopedBindings& storageBuffer(GLuint slot, GLuint buffer);

private:
  // One bit per slot and kind: what the destructor unbinds (slots >= 32 throw).
  std::uint32_t textures_ = 0, samplers_ = 0, images_ = 0, uniforms_ = 0, storage_ = 0;
};

template <class T> class UniformBlock {
public:
  explicit UniformBlock(std::string_view label)
      : buffer_(BufferDesc{sizeof(T), GL_DYNAMIC_STORAGE_BIT, nullptr, label}) {}
  // Uploads when the contents differ from the last upload (most parameters change rarely); T is a
  // padded std140 mirror with no indeterminate bytes, so memcmp compares values.
  void update(const T& value) {
    if (uploaded_ && std::memcmp(&value, &last_, sizeof(T)) == 0)
      return;
    buffer_.upload(&value, sizeof(T));
    last_ = value;
    uploaded_ = true;
  }
  GLuint id() const { return buffer_.id(); }

private:
  Buffer buffer_;
  T last_{};
  bool uploaded_ = false;
};

} // namespace terranaut::gl
