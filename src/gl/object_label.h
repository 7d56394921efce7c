// Debug labels and leak tracking shared by every RAII owner in src/gl/.
#pragma once
#include "gl/gl.h"

#include <array>
#include <string_view>

namespace terranaut::gl {
// Names a GL object for RenderDoc/apitrace and the KHR_debug log.
void labelObject(GLenum identifier, GLuint id, std::string_view label);

// Live-object counters, one per kind of GL object the RAII owners create: each owner counts on
// create and on destroy (a relaxed atomic add: cheap enough for every path). Tests and --dump-state
// ("gl_objects") assert they return to their start value; a leak shows which kind grows.
// Other: an owner that does not name its kind (the no-argument detail::countCreate()).
enum class ObjectKind {
  Buffer,
  Texture,
  Sampler,
  Framebuffer,
  Query,
  VertexArray,
  Program,
  Shader,
  Fence,
  Other,
  Count
};
inline constexpr std::size_t kObjectKinds = static_cast<std::size_t>(ObjectKind::Count);
std::string_view objectKindName(ObjectKind k); // "buffer", "texture", ...
int liveObjectCount();                         // every kind together
int liveObjectCount(ObjectKind k);
std::array<int, kObjectKinds> liveObjectCounts(); // indexed by ObjectKind

namespace detail {
void countCreate(ObjectKind k);
void countDestroy(ObjectKind k);
inline void countCreate() {
  countCreate(ObjectKind::Other);
}
inline void countDestroy() {
  countDestroy(ObjectKind::Other);
}
} // namespace detail
} // namespace terranaut::gl
