// UniqueName<Traits>: the one RAII idiom every GL name owner in src/gl/ uses (Buffer, Texture,
// Program, Sampler, Framebuffer, Query, VertexArray). Traits supply destroy(id) and the counter kind
// (gl/object_label.h). Move-construct takes the name; move-assign releases the old name first and is
// self-move safe; a moved-from owner holds 0.
#pragma once
#include "gl/gl.h"
#include "gl/object_label.h"

#include <utility>

namespace terranaut::gl {

template <class Traits> class UniqueName {
public:
  UniqueName() = default;
  ~UniqueName() { reset(); }
  UniqueName(UniqueName&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  UniqueName& operator=(UniqueName&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  UniqueName(const UniqueName&) = delete;
  UniqueName& operator=(const UniqueName&) = delete;
  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }

protected:
  // Takes ownership of a freshly created name (counted once); a name held before is released.
  void adopt(GLuint id) {
    reset();
    id_ = id;
    if (id_)
      detail::countCreate(Traits::kind);
  }
  void reset() {
    if (id_) {
      Traits::destroy(id_);
      detail::countDestroy(Traits::kind);
      id_ = 0;
    }
  }
  GLuint id_ = 0;
};

} // namespace terranaut::gl
