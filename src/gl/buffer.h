// Buffer: move-only owner of a GL buffer with immutable storage (glNamedBufferStorage).
#pragma once
#include "gl/gl.h"
#include "gl/unique_name.h"

#include <cstddef>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

namespace terranaut::gl {

struct BufferDesc {
  std::size_t size = 0;
  GLbitfield flags = GL_DYNAMIC_STORAGE_BIT; // glNamedBufferStorage flags
  const void* data = nullptr;                // optional initial contents (size bytes)
  std::string_view label;
};

struct BufferTraits {
  static constexpr ObjectKind kind = ObjectKind::Buffer;
  static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};

class Buffer : public UniqueName<BufferTraits> {
public:
  Buffer() = default;
  explicit Buffer(const BufferDesc& desc);
  Buffer(Buffer&& o) noexcept : UniqueName(std::move(o)), size_(std::exchange(o.size_, 0)) {}
  Buffer& operator=(Buffer&& o) noexcept {
    if (this != &o) {
      UniqueName::operator=(std::move(o));
      size_ = std::exchange(o.size_, 0);
    }
    return *this;
  }

  std::size_t size() const { return size_; }

  void upload(const void* data, std::size_t bytes, std::size_t offset = 0);
  template <class T> void upload(std::span<const T> v, std::size_t offset = 0) {
    upload(v.data(), v.size_bytes(), offset);
  }
  void clearToZero();
  void read(void* out, std::size_t bytes, std::size_t offset = 0) const; // glGetNamedBufferSubData
  template <class T> std::vector<T> readAll() const {
    std::vector<T> v(size_ / sizeof(T));
    read(v.data(), v.size() * sizeof(T));
    return v;
  }
  void bindBase(GLenum target, GLuint index) const { glBindBufferBase(target, index, id_); }

private:
  std::size_t size_ = 0;
};

} // namespace terranaut::gl
