// Program: move-only owner of a linked GL program, built from glsl/ files through ShaderLoader.
// Compile/link failures throw ShaderError with the driver log remapped to file:line.
// Start-up helpers: a ProgramCache (gl/program_cache.h) set active supplies and stores binaries, and
// inside a ProgramBatch the status checks wait until the batch finishes (or the program is first
// used), so a driver with GL_KHR/ARB_parallel_shader_compile compiles every program in parallel.
#pragma once
#include "gl/gl.h"
#include "gl/shader_loader.h"

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace terranaut::gl {

struct ShaderStage {
  GLenum type;      // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_COMPUTE_SHADER, ...
  std::string path; // relative to the shader root, e.g. "planet/march.comp.glsl"
};

struct PendingLink; // a compile + link whose status was not checked yet (program.cpp)

class Program {
public:
  Program() = default;
  Program(const ShaderLoader& loader, const std::vector<ShaderStage>& stages,
          const std::vector<std::string>& defines, std::string_view label);
  static Program compute(const ShaderLoader& loader, const std::string& path,
                         const std::vector<std::string>& defines = {}) {
    return Program(loader, {{GL_COMPUTE_SHADER, path}}, defines, path);
  }
  static Program graphics(const ShaderLoader& loader, const std::string& vs, const std::string& fs,
                          const std::vector<std::string>& defines = {}) {
    return Program(loader, {{GL_VERTEX_SHADER, vs}, {GL_FRAGMENT_SHADER, fs}}, defines, vs + "+" + fs);
  }
  ~Program();
  Program(Program&& o) noexcept
      : id_(std::exchange(o.id_, 0)), local_(o.local_), pending_(std::move(o.pending_)),
        locations_(std::move(o.locations_)) {}
  Program& operator=(Program&& o) noexcept;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  // Every accessor first finishes a pending link (throws ShaderError if it failed).
  GLuint id() const {
    if (pending_)
      resolve();
    return id_;
  }
  explicit operator bool() const { return id_ != 0; }
  void use() const { glUseProgram(id()); }
  // A uniform's location, queried from the driver once per program and name (the first call), then
  // served from a small table: per-frame call sites pay a string compare, not a GL round trip.
  GLint uniform(const char* name) const;
  // Dispatch helper: ceil-divides the global size by the program's local size (read once at link).
  void dispatchCovering(int x, int y = 1, int z = 1) const;

private:
  void resolve() const;
  GLuint id_ = 0;
  mutable std::array<GLint, 3> local_{1, 1, 1}; // compute work-group size; 1s for graphics programs
  mutable std::shared_ptr<PendingLink> pending_;
  mutable std::vector<std::pair<std::string, GLint>> locations_; // uniform() cache, -1 included
};

// While one is alive (one at a time, on the context's thread), new Programs defer their status
// checks when the driver compiles in parallel. finish() checks every deferred program and throws the
// first ShaderError; the destructor finishes too but swallows errors (the programs throw on use).
class ProgramBatch {
public:
  ProgramBatch();
  ~ProgramBatch();
  ProgramBatch(const ProgramBatch&) = delete;
  ProgramBatch& operator=(const ProgramBatch&) = delete;
  void finish();
  bool parallel() const { return parallel_; } // the driver has GL_KHR/ARB_parallel_shader_compile
  int deferred() const { return deferred_; }  // programs created inside the batch with deferred checks
private:
  bool parallel_ = false;
  int deferred_ = 0;
  friend class Program;
};

// Process-wide start-up accounting: programs built and the wall time spent inside Program
// constructors and deferred status checks (compile + link + cache).
struct ProgramBuildStats {
  int programs = 0;
  double ms = 0.0;
};
const ProgramBuildStats& programBuildStats();

} // namespace terranaut::gl
