// GlBackend: thin; all policy lives in the GL-free core.
#include "render_graph/gl_backend.h"

#include <string>

namespace terranaut::render_graph {

// The core's barrier table uses glad's constants directly; guard the ones glMemoryBarrier must accept.
static_assert(GL_COMMAND_BARRIER_BIT == 0x40 && GL_SHADER_STORAGE_BARRIER_BIT == 0x2000);

std::uint32_t GlBackend::createTexture(const TextureDesc& desc, std::string_view label) {
  gl::Texture t(desc, label);
  const std::uint32_t id = t.id();
  textures_.emplace(id, std::move(t));
  return id;
}

std::uint32_t GlBackend::createBuffer(const BufferDesc& desc, std::string_view label) {
  gl::BufferDesc d;
  d.size = desc.size;
  d.flags = desc.flags;
  d.label = label;
  gl::Buffer b(d);
  const std::uint32_t id = b.id();
  buffers_.emplace(id, std::move(b));
  return id;
}

void GlBackend::pushDebugGroup(std::string_view name) {
  if (glPushDebugGroup)
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, static_cast<GLsizei>(name.size()), name.data());
}
void GlBackend::popDebugGroup() {
  // A pass never leaves its program bound for the next one: NVIDIA validates the current program's
  // samplers on later state changes (clears), and a compute program with a shadow sampler left
  // current warned of undefined behaviour in the next frame's shadow pass.
  glUseProgram(0);
  if (glPopDebugGroup)
    glPopDebugGroup();
}

std::uint32_t GlBackend::createTimestampQuery() {
  gl::Query q(GL_TIMESTAMP, "rg:timestamp");
  const std::uint32_t id = q.id();
  queries_.emplace(id, std::move(q));
  return id;
}

bool GlBackend::queryAvailable(std::uint32_t query) {
  GLint available = 0;
  glGetQueryObjectiv(query, GL_QUERY_RESULT_AVAILABLE, &available);
  return available != 0;
}

std::uint64_t GlBackend::queryResultNs(std::uint32_t query) {
  GLuint64 ns = 0;
  glGetQueryObjectui64v(query, GL_QUERY_RESULT, &ns);
  return ns;
}

std::uint32_t GlBackend::insertFence() {
  const std::uint32_t id = nextFence_++;
  fences_.emplace(id, gl::Fence::insert());
  return id;
}

void GlBackend::waitFence(std::uint32_t fence) {
  auto it = fences_.find(fence);
  if (it == fences_.end())
    return;
  // A GPU frame that takes a second means a hung or lost device; pacing then gives up rather than
  // hanging the loop (the next GL call reports the loss).
  constexpr std::uint64_t kTimeoutNs = 1'000'000'000;
  (void)it->second.wait(kTimeoutNs);
}

} // namespace terranaut::render_graph
