// Buffer implementation (DSA only).
#include "gl/buffer.h"

#include "gl/object_label.h"

namespace terranaut::gl {

Buffer::Buffer(const BufferDesc& desc) : size_(desc.size) {
  GLuint id = 0;
  glCreateBuffers(1, &id);
  adopt(id);
  glNamedBufferStorage(id_, static_cast<GLsizeiptr>(desc.size ? desc.size : 4), desc.data, desc.flags);
  labelObject(GL_BUFFER, id_, desc.label);
}

void Buffer::upload(const void* data, std::size_t bytes, std::size_t offset) {
  if (bytes)
    glNamedBufferSubData(id_, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
}

void Buffer::clearToZero() {
  const GLuint zero = 0;
  glClearNamedBufferData(id_, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
}

void Buffer::read(void* out, std::size_t bytes, std::size_t offset) const {
  if (bytes)
    glGetNamedBufferSubData(id_, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), out);
}

} // namespace terranaut::gl
