// Texture read-back with the vertical flip GL's bottom-left origin needs.
#include "gl/readback.h"

#include <cstring>

namespace terranaut::gl {
void hostAccessBarrier() {
  // A stall is fine here: the caller is about to wait for the data anyway.
  // barrier-outside-graph: synchronous host read-back helper, called outside any frame graph.
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT | GL_PIXEL_BUFFER_BARRIER_BIT |
                  GL_SHADER_STORAGE_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT);
}

std::vector<std::uint8_t> readTextureRgba8TopFirst(GLuint texture, int width, int height) {
  const size_t row = static_cast<size_t>(width) * 4;
  std::vector<std::uint8_t> bottomFirst(row * static_cast<size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(texture, 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(bottomFirst.size()),
                    bottomFirst.data());
  std::vector<std::uint8_t> out(bottomFirst.size());
  for (int y = 0; y < height; ++y)
    std::memcpy(out.data() + static_cast<size_t>(y) * row,
                bottomFirst.data() + static_cast<size_t>(height - 1 - y) * row, row);
  return out;
}
} // namespace terranaut::gl
