// BindGuard: a debug check on every GL entry point that binds or attaches a texture or buffer by name
// (texture/image units, indexed and plain buffer targets, vertex/element buffers, framebuffer
// attachments), and on the calls that name one directly without binding it (texture and buffer clears,
// copies, uploads and read-backs). While a ScopedBindGuard is alive, glad's function pointers for those calls
// go through a wrapper that asks the guard about each non-zero name before forwarding; raw calls and
// ScopedBindings (gl/bindings.h) are caught alike. The render graph installs one per pass
// (render_graph/bind_check.h) so a pass binds only the graph resources it declared.
#pragma once
#include "gl/gl.h"

#include <string_view>

namespace terranaut::gl {

enum class BoundKind : unsigned char { Texture, Buffer };

class BindGuard {
public:
  virtual ~BindGuard() = default;
  // Called before the real GL call with a non-zero name; may throw to fail the caller.
  virtual void check(BoundKind kind, GLuint name, std::string_view call) = 0;
};

// Routes the bind entry points through `guard` until destroyed; nests (the innermost guard decides,
// the previous one is back at scope end; the real pointers are back when the outermost ends).
class ScopedBindGuard {
public:
  explicit ScopedBindGuard(BindGuard& guard);
  ~ScopedBindGuard();
  ScopedBindGuard(const ScopedBindGuard&) = delete;
  ScopedBindGuard& operator=(const ScopedBindGuard&) = delete;

private:
  BindGuard* previous_;
};

} // namespace terranaut::gl
