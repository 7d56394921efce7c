// The HUD widgets: crosshair, info panel, help overlay, "F1: help" hint and the loading splash.
#include "app/hud_draw.h"

#include "app/hud_format.h"
#include "app/hud_profiler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace terranaut::app::hud_detail {

namespace {

constexpr ImGuiWindowFlags kOverlayFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                                           ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoNav |
                                           ImGuiWindowFlags_NoFocusOnAppearing;
constexpr float kMargin = 8.0f;
const ImVec4 kAddColour(0.45f, 0.95f, 0.45f, 1.0f);  // matches the green brush gizmo
const ImVec4 kCarveColour(1.0f, 0.45f, 0.40f, 1.0f); // matches the red brush gizmo
const ImVec4 kToolColour(0.55f, 0.80f, 1.00f, 1.0f); // smooth / flatten / stamp (gizmo is blue-ish too)
const ImVec4 kDimColour(0.70f, 0.72f, 0.78f, 1.0f);
const ImVec4 kTitleColour(0.95f, 0.78f, 0.45f, 1.0f);

void text(const std::string& s) {
  ImGui::TextUnformatted(s.c_str(), s.c_str() + s.size());
}
void text(const ImVec4& colour, const std::string& s) {
  ImGui::PushStyleColor(ImGuiCol_Text, colour);
  text(s);
  ImGui::PopStyleColor();
}

// Text with a 1-pixel dark shadow, for lines drawn straight over the 3D image.
void shadowedText(ImDrawList* dl, ImVec2 pos, const char* s) {
  dl->AddText(ImVec2(pos.x + 1.0f, pos.y + 1.0f), IM_COL32(0, 0, 0, 220), s);
  dl->AddText(pos, IM_COL32(235, 235, 235, 255), s);
}

void drawCrosshair(ImVec2 size) {
  // Above every window, so the info panel never hides it on a small screen (it is left out while
  // the help overlay is up instead).
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  // Integer pixel edges and unrounded rects: ImGui emits plain quads, so the plus is crisp, with no
  // anti-aliased fringe, and its core covers exactly the centre pixel.
  const float cx = std::floor(size.x * 0.5f), cy = std::floor(size.y * 0.5f);
  const float a = static_cast<float>(kCrosshairArm);
  const ImU32 dark = IM_COL32(8, 8, 12, 255), white = IM_COL32(255, 255, 255, 255);
  dl->AddRectFilled(ImVec2(cx - a - 1, cy - 1), ImVec2(cx + a + 2, cy + 2), dark);
  dl->AddRectFilled(ImVec2(cx - 1, cy - a - 1), ImVec2(cx + 2, cy + a + 2), dark);
  dl->AddRectFilled(ImVec2(cx - a, cy), ImVec2(cx + a + 1, cy + 1), white);
  dl->AddRectFilled(ImVec2(cx, cy - a), ImVec2(cx + 1, cy + a + 1), white);
}

void drawTimings(const HudData& d) {
  if (d.passTimings.empty())
    return;
  ImGui::SetNextItemOpen(d.passTimingsOpen, ImGuiCond_Once);
  if (!ImGui::CollapsingHeader("Pass timings"))
    return;
  constexpr ImGuiTableFlags kFlags = ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg;
  if (!ImGui::BeginTable("##timings", 3, kFlags))
    return;
  ImGui::TableSetupColumn("pass");
  ImGui::TableSetupColumn("gpu ms");
  ImGui::TableSetupColumn("cpu ms");
  ImGui::TableHeadersRow();
  double gpuSum = 0.0, cpuSum = 0.0;
  char buf[32];
  for (const HudPassTiming& t : d.passTimings) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    text(t.name);
    ImGui::TableNextColumn();
    std::snprintf(buf, sizeof buf, "%6.3f", t.gpuMs);
    ImGui::TextUnformatted(buf);
    ImGui::TableNextColumn();
    std::snprintf(buf, sizeof buf, "%6.3f", t.cpuMs);
    ImGui::TextUnformatted(buf);
    gpuSum += t.gpuMs;
    cpuSum += t.cpuMs;
  }
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  text(kDimColour, "total");
  ImGui::TableNextColumn();
  std::snprintf(buf, sizeof buf, "%6.3f", gpuSum);
  text(kDimColour, buf);
  ImGui::TableNextColumn();
  std::snprintf(buf, sizeof buf, "%6.3f", cpuSum);
  text(kDimColour, buf);
  ImGui::EndTable();
}

void drawInfoPanel(const HudData& d) {
  ImGui::SetNextWindowPos(ImVec2(kMargin, kMargin), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.55f);
  if (ImGui::Begin("##hud.info", nullptr, kOverlayFlags | ImGuiWindowFlags_AlwaysAutoResize)) {
    text(formatFps(d.fps, d.frameMs));
    const bool sculpt = d.brushKind.empty() || d.brushKind == "sculpt";
    text(!sculpt        ? kToolColour
         : d.brushCarve ? kCarveColour
                        : kAddColour,
         formatBrushKind(d.brushRadius, d.brushKind, d.brushCarve));
    if (d.undoDepth > 0 || d.redoDepth > 0)
      text(kDimColour, formatUndo(d.undoDepth, d.redoDepth));
    text(formatExposure(d.exposureAuto, d.exposureValue));
    text(formatLatLon(d.latitudeDeg, d.longitudeDeg));
    text(formatTriangles(d.triangleCount));
    if (!d.quality.empty())
      text("quality: " + d.quality + " (--quality)");
    if (d.grid > 0)
      text("grid " + std::to_string(d.grid) + "^3");
    if (!d.warning.empty()) {
      ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 220.0f);
      ImGui::PushStyleColor(ImGuiCol_Text, kCarveColour);
      ImGui::TextWrapped("%s", d.warning.c_str());
      ImGui::PopStyleColor();
      ImGui::PopTextWrapPos();
    }
    if (!d.renderer.empty()) {
      // Renderer strings run long (llvmpipe adds its LLVM version): wrap instead of widening the panel.
      ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 220.0f);
      ImGui::PushStyleColor(ImGuiCol_Text, kDimColour);
      ImGui::TextWrapped("%s", d.renderer.c_str());
      ImGui::PopStyleColor();
      ImGui::PopTextWrapPos();
    }
    drawTimings(d);
  }
  ImGui::End();
}

