// Engine-free text for the HUD: every number the panel prints and the controls list the F1 overlay
// shows, kept here so tests can check the wording without a GL context.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace terranaut::app {

struct HudControl {
  std::string_view action;
  std::string_view keys;
};

// Every row of the spec's "Controls" table plus Help, in the order the overlay lists them.
std::span<const HudControl> hudControls();

std::string formatFps(float fps, float frameMs);   // "fps 60.0  (16.67 ms)"
std::string formatBrush(float radius, bool carve); // "brush 2.50  carve"
std::string formatBrushKind(float radius, const std::string& kind,
                            bool carve); // sculpt: formatBrush; "brush 2.50  smooth"
std::string formatUndo(std::size_t undoDepth, std::size_t redoDepth); // "undo 3  redo 1"
std::string formatExposure(bool autoMode, float value);               // "exp: AUTO" or "exp: 1.5"
std::string formatLatLon(double latDeg, double lonDeg);               // "lat 12.34 N  lon 45.67 W"
std::string formatTriangles(std::uint64_t count);                     // "tris 1,234,567"
std::string formatPercent(float fraction);                            // "40%" (clamped to 0..100)

} // namespace terranaut::app
