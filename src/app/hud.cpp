// Hud: ImGui context and backend lifetime, the per-frame input mapping and the draw into the game's
// output texture through a framebuffer (see hud.h).
#include "app/hud.h"

#include "app/hud_draw.h"
#include "app/hud_input.h"
#include "gl/debug_output.h"

#include <GLFW/glfw3.h>

#include "imgui.h"
#include "imgui_impl_glfw.h"
#include "imgui_impl_opengl3.h"

#include <cfloat>
#include <stdexcept>

namespace terranaut::app {

namespace {
constexpr float kTitleFontPx = 39.0f; // 3x ProggyClean's native 13 px, so the glyphs stay sharp

// Restores the current ImGui context on scope exit: several Hud instances (or a caller's own
// context) may coexist, and ImGui's context is a global.
class ScopedContext {
public:
  explicit ScopedContext(ImGuiContext* c) : previous_(ImGui::GetCurrentContext()) {
    ImGui::SetCurrentContext(c);
  }
  ~ScopedContext() { ImGui::SetCurrentContext(previous_); }
  ScopedContext(const ScopedContext&) = delete;
  ScopedContext& operator=(const ScopedContext&) = delete;

private:
  ImGuiContext* previous_;
};
} // namespace

Hud::Hud(GLFWwindow* windowOrNull) : window_(windowOrNull), fbo_("hud.fbo") {
  IMGUI_CHECKVERSION();
  ImGuiContext* previous = ImGui::GetCurrentContext();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr; // no imgui.ini: layout comes from code only
  io.LogFilename = nullptr;
  // The game owns the cursor mode (captured / normal); the backend must never switch it.
  io.ConfigFlags |= ImGuiConfigFlags_NoMouseCursorChange;
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 4.0f;
  style.WindowBorderSize = 0.0f;

  // Embedded ProggyClean, rasterised by stb_truetype: the same atlas bytes everywhere.
  io.Fonts->AddFontDefault();
  ImFontConfig title;
  title.SizePixels = kTitleFontPx;
  titleFont_ = io.Fonts->AddFontDefault(&title);

  const bool platformOk = !window_ || ImGui_ImplGlfw_InitForOpenGL(window_, /*install_callbacks=*/false);
  if (!platformOk || !ImGui_ImplOpenGL3_Init("#version 410 core")) {
    if (platformOk && window_)
      ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(context_);
    ImGui::SetCurrentContext(previous);
    throw std::runtime_error(platformOk ? "hud: ImGui OpenGL3 backend failed to initialise"
                                        : "hud: ImGui GLFW backend failed to initialise");
  }
  fbo_.setDrawBuffers({GL_COLOR_ATTACHMENT0});
  if (window_)
    hud_input::setTargetContext(context_);
  // The caller's context (if any) is put back; render() makes ours current for its duration.
  ImGui::SetCurrentContext(previous);
}

Hud::~Hud() {
  if (window_)
    hud_input::setTargetContext(nullptr);
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(context_);
  ImGui_ImplOpenGL3_Shutdown();
  if (window_)
    ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext(context_);
  ImGui::SetCurrentContext(previous == context_ ? nullptr : previous);
}

void Hud::newFrame(glm::ivec2 size, bool pollPlatform) {
  ImGuiIO& io = ImGui::GetIO();
  ImGui_ImplOpenGL3_NewFrame();
  if (window_ && pollPlatform) {
    ImGui_ImplGlfw_NewFrame();
    // The backend reports window coordinates; the HUD is laid out in target-texture pixels.
    int ww = 0, wh = 0;
    glfwGetWindowSize(window_, &ww, &wh);
    const bool captured = glfwGetInputMode(window_, GLFW_CURSOR) == GLFW_CURSOR_DISABLED;
    if (captured || ww <= 0 || wh <= 0) {
      // A captured cursor steers the camera; it must not hover or click HUD widgets.
      io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
      for (bool& down : io.MouseDown)
        down = false;
      io.MouseWheel = io.MouseWheelH = 0.0f;
    } else if (io.MousePos.x > -FLT_MAX) {
      io.MousePos.x *= static_cast<float>(size.x) / static_cast<float>(ww);
      io.MousePos.y *= static_cast<float>(size.y) / static_cast<float>(wh);
    }
  }
  io.DisplaySize = ImVec2(static_cast<float>(size.x), static_cast<float>(size.y));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  io.DeltaTime = kDeltaTime;
  ImGui::NewFrame();
}

void Hud::render(const HudData& data, GLuint targetRgba8Texture, glm::ivec2 size) {
  if (size.x <= 0 || size.y <= 0 || targetRgba8Texture == 0)
    return;
  ScopedContext scope(context_);
  gl::ScopedDebugGroup group("hud");
  const ImVec2 display(static_cast<float>(size.x), static_cast<float>(size.y));

  // Auto-sized ImGui windows are measured one frame and shown the next (new windows are hidden on
  // their first frame). A layout pass that is never rendered makes every drawn frame reflect this
  // frame's data: the first frame already shows the panel, and a screenshot never lags its state.
  newFrame(size, /*pollPlatform=*/true);
  hud_detail::buildFrame(data, display, titleFont_);
  ImGui::EndFrame();
  newFrame(size, /*pollPlatform=*/false);
  hud_detail::buildFrame(data, display, titleFont_);
  ImGui::Render();

  fbo_.attachColor(0, targetRgba8Texture);
  if (!fbo_.complete())
    return;
  GLint previousDraw = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousDraw);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_.id());
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previousDraw));
}

} // namespace terranaut::app
