// Host read-backs: an RGBA8 texture to client memory, top row first (PNG order), and the barrier a
// synchronous read-back (or host overwrite) of a shader-written object needs.
#pragma once
#include "gl/gl.h"

#include <cstdint>
#include <vector>

namespace terranaut::gl {
std::vector<std::uint8_t> readTextureRgba8TopFirst(GLuint texture, int width, int height);
// Call before glGetNamedBufferSubData / glGetTextureImage / glNamedBufferSubData on an object that
// shaders stored into. This is the one glMemoryBarrier outside src/render_graph/, for synchronous
// host access outside any graph (tests, exports, exposure reset); frames derive theirs in the graph.
void hostAccessBarrier();
} // namespace terranaut::gl
