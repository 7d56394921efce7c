// F3 profiler overlay: data from pass statistics, drawn with ImGui's draw list (see hud_profiler.h).
#include "app/hud_profiler.h"

#include "render_graph/render_graph.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace terranaut::app {
namespace {
constexpr float kWidth = 330.0f;  // overlay width in pixels
constexpr float kLabelW = 172.0f; // pass-name column: 21 glyphs of 7 px plus the window padding
constexpr double k60HzMs = 1000.0 / 60.0, k30HzMs = 1000.0 / 30.0;

bool occasional(const std::string& name) {
  return name.rfind("PlanetMC.", 0) == 0 || name.rfind("DynamicSkyBake", 0) == 0;
}
} // namespace

HudProfiler buildProfiler(const render_graph::PassStatsTable& stats, std::string timing, double cpuFrameMs,
                          double overlayMs) {
  HudProfiler p;
  p.visible = true;
  p.timing = std::move(timing);
  p.cpuFrameMs = cpuFrameMs;
  p.overlayMs = overlayMs;
  for (const std::string& name : stats.names()) {
    const render_graph::PassStats s = stats.summary(name);
    if (name == render_graph::GraphRuntime::kFrameStatsName) {
      p.frameGpuMs = s.gpu.medianMs;
      p.graphCpuMs = s.cpu.medianMs;
    } else if (name.rfind("PlanetMC.", 0) == 0) {
      if (s.gpu.samples > 0)
        p.marchMs = std::max(0.0, p.marchMs) + s.gpu.lastMs;
    } else if (occasional(name)) {
      if (s.gpu.samples > 0)
        p.bakeMs = s.gpu.lastMs;
    } else if (s.gpu.samples > 0) {
      p.passes.push_back({name, s.gpu.medianMs, s.cpu.medianMs});
    }
  }
  std::stable_sort(p.passes.begin(), p.passes.end(),
                   [](const HudPassTiming& a, const HudPassTiming& b) { return a.gpuMs > b.gpuMs; });
  return p;
}

namespace hud_detail {

void drawProfiler(const HudProfiler& p, ImVec2 display) {
  constexpr ImGuiWindowFlags kFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                                      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoNav |
                                      ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoInputs |
                                      ImGuiWindowFlags_AlwaysAutoResize;
  ImGui::SetNextWindowPos(ImVec2(display.x - 8.0f, 8.0f), ImGuiCond_Always, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.65f);
  if (!ImGui::Begin("##hud.profiler", nullptr, kFlags)) {
    ImGui::End();
    return;
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, "PROFILER (F3)  %s median ms", p.timing.c_str());
  ImGui::TextUnformatted(buf);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float lineH = ImGui::GetTextLineHeightWithSpacing();
  const float barW = kWidth - kLabelW;

  // Frame total on a 0..max(40 ms, total) scale with the 60 Hz and 30 Hz budgets marked.
  const double scale = std::max(40.0, p.frameGpuMs * 1.05);
  std::snprintf(buf, sizeof buf, "frame %.2f", p.frameGpuMs);
  ImGui::TextUnformatted(buf);
  ImGui::SameLine(kLabelW);
  ImVec2 o = ImGui::GetCursorScreenPos();
  const float h = lineH - 4.0f;
  const ImU32 frameColour = p.frameGpuMs <= k60HzMs   ? IM_COL32(90, 200, 90, 255)
                            : p.frameGpuMs <= k30HzMs ? IM_COL32(230, 190, 60, 255)
                                                      : IM_COL32(230, 80, 70, 255);
  dl->AddRectFilled(o, ImVec2(o.x + barW, o.y + h), IM_COL32(40, 40, 48, 255));
  dl->AddRectFilled(o, ImVec2(o.x + barW * static_cast<float>(p.frameGpuMs / scale), o.y + h), frameColour);
  for (double line : {k60HzMs, k30HzMs}) {
    const float x = std::floor(o.x + barW * static_cast<float>(line / scale));
    dl->AddLine(ImVec2(x, o.y - 2.0f), ImVec2(x, o.y + h + 2.0f), IM_COL32(255, 255, 255, 230), 1.0f);
  }
  ImGui::Dummy(ImVec2(barW, h));
  ImGui::TextDisabled("  16.7 / 33.3 ms lines");

  // Passes, most expensive first, as many as fit on screen; one scale so lengths compare.
  const double passScale = std::max(1.0, p.passes.empty() ? 1.0 : p.passes.front().gpuMs);
  const int fit = std::max(3, static_cast<int>((display.y - 9.0f * lineH) / lineH));
  int shown = 0;
  for (const HudPassTiming& t : p.passes) {
    if (shown++ >= fit)
      break;
    std::snprintf(buf, sizeof buf, "%-15.15s%6.2f", t.name.c_str(), t.gpuMs);
    ImGui::TextUnformatted(buf);
    ImGui::SameLine(kLabelW);
    o = ImGui::GetCursorScreenPos();
    dl->AddRectFilled(
        ImVec2(o.x, o.y + 2.0f),
        ImVec2(o.x + std::max(1.0f, barW * static_cast<float>(t.gpuMs / passScale)), o.y + h - 2.0f),
        IM_COL32(110, 160, 240, 255));
    ImGui::Dummy(ImVec2(barW, h));
  }
  ImGui::Separator();
  std::snprintf(buf, sizeof buf, "cpu frame %.2f  graph cpu %.2f", p.cpuFrameMs, p.graphCpuMs);
  ImGui::TextUnformatted(buf);
  auto last = [&](const char* what, double ms) {
    if (ms < 0.0)
      std::snprintf(buf, sizeof buf, "last %s  -", what);
    else
      std::snprintf(buf, sizeof buf, "last %s %.2f", what, ms);
    ImGui::TextUnformatted(buf);
  };
  last("march", p.marchMs);
  ImGui::SameLine();
  last("bake", p.bakeMs);
  std::snprintf(buf, sizeof buf, "overlay %.2f", p.overlayMs);
  ImGui::TextUnformatted(buf);
  ImGui::End();
}

void drawSessionStatus(bool recording, const std::string& message, ImVec2 display) {
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const float h = ImGui::GetFontSize();
  if (recording) {
    const ImVec2 at(display.x - 8.0f - ImGui::CalcTextSize("REC").x, display.y - 8.0f - h);
    dl->AddCircleFilled(ImVec2(at.x - 8.0f, at.y + h * 0.5f), 4.0f, IM_COL32(235, 40, 40, 255));
    dl->AddText(at, IM_COL32(235, 60, 60, 255), "REC");
  }
  if (!message.empty()) {
    const ImVec2 size = ImGui::CalcTextSize(message.c_str());
    const ImVec2 at(std::floor((display.x - size.x) * 0.5f), display.y - 8.0f - 2.0f * h);
    dl->AddRectFilled(ImVec2(at.x - 6.0f, at.y - 3.0f), ImVec2(at.x + size.x + 6.0f, at.y + size.y + 3.0f),
                      IM_COL32(0, 0, 0, 170), 3.0f);
    dl->AddText(at, IM_COL32(240, 240, 240, 255), message.c_str());
  }
}

} // namespace hud_detail
} // namespace terranaut::app
