// Program implementation: load every stage, try the binary cache, else compile, attach and link;
// check the statuses now or, inside a ProgramBatch on a parallel-compiling driver, later.
#include "gl/program.h"

#include "gl/object_label.h"
#include "gl/program_cache.h"

#include <chrono>
#include <cstring>

namespace terranaut::gl {

struct PendingLink {
  GLuint program = 0; // owned by the Program; the batch only holds a weak_ptr to this
  std::vector<GLuint> shaders;
  std::vector<ShaderSource> sources;
  std::vector<std::string> paths;
  std::string key; // cache key, empty when no cache is active
  bool compute = false;
  bool done = false;
  std::string error; // set when the check failed (thrown again on every later use)
  std::array<GLint, 3> local{1, 1, 1};
};

namespace {

ProgramBatch* g_batch = nullptr;
std::vector<std::weak_ptr<PendingLink>> g_pending; // links deferred by the active batch
ProgramBuildStats g_stats;

struct ScopedBuildTimer {
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  ~ScopedBuildTimer() {
    g_stats.ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
};

std::string shaderLog(GLuint s) {
  GLint len = 0;
  glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
  std::string log(static_cast<size_t>(len > 1 ? len : 1), '\0');
  glGetShaderInfoLog(s, len, nullptr, log.data());
  return log.c_str();
}

bool hasParallelCompile() {
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i) {
    const auto* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (e && (std::strcmp(e, "GL_KHR_parallel_shader_compile") == 0 ||
              std::strcmp(e, "GL_ARB_parallel_shader_compile") == 0))
      return true;
  }
  return false;
}

// The blocking half: statuses, logs, the cache store and the work-group size. Sets link.error and
// throws on failure; the shaders are deleted either way.
void finishLink(PendingLink& link) {
  ScopedBuildTimer timer;
  const GLuint program = link.program;
  link.done = true;
  auto cleanup = [&] {
    for (GLuint s : link.shaders) {
      glDetachShader(program, s);
      glDeleteShader(s);
      detail::countDestroy(ObjectKind::Shader);
    }
    link.shaders.clear();
  };
  for (std::size_t i = 0; i < link.shaders.size(); ++i) {
    GLint ok = 0;
    glGetShaderiv(link.shaders[i], GL_COMPILE_STATUS, &ok);
    if (!ok) {
      link.error = "shader compile failed: " + link.paths[i] + "\n" +
                   remapShaderLog(shaderLog(link.shaders[i]), link.sources[i].files);
      cleanup();
      throw ShaderError(link.error);
    }
  }
  cleanup();
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<size_t>(len > 1 ? len : 1), '\0');
    glGetProgramInfoLog(program, len, nullptr, log.data());
    std::string files;
    for (const auto& p : link.paths)
      files += (files.empty() ? "" : ", ") + p;
    link.error = "program link failed (" + files + "):\n" + std::string(log.c_str());
    throw ShaderError(link.error);
  }
  if (ProgramCache* cache = activeProgramCache(); cache && !link.key.empty())
    cache->store(link.key, program);
  if (link.compute)
    glGetProgramiv(program, GL_COMPUTE_WORK_GROUP_SIZE, link.local.data());
  link.sources.clear();
}

} // namespace

