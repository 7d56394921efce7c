// KHR_debug callback. The group stack is rebuilt from the driver's own PUSH/POP_GROUP messages,
// so groups pushed by anyone (render graph, ImGui backend) show up in the log.
#include "gl/debug_output.h"

#include <atomic>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

namespace terranaut::gl {
namespace {
std::atomic<int> g_errors{0};
std::atomic<int> g_warnings{0};
std::mutex g_mutex;
std::vector<std::string> g_groups;
std::string g_lastError;

std::string groupPath() {
  std::string s;
  for (const auto& g : g_groups)
    s += (s.empty() ? "" : "/") + g;
  return s.empty() ? "<none>" : s;
}

void GLAPIENTRY onMessage(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                          const GLchar* message, const void*) {
  std::string msg(message,
                  length >= 0 ? static_cast<size_t>(length) : std::char_traits<char>::length(message));
  std::lock_guard lock(g_mutex);
  if (type == GL_DEBUG_TYPE_PUSH_GROUP) {
    g_groups.push_back(msg);
    return;
  }
  if (type == GL_DEBUG_TYPE_POP_GROUP) {
    if (!g_groups.empty())
      g_groups.pop_back();
    return;
  }
  (void)source;
  if (type == GL_DEBUG_TYPE_ERROR) {
    ++g_errors;
    g_lastError = msg;
    std::fprintf(stderr, "GL error [group %s] (id %u): %s\n", groupPath().c_str(), id, msg.c_str());
  } else if (severity == GL_DEBUG_SEVERITY_HIGH || severity == GL_DEBUG_SEVERITY_MEDIUM) {
    ++g_warnings;
    if (type != GL_DEBUG_TYPE_PERFORMANCE && type != GL_DEBUG_TYPE_OTHER)
      std::fprintf(stderr, "GL warning [group %s] (id %u): %s\n", groupPath().c_str(), id, msg.c_str());
  }
}
} // namespace

bool installDebugOutput() {
  if (!glDebugMessageCallback)
    return false;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(onMessage, nullptr);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
  // Notifications are noise (buffer placement hints etc.), but keep group markers for the stack.
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0, nullptr, GL_FALSE);
  glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_PUSH_GROUP, GL_DONT_CARE, 0, nullptr, GL_TRUE);
  glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_POP_GROUP, GL_DONT_CARE, 0, nullptr, GL_TRUE);
  return true;
}

int debugErrorCount() {
  return g_errors.load();
}
int debugWarningCount() {
  return g_warnings.load();
}
void resetDebugCounts() {
  g_errors = 0;
  g_warnings = 0;
}
std::string lastDebugError() {
  std::lock_guard lock(g_mutex);
  return g_lastError;
}

ScopedDebugGroup::ScopedDebugGroup(std::string_view name) {
  if (glPushDebugGroup)
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, static_cast<GLsizei>(name.size()), name.data());
}
ScopedDebugGroup::~ScopedDebugGroup() {
  if (glPopDebugGroup)
    glPopDebugGroup();
}

} // namespace terranaut::gl
