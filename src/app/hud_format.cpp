// HUD text formatting and the controls table (see hud_format.h).
#include "app/hud_format.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace terranaut::app {

namespace {

constexpr std::array kControls{
    HudControl{"Move", "W A S D"},
    HudControl{"Run", "hold Shift"},
    HudControl{"Jump", "Space"},
    HudControl{"Look", "mouse (click captures, Esc frees)"},
    HudControl{"Add terrain", "left mouse"},
    HudControl{"Carve terrain", "right mouse"},
    HudControl{"Brush kind", "1-4: sculpt smooth flatten stamp"},
    HudControl{"Brush size", "[ / ]"},
    HudControl{"Undo / redo, save / load", "Ctrl+Z / Ctrl+Y, F5 / F9"},
    HudControl{"Camera zoom", "mouse wheel"},
    HudControl{"Toggle auto-exposure", "E"},
    HudControl{"Regenerate planet", "R"},
    HudControl{"Help", "F1"},
};

template <class... Args> std::string format(const char* fmt, Args... args) {
  char buf[128];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

// Non-finite inputs print as "--" rather than "nan"/"inf", which would read as a HUD bug.
bool printable(double v) {
  return std::isfinite(v);
}

} // namespace

std::span<const HudControl> hudControls() {
  return kControls;
}

std::string formatFps(float fps, float frameMs) {
  if (!printable(fps) || !printable(frameMs))
    return "fps --";
  return format("fps %.1f  (%.2f ms)", fps, frameMs);
}

std::string formatBrush(float radius, bool carve) {
  return (printable(radius) ? format("brush %.2f", radius) : std::string("brush --")) +
         (carve ? "  carve" : "  add");
}

std::string formatBrushKind(float radius, const std::string& kind, bool carve) {
  if (kind.empty() || kind == "sculpt")
    return formatBrush(radius, carve);
  return (printable(radius) ? format("brush %.2f", radius) : std::string("brush --")) + "  " + kind;
}

std::string formatUndo(std::size_t undoDepth, std::size_t redoDepth) {
  return format("undo %zu  redo %zu", undoDepth, redoDepth);
}

std::string formatExposure(bool autoMode, float value) {
  if (autoMode)
    return "exp: AUTO";
  if (!printable(value))
    return "exp: --";
  // Two decimals with trailing zeros dropped (keeping one), so 1.5 reads "1.5" and 1.25 "1.25".
  std::string s = format("%.2f", value);
  while (s.size() > 1 && s.back() == '0' && s[s.size() - 2] != '.')
    s.pop_back();
  return "exp: " + s;
}

std::string formatLatLon(double latDeg, double lonDeg) {
  if (!printable(latDeg) || !printable(lonDeg))
    return "lat --  lon --";
  // Normalise the longitude into (-180, 180] so a controller that accumulates angles still reads well.
  double lon = std::remainder(lonDeg, 360.0);
  if (lon <= -180.0)
    lon += 360.0;
  const double lat = std::clamp(latDeg, -90.0, 90.0);
  return format("lat %.2f %c  lon %.2f %c", std::fabs(lat), lat < 0.0 ? 'S' : 'N', std::fabs(lon),
                lon < 0.0 ? 'W' : 'E');
}

std::string formatTriangles(std::uint64_t count) {
  std::string digits = std::to_string(count);
  std::string out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0)
      out += ',';
    out += digits[i];
  }
  return "tris " + out;
}

std::string formatPercent(float fraction) {
  const float f = printable(fraction) ? std::clamp(fraction, 0.0f, 1.0f) : 0.0f;
  return format("%d%%", static_cast<int>(std::lround(f * 100.0f)));
}

} // namespace terranaut::app