Program::Program(const ShaderLoader& loader, const std::vector<ShaderStage>& stages,
                 const std::vector<std::string>& defines, std::string_view label) {
  ScopedBuildTimer timer;
  ++g_stats.programs;
  auto link = std::make_shared<PendingLink>();
  std::vector<std::pair<GLenum, std::string>> keyed;
  for (const auto& st : stages) {
    link->sources.push_back(loader.load(st.path, defines));
    link->paths.push_back(st.path);
    link->compute = link->compute || st.type == GL_COMPUTE_SHADER;
    keyed.emplace_back(st.type, link->sources.back().text);
  }
  ProgramCache* cache = activeProgramCache();
  if (cache && cache->enabled())
    link->key = ProgramCache::key(keyed);

  id_ = glCreateProgram();
  detail::countCreate(ObjectKind::Program);
  labelObject(GL_PROGRAM, id_, label);
  if (!link->key.empty()) {
    if (cache->load(link->key, id_)) {
      if (link->compute)
        glGetProgramiv(id_, GL_COMPUTE_WORK_GROUP_SIZE, local_.data());
      return;
    }
    // A refused binary leaves the program unlinked; a fresh name links from source cleanly.
    glDeleteProgram(id_);
    id_ = glCreateProgram();
    labelObject(GL_PROGRAM, id_, label);
    glProgramParameteri(id_, GL_PROGRAM_BINARY_RETRIEVABLE_HINT, GL_TRUE);
  }
  for (std::size_t i = 0; i < stages.size(); ++i) {
    GLuint s = glCreateShader(stages[i].type);
    detail::countCreate(ObjectKind::Shader);
    link->shaders.push_back(s);
    const char* text = link->sources[i].text.c_str();
    glShaderSource(s, 1, &text, nullptr);
    glCompileShader(s);
    glAttachShader(id_, s);
  }
  // Linking with a failed stage only sets the link status: the compile log is reported first.
  glLinkProgram(id_);
  link->program = id_;
  if (g_batch && g_batch->parallel_) {
    ++g_batch->deferred_;
    g_pending.push_back(link);
    pending_ = std::move(link);
    return;
  }
  try {
    finishLink(*link);
  } catch (...) {
    glDeleteProgram(std::exchange(id_, 0));
    detail::countDestroy(ObjectKind::Program);
    throw;
  }
  local_ = link->local;
}

void Program::resolve() const {
  PendingLink& link = *pending_;
  if (!link.done)
    finishLink(link); // throws on failure
  if (!link.error.empty())
    throw ShaderError(link.error);
  local_ = link.local;
  pending_.reset();
}

Program::~Program() {
  if (id_) {
    // A program deleted while current stays current until unbound, and its name is then gone:
    // anyone who saved GL_CURRENT_PROGRAM meanwhile (ImGui's state backup in the HUD) re-binds a dead
    // name (GL_INVALID_VALUE). Unbinding first means no deleted program is ever current.
    GLint current = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &current);
    if (static_cast<GLuint>(current) == id_)
      glUseProgram(0);
    glDeleteProgram(id_);
    detail::countDestroy(ObjectKind::Program);
  }
  if (pending_)
    for (GLuint s : pending_->shaders) {
      glDeleteShader(s);
      detail::countDestroy(ObjectKind::Shader);
    }
}

Program& Program::operator=(Program&& o) noexcept {
  if (this != &o) {
    Program old(std::move(*this)); // releases what this held at scope end (members stay alive)
    locations_.clear();
    id_ = std::exchange(o.id_, 0);
    local_ = o.local_;
    pending_ = std::move(o.pending_);
    locations_ = std::move(o.locations_);
  }
  return *this;
}

GLint Program::uniform(const char* name) const {
  for (const auto& [n, loc] : locations_)
    if (n == name)
      return loc;
  const GLint loc = glGetUniformLocation(id(), name);
  locations_.emplace_back(name, loc);
  return loc;
}

void Program::dispatchCovering(int x, int y, int z) const {
  if (pending_)
    resolve();
  auto div = [](int a, int b) { return static_cast<GLuint>((a + b - 1) / b); };
  glDispatchCompute(div(x, local_[0]), div(y, local_[1]), div(z, local_[2]));
}

ProgramBatch::ProgramBatch() : parallel_(hasParallelCompile()) {
  g_batch = this;
  g_pending.clear();
}

ProgramBatch::~ProgramBatch() {
  try {
    finish();
  } catch (const ShaderError&) {
    // the failed program throws again when it is used
  }
  g_batch = nullptr;
}

void ProgramBatch::finish() {
  auto pending = std::move(g_pending);
  g_pending.clear();
  for (auto& weak : pending) {
    auto link = weak.lock();
    if (link && !link->done)
      finishLink(*link); // throws the first failure
  }
}

const ProgramBuildStats& programBuildStats() {
  return g_stats;
}

} // namespace terranaut::gl
