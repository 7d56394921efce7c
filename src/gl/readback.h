// Reads an RGBA8 texture back to client memory, top row first (PNG order).
#pragma once
#include "gl/gl.h"

#include <cstdint>
#include <vector>

namespace terranaut::gl {
std::vector<std::uint8_t> readTextureRgba8TopFirst(GLuint texture, int width, int height);
} // namespace terranaut::gl
