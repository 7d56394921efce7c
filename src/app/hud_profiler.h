// The F3 profiler overlay: per-pass median ms as horizontal bars sorted by cost, the frame total
// against 16.7 ms (60 Hz) and 33.3 ms (30 Hz) lines, CPU frame time, and the last march and IBL bake
// costs; plus the REC / message line of the session tools. buildProfiler reads the render graph's
// PassStatsTable; drawProfiler is the ImGui part.
#pragma once

#include "app/hud_data.h"
#include "render_graph/pass_stats.h"

#include "imgui.h"

namespace terranaut::app {

// Passes that run only on some frames (march on edit frames, bake past the sun gate) are left out of
// the bars and shown as their last cost instead.
HudProfiler buildProfiler(const render_graph::PassStatsTable& stats, std::string timing, double cpuFrameMs,
                          double overlayMs);

namespace hud_detail {
void drawProfiler(const HudProfiler& p, ImVec2 displaySize);
// The session line beside it: "REC" while recording (F6, --record) and the app's last message.
void drawSessionStatus(bool recording, const std::string& message, ImVec2 displaySize);
} // namespace hud_detail

} // namespace terranaut::app
