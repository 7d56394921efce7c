// Program implementation: compile each stage, attach, link, report remapped logs.
#include "gl/program.h"

#include "gl/object_label.h"

namespace terranaut::gl {
namespace {
std::string shaderLog(GLuint s) {
  GLint len = 0;
  glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
  std::string log(static_cast<size_t>(len > 1 ? len : 1), '\0');
  glGetShaderInfoLog(s, len, nullptr, log.data());
  return log.c_str();
}
} // namespace

Program::Program(const ShaderLoader& loader, const std::vector<ShaderStage>& stages,
                 const std::vector<std::string>& defines, std::string_view label) {
  std::vector<GLuint> shaders;
  auto cleanup = [&] {
    for (GLuint s : shaders) glDeleteShader(s);
  };
  std::string allFiles;
  for (const auto& st : stages) {
    ShaderSource src = loader.load(st.path, defines);
    GLuint s = glCreateShader(st.type);
    shaders.push_back(s);
    const char* text = src.text.c_str();
    glShaderSource(s, 1, &text, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      std::string log = remapShaderLog(shaderLog(s), src.files);
      cleanup();
      throw ShaderError("shader compile failed: " + st.path + "\n" + log);
    }
    allFiles += (allFiles.empty() ? "" : ", ") + st.path;
  }
  id_ = glCreateProgram();
  detail::countCreate();
  for (GLuint s : shaders) glAttachShader(id_, s);
  glLinkProgram(id_);
  for (GLuint s : shaders) glDetachShader(id_, s);
  cleanup();
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(id_, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<size_t>(len > 1 ? len : 1), '\0');
    glGetProgramInfoLog(id_, len, nullptr, log.data());
    glDeleteProgram(std::exchange(id_, 0));
    detail::countDestroy();
    throw ShaderError("program link failed (" + allFiles + "):\n" + std::string(log.c_str()));
  }
  labelObject(GL_PROGRAM, id_, label);
  for (const auto& st : stages)
    if (st.type == GL_COMPUTE_SHADER) glGetProgramiv(id_, GL_COMPUTE_WORK_GROUP_SIZE, local_.data());
}

Program::~Program() {
  if (id_) {
    // A program deleted while current stays current until unbound, and its name is then gone:
    // anyone who saved GL_CURRENT_PROGRAM meanwhile (ImGui's state backup in the HUD) re-binds a dead
    // name (GL_INVALID_VALUE). Unbinding first means no deleted program is ever current.
    GLint current = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &current);
    if (static_cast<GLuint>(current) == id_) glUseProgram(0);
    glDeleteProgram(id_);
    detail::countDestroy();
  }
}

Program& Program::operator=(Program&& o) noexcept {
  if (this != &o) {
    this->~Program();
    id_ = std::exchange(o.id_, 0);
    local_ = o.local_;
  }
  return *this;
}

void Program::dispatchCovering(int x, int y, int z) const {
  auto div = [](int a, int b) { return static_cast<GLuint>((a + b - 1) / b); };
  glDispatchCompute(div(x, local_[0]), div(y, local_[1]), div(z, local_[2]));
}

} // namespace terranaut::gl
