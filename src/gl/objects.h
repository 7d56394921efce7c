// Small move-only owners: Sampler, Framebuffer, Query, Fence, VertexArray (all DSA, all labelled;
// UniqueName in gl/unique_name.h).
#pragma once
#include "gl/gl.h"
#include "gl/object_label.h"
#include "gl/unique_name.h"

#include <cstdint>
#include <initializer_list>
#include <string_view>
#include <utility>

namespace terranaut::gl {

struct SamplerTraits {
  static constexpr ObjectKind kind = ObjectKind::Sampler;
  static void destroy(GLuint id) { glDeleteSamplers(1, &id); }
};
struct FramebufferTraits {
  static constexpr ObjectKind kind = ObjectKind::Framebuffer;
  static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct QueryTraits {
  static constexpr ObjectKind kind = ObjectKind::Query;
  static void destroy(GLuint id) { glDeleteQueries(1, &id); }
};
struct VertexArrayTraits {
  static constexpr ObjectKind kind = ObjectKind::VertexArray;
  static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};

struct SamplerDesc {
  GLenum minFilter = GL_LINEAR;
  GLenum magFilter = GL_LINEAR;
  GLenum wrap = GL_CLAMP_TO_EDGE;
  GLenum compareMode = GL_NONE; // GL_COMPARE_REF_TO_TEXTURE for shadow samplers
  GLenum compareFunc = GL_LEQUAL;
  float anisotropy = 1.0f; // applied only where anisotropic filtering is supported
};

class Sampler : public UniqueName<SamplerTraits> {
public:
  Sampler() = default;
  Sampler(const SamplerDesc& desc, std::string_view label);
};

class Framebuffer : public UniqueName<FramebufferTraits> {
public:
  Framebuffer() = default;
  explicit Framebuffer(std::string_view label);
  void attachColor(int index, GLuint texture, int level = 0);
  void attachColorLayer(int index, GLuint texture, int level, int layer);
  void attachDepth(GLuint texture, int level = 0);
  void attachDepthLayer(GLuint texture, int level, int layer);
  void setDrawBuffers(std::initializer_list<GLenum> buffers);
  bool complete() const;
};

class Query : public UniqueName<QueryTraits> {
public:
  Query() = default;
  Query(GLenum target, std::string_view label);
  GLenum target() const { return target_; }
  bool available() const;
  std::uint64_t result() const; // blocks if not available: check available() first

private:
  GLenum target_ = GL_TIME_ELAPSED;
};

class VertexArray : public UniqueName<VertexArrayTraits> {
public:
  VertexArray() = default;
  explicit VertexArray(std::string_view label);
};

// Fence: a GLsync, not a GLuint name, so it has its own small owner.
class Fence {
public:
  Fence() = default;
  ~Fence() { reset(); }
  Fence(Fence&& o) noexcept : sync_(std::exchange(o.sync_, nullptr)) {}
  Fence& operator=(Fence&& o) noexcept {
    if (this != &o) {
      reset();
      sync_ = std::exchange(o.sync_, nullptr);
    }
    return *this;
  }
  Fence(const Fence&) = delete;
  Fence& operator=(const Fence&) = delete;
  static Fence insert();
  bool signaled() const;
  bool wait(std::uint64_t timeoutNs) const; // client wait with flush; true when signalled
  explicit operator bool() const { return sync_ != nullptr; }
  void reset();

private:
  GLsync sync_ = nullptr;
};

} // namespace terranaut::gl