void drawHelp(const HudData& d, ImVec2 size) {
  ImGui::SetNextWindowPos(ImVec2(size.x * 0.5f, size.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  if (ImGui::Begin("##hud.help", nullptr, kOverlayFlags | ImGuiWindowFlags_AlwaysAutoResize)) {
    text(kTitleColour, "CONTROLS");
    ImGui::Separator();
    constexpr ImGuiTableFlags kFlags = ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg;
    if (ImGui::BeginTable("##hud.controls", 2, kFlags)) {
      for (const HudControl& c : hudControls()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(c.action.data(), c.action.data() + c.action.size());
        ImGui::TableNextColumn();
        ImGui::PushStyleColor(ImGuiCol_Text, kTitleColour);
        ImGui::TextUnformatted(c.keys.data(), c.keys.data() + c.keys.size());
        ImGui::PopStyleColor();
      }
      ImGui::EndTable();
    }
    if (!d.quality.empty()) {
      ImGui::Spacing();
      text(kTitleColour, "QUALITY: " + d.quality + "  (--quality low|medium|high)");
      ImGui::Separator();
      for (const std::string& line : d.qualityLines)
        text(kDimColour, line);
    }
    text(kDimColour, "F1 closes this help");
  }
  ImGui::End();
}

// Save/load confirmation: one line centred near the top, over the image.
void drawNotice(const HudData& d, ImVec2 size) {
  if (d.notice.empty())
    return;
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const ImVec2 ts = ImGui::CalcTextSize(d.notice.c_str());
  const ImVec2 pos(std::floor((size.x - ts.x) * 0.5f), std::floor(size.y * 0.12f));
  dl->AddRectFilled(ImVec2(pos.x - 6, pos.y - 3), ImVec2(pos.x + ts.x + 6, pos.y + ts.y + 3),
                    IM_COL32(0, 0, 0, 150), 3.0f);
  dl->AddText(pos, d.noticeError ? IM_COL32(255, 115, 100, 255) : IM_COL32(235, 235, 235, 255),
              d.notice.c_str());
}

void drawHint(ImVec2 size) {
  const float h = ImGui::GetFontSize();
  shadowedText(ImGui::GetBackgroundDrawList(), ImVec2(kMargin, size.y - kMargin - h), "F1: help");
}

void centredText(const char* s, float y) {
  const float w = ImGui::CalcTextSize(s).x;
  ImGui::SetCursorPos(ImVec2(std::floor((ImGui::GetWindowWidth() - w) * 0.5f), std::floor(y)));
  ImGui::TextUnformatted(s);
}

void drawSplash(const HudData& d, ImVec2 size, ImFont* titleFont) {
  ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowSize(size, ImGuiCond_Always);
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.035f, 0.04f, 0.06f, 1.0f));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  if (ImGui::Begin("##hud.splash", nullptr, kOverlayFlags | ImGuiWindowFlags_NoScrollWithMouse)) {
    if (titleFont)
      ImGui::PushFont(titleFont);
    ImGui::PushStyleColor(ImGuiCol_Text, kTitleColour);
    centredText("TERRANAUT", size.y * 0.36f - ImGui::GetFontSize() * 0.5f);
    ImGui::PopStyleColor();
    if (titleFont)
      ImGui::PopFont();
    const float barY = size.y * 0.60f;
    centredText(d.splash.label.c_str(), barY - ImGui::GetTextLineHeightWithSpacing() - 4.0f);
    const float barW = std::floor(std::min(size.x * 0.6f, 480.0f));
    ImGui::SetCursorPos(ImVec2(std::floor((size.x - barW) * 0.5f), std::floor(barY)));
    const std::string pct = formatPercent(d.splash.progress);
    const float p = std::isfinite(d.splash.progress) ? std::clamp(d.splash.progress, 0.0f, 1.0f) : 0.0f;
    ImGui::PushStyleColor(ImGuiCol_PlotHistogram, ImVec4(0.85f, 0.62f, 0.30f, 1.0f));
    ImGui::ProgressBar(p, ImVec2(barW, 0.0f), pct.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::End();
  ImGui::PopStyleVar(2);
  ImGui::PopStyleColor();
}

} // namespace

void buildFrame(const HudData& data, ImVec2 displaySize, ImFont* titleFont) {
  if (data.splash.active) {
    drawSplash(data, displaySize, titleFont);
    return;
  }
  drawInfoPanel(data);
  drawNotice(data, displaySize);
  if (data.profiler.visible)
    drawProfiler(data.profiler, displaySize);
  drawSessionStatus(data.recording, data.message, displaySize);
  if (data.showHelp) {
    drawHelp(data, displaySize);
  } else {
    drawHint(displaySize);
    drawCrosshair(displaySize);
  }
}

} // namespace terranaut::app::hud_detail
