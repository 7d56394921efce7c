// Implementations of the small GL owners.
#include "gl/objects.h"

#include "gl/object_label.h"

namespace terranaut::gl {

Sampler::Sampler(const SamplerDesc& d, std::string_view label) {
  GLuint id = 0;
  glCreateSamplers(1, &id);
  adopt(id);
  glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(d.minFilter));
  glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(d.magFilter));
  glSamplerParameteri(id, GL_TEXTURE_WRAP_S, static_cast<GLint>(d.wrap));
  glSamplerParameteri(id, GL_TEXTURE_WRAP_T, static_cast<GLint>(d.wrap));
  glSamplerParameteri(id, GL_TEXTURE_WRAP_R, static_cast<GLint>(d.wrap));
  glSamplerParameteri(id, GL_TEXTURE_COMPARE_MODE, static_cast<GLint>(d.compareMode));
  glSamplerParameteri(id, GL_TEXTURE_COMPARE_FUNC, static_cast<GLint>(d.compareFunc));
  if (d.anisotropy > 1.0f &&
      (GLAD_GL_ARB_texture_filter_anisotropic || GLAD_GL_EXT_texture_filter_anisotropic))
    glSamplerParameterf(id, GL_TEXTURE_MAX_ANISOTROPY, d.anisotropy);
  labelObject(GL_SAMPLER, id, label);
}

Framebuffer::Framebuffer(std::string_view label) {
  GLuint id = 0;
  glCreateFramebuffers(1, &id);
  adopt(id);
  labelObject(GL_FRAMEBUFFER, id, label);
}
void Framebuffer::attachColor(int index, GLuint texture, int level) {
  glNamedFramebufferTexture(id_, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(index), texture, level);
}
void Framebuffer::attachColorLayer(int index, GLuint texture, int level, int layer) {
  glNamedFramebufferTextureLayer(id_, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(index), texture, level,
                                 layer);
}
void Framebuffer::attachDepth(GLuint texture, int level) {
  glNamedFramebufferTexture(id_, GL_DEPTH_ATTACHMENT, texture, level);
}
void Framebuffer::attachDepthLayer(GLuint texture, int level, int layer) {
  glNamedFramebufferTextureLayer(id_, GL_DEPTH_ATTACHMENT, texture, level, layer);
}
void Framebuffer::setDrawBuffers(std::initializer_list<GLenum> buffers) {
  glNamedFramebufferDrawBuffers(id_, static_cast<GLsizei>(buffers.size()), buffers.begin());
}
bool Framebuffer::complete() const {
  return glCheckNamedFramebufferStatus(id_, GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

Query::Query(GLenum target, std::string_view label) : target_(target) {
  GLuint id = 0;
  glCreateQueries(target, 1, &id);
  adopt(id);
  labelObject(GL_QUERY, id, label);
}
bool Query::available() const {
  GLint avail = 0;
  glGetQueryObjectiv(id_, GL_QUERY_RESULT_AVAILABLE, &avail);
  return avail != 0;
}
std::uint64_t Query::result() const {
  GLuint64 v = 0;
  glGetQueryObjectui64v(id_, GL_QUERY_RESULT, &v);
  return v;
}

VertexArray::VertexArray(std::string_view label) {
  GLuint id = 0;
  glCreateVertexArrays(1, &id);
  adopt(id);
  labelObject(GL_VERTEX_ARRAY, id, label);
}

Fence Fence::insert() {
  Fence f;
  f.sync_ = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  detail::countCreate(ObjectKind::Fence);
  return f;
}
bool Fence::signaled() const {
  if (!sync_)
    return true;
  GLint v = 0;
  glGetSynciv(sync_, GL_SYNC_STATUS, 1, nullptr, &v);
  return v == GL_SIGNALED;
}
bool Fence::wait(std::uint64_t timeoutNs) const {
  if (!sync_)
    return true;
  GLenum r = glClientWaitSync(sync_, GL_SYNC_FLUSH_COMMANDS_BIT, timeoutNs);
  return r == GL_ALREADY_SIGNALED || r == GL_CONDITION_SATISFIED;
}
void Fence::reset() {
  if (sync_) {
    glDeleteSync(sync_);
    detail::countDestroy(ObjectKind::Fence);
    sync_ = nullptr;
  }
}

} // namespace terranaut::gl
