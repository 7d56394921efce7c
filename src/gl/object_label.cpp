// Debug labels and the live GL object counters.
#include "gl/object_label.h"

#include <atomic>
#include <string>

namespace terranaut::gl {
namespace {
std::array<std::atomic<int>, kObjectKinds> g_live{};
constexpr std::array<std::string_view, kObjectKinds> kNames{
    "buffer",       "texture", "sampler", "framebuffer", "query",
    "vertex_array", "program", "shader",  "fence",       "other"};
std::atomic<int>& slot(ObjectKind k) {
  return g_live[static_cast<std::size_t>(k) % kObjectKinds];
}
} // namespace

void labelObject(GLenum identifier, GLuint id, std::string_view label) {
  if (label.empty() || !glObjectLabel)
    return;
  std::string s(label);
  glObjectLabel(identifier, id, static_cast<GLsizei>(s.size()), s.c_str());
}

std::string_view objectKindName(ObjectKind k) {
  return kNames[static_cast<std::size_t>(k) % kObjectKinds];
}

int liveObjectCount() {
  int n = 0;
  for (const auto& c : g_live)
    n += c.load(std::memory_order_relaxed);
  return n;
}
int liveObjectCount(ObjectKind k) {
  return slot(k).load(std::memory_order_relaxed);
}
std::array<int, kObjectKinds> liveObjectCounts() {
  std::array<int, kObjectKinds> out{};
  for (std::size_t i = 0; i < kObjectKinds; ++i)
    out[i] = g_live[i].load(std::memory_order_relaxed);
  return out;
}

namespace detail {
void countCreate(ObjectKind k) {
  slot(k).fetch_add(1, std::memory_order_relaxed);
}
void countDestroy(ObjectKind k) {
  slot(k).fetch_sub(1, std::memory_order_relaxed);
}
} // namespace detail
} // namespace terranaut::gl
