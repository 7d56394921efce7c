// HUD: text formatting, and headless renders over a cleared texture (crosshair, panel, help, splash),
// golden images, determinism, GL-state hygiene and ImGui context lifetime.
#include "app/hud.h"
#include "app/hud_draw.h"
#include "app/hud_format.h"
#include "common/gl_test_context.h"
#include "common/golden.h"
#include "gl/debug_output.h"
#include "gl/readback.h"
#include "gl/texture.h"

#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <string>

using namespace terranaut;
using app::HudData;
using app::Image;

namespace {

constexpr int kW = 480, kH = 270;
using Rgba = std::array<std::uint8_t, 4>;
constexpr Rgba kBg{40, 70, 110, 255};
constexpr Rgba kBg2{200, 180, 40, 255};

Rgba at(const Image& img, int x, int y) {
  const std::uint8_t* p = img.pixel(x, y);
  return {p[0], p[1], p[2], p[3]};
}

// Count of pixels in [x0,x1) x [y0,y1) that differ from `c`.
int differing(const Image& img, int x0, int y0, int x1, int y1, Rgba c) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      n += at(img, x, y) != c;
  return n;
}

HudData fixedData() {
  HudData d;
  d.fps = 59.94f;
  d.frameMs = 16.68f;
  d.brushRadius = 2.5f;
  d.brushCarve = false;
  d.exposureAuto = false;
  d.exposureValue = 1.5f;
  d.latitudeDeg = 12.345;
  d.longitudeDeg = -45.678;
  d.triangleCount = 1234567;
  d.renderer = "test renderer | GL 4.6";
  d.passTimings = {{"gbuffer", 1.25, 0.10}, {"lighting", 0.75, 0.05}, {"composite", 0.20, 0.02}};
  d.passTimingsOpen = true;
  return d;
}

Image renderHud(app::Hud& hud, const HudData& d, Rgba bg = kBg, int w = kW, int h = kH) {
  gl::Texture target({GL_TEXTURE_2D, GL_RGBA8, w, h}, "test.hud.target");
  glClearTexImage(target.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, bg.data());
  hud.render(d, target.id(), {w, h});
  Image img(w, h);
  img.rgba = gl::readTextureRgba8TopFirst(target.id(), w, h);
  return img;
}

Image renderOnce(const HudData& d, Rgba bg = kBg) {
  app::Hud hud(nullptr);
  return renderHud(hud, d, bg);
}

} // namespace

TEST(HudFormat, ExposureReadsAutoOrValue) {
  EXPECT_EQ(app::formatExposure(true, 1.5f), "exp: AUTO");
  EXPECT_EQ(app::formatExposure(false, 1.5f), "exp: 1.5");
  EXPECT_EQ(app::formatExposure(false, 2.0f), "exp: 2.0");
  EXPECT_EQ(app::formatExposure(false, 1.25f), "exp: 1.25");
  EXPECT_EQ(app::formatExposure(false, 0.3f), "exp: 0.3");
  EXPECT_EQ(app::formatExposure(false, 12.0f), "exp: 12.0");
}

TEST(HudFormat, NumbersAndHemispheres) {
  EXPECT_EQ(app::formatLatLon(12.345, -45.678), "lat 12.35 N  lon 45.68 W");
  EXPECT_EQ(app::formatLatLon(-80.0, 190.0), "lat 80.00 S  lon 170.00 W");
  EXPECT_EQ(app::formatLatLon(0.0, 540.0), "lat 0.00 N  lon 180.00 E");
  EXPECT_EQ(app::formatTriangles(0), "tris 0");
  EXPECT_EQ(app::formatTriangles(999), "tris 999");
  EXPECT_EQ(app::formatTriangles(1234567), "tris 1,234,567");
  EXPECT_EQ(app::formatPercent(0.4f), "40%");
  EXPECT_EQ(app::formatPercent(1.7f), "100%");
  EXPECT_EQ(app::formatBrush(2.5f, true), "brush 2.50  carve");
  EXPECT_EQ(app::formatBrush(2.5f, false), "brush 2.50  add");
  EXPECT_EQ(app::formatBrushKind(2.5f, "sculpt", true), "brush 2.50  carve");
  EXPECT_EQ(app::formatBrushKind(3.0f, "stamp cylinder", false), "brush 3.00  stamp cylinder");
  EXPECT_EQ(app::formatUndo(3, 1), "undo 3  redo 1");
  EXPECT_EQ(app::formatFps(60.0f, 16.666f), "fps 60.0  (16.67 ms)");
}

TEST(HudFormat, HelpListsEverySpecControl) {
  // The spec's "Controls" table, plus F1 for the overlay itself.
  const std::array<std::pair<std::string, std::string>, 13> expected{
      {{"Move", "W A S D"},
       {"Run", "hold Shift"},
       {"Jump", "Space"},
       {"Look", "mouse"},
       {"Add terrain", "left mouse"},
       {"Carve terrain", "right mouse"},
       {"Brush kind", "1-4"},
       {"Brush size", "[ / ]"},
       {"Undo / redo, save / load", "Ctrl+Z / Ctrl+Y, F5 / F9"},
       {"Camera zoom", "mouse wheel"},
       {"Toggle auto-exposure", "E"},
       {"Regenerate planet", "R"},
       {"Help", "F1"}}};
  const auto controls = app::hudControls();
  ASSERT_EQ(controls.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(controls[i].action, expected[i].first);
    EXPECT_EQ(std::string(controls[i].keys).rfind(expected[i].second, 0), 0u) << controls[i].keys;
  }
  EXPECT_NE(std::string(app::hudControls()[3].keys).find("Esc"), std::string::npos);
}

TEST(HudRender, CrosshairMarksTheExactCentre) {
  REQUIRE_GL();
  const Image img = renderOnce(fixedData());
  const int cx = kW / 2, cy = kH / 2, a = app::hud_detail::kCrosshairArm;
  EXPECT_EQ(at(img, cx, cy), (Rgba{255, 255, 255, 255}));
  EXPECT_EQ(at(img, cx + a, cy), (Rgba{255, 255, 255, 255}));
  EXPECT_EQ(at(img, cx, cy - a), (Rgba{255, 255, 255, 255}));
  // Dark outline right beside the white core, then untouched background past it.
  const Rgba outline = at(img, cx + 1, cy + 1);
  EXPECT_EQ(at(img, cx + a + 1, cy), outline);
  EXPECT_EQ(at(img, cx - 1, cy - a), outline);
  EXPECT_LT(outline[0] + outline[1] + outline[2], 40); // opaque dark: high contrast on any backdrop
  EXPECT_EQ(at(img, cx + a + 2, cy), kBg);
  EXPECT_EQ(at(img, cx + 3, cy + 3), kBg);
  EXPECT_NO_GL_ERRORS();
}

TEST(HudRender, InfoPanelIsSemiTransparentTopLeft) {
  REQUIRE_GL();
  const Image a = renderOnce(fixedData(), kBg);
  const Image b = renderOnce(fixedData(), kBg2);
  // A panel with six text lines covers the top-left corner, past the margin.
  EXPECT_EQ(at(a, 2, 2), kBg);
  EXPECT_GT(differing(a, 8, 8, 120, 80, kBg), 112 * 72 * 9 / 10);
  // Where no glyph is drawn the panel is a blend: different over different backgrounds, and darker.
  const Rgba pa = at(a, 10, 10), pb = at(b, 10, 10);
  EXPECT_NE(pa, pb);
  EXPECT_LT(pb[0], kBg2[0]);
  EXPECT_NO_GL_ERRORS();
}

TEST(HudRender, HelpOverlayReplacesTheHint) {
  REQUIRE_GL();
  // Large enough that the centred overlay leaves the bottom-left corner free.
  constexpr int w = 960, h = 540;
  app::Hud hud(nullptr);
  HudData d = fixedData();
  const Image hidden = renderHud(hud, d, kBg, w, h);
  d.showHelp = true;
  const Image shown = renderHud(hud, d, kBg, w, h);
  // "F1: help" sits bottom-left only while the overlay is hidden.
  const int hintY0 = h - 8 - 14, hintY1 = h - 6;
  EXPECT_GT(differing(hidden, 8, hintY0, 70, hintY1, kBg), 40);
  EXPECT_EQ(differing(shown, 0, hintY0, 70, h, kBg), 0);
  // The overlay covers the middle of the screen; the crosshair is left out while it is up.
  EXPECT_EQ(differing(shown, w / 2 - 100, h / 2 - 80, w / 2 + 100, h / 2 + 80, kBg), 200 * 160);
  EXPECT_NE(at(shown, w / 2, h / 2), (Rgba{255, 255, 255, 255}));
  EXPECT_EQ(at(hidden, w / 2, h / 2), (Rgba{255, 255, 255, 255}));
  EXPECT_NO_GL_ERRORS();
}

TEST(HudRender, SplashCoversTheScreenAndHidesTheRest) {
  REQUIRE_GL();
  HudData d = fixedData();
  d.splash = {true, 0.4f, "Baking the sky"};
  const Image img = renderOnce(d);
  EXPECT_EQ(differing(img, 0, 0, kW, kH, kBg), kW * kH);
  // Opaque: the same over any background.
  EXPECT_EQ(renderOnce(d, kBg2).rgba, img.rgba);
  // No crosshair, no panel: centre and corner show the splash's own backdrop.
  const Rgba backdrop = at(img, 1, 1);
  EXPECT_EQ(at(img, kW / 2, kH / 2), backdrop);
  EXPECT_EQ(at(img, 10, 10), backdrop);
  // The bar is 60% of the width, centred at 60% height: filled up to 40% of it.
  const int barX0 = (kW - kW * 6 / 10) / 2, barW = kW * 6 / 10, barY = kH * 6 / 10 + 3;
  const Rgba filled = at(img, barX0 + barW / 10, barY), empty = at(img, barX0 + barW * 9 / 10, barY);
  EXPECT_NE(filled, empty);
  EXPECT_NE(filled, backdrop);
  EXPECT_EQ(at(img, barX0 + barW * 3 / 10, barY), filled);
  EXPECT_EQ(at(img, barX0 + barW * 5 / 10 + 20, barY), empty);
  EXPECT_NO_GL_ERRORS();
}

TEST(HudRender, GoldenPanel) {
  REQUIRE_GL();
  EXPECT_TRUE(terranaut::testing::matchesGolden("hud_panel", renderOnce(fixedData()), {},
                                                terranaut::testing::rendererTag()));
  EXPECT_NO_GL_ERRORS();
}

TEST(HudRender, GoldenHelp) {
  REQUIRE_GL();
  HudData d = fixedData();
  d.showHelp = true;
  EXPECT_TRUE(
      terranaut::testing::matchesGolden("hud_help", renderOnce(d), {}, terranaut::testing::rendererTag()));
  EXPECT_NO_GL_ERRORS();
}

TEST(HudRender, GoldenSplash) {
  REQUIRE_GL();
  HudData d;
  d.splash = {true, 0.4f, "Marching the planet"};
  EXPECT_TRUE(
      terranaut::testing::matchesGolden("hud_splash", renderOnce(d), {}, terranaut::testing::rendererTag()));
  EXPECT_NO_GL_ERRORS();
}

TEST(HudRender, FirstFrameMatchesSettledFrame) {
  REQUIRE_GL();
  app::Hud hud(nullptr);
  HudData d = fixedData();
  const Image first = renderHud(hud, d);
  for (int i = 0; i < 5; ++i)
    renderHud(hud, d);
  EXPECT_EQ(renderHud(hud, d).rgba, first.rgba);
  // Content changes show in the very frame they happen (no one-frame layout lag).
  d.showHelp = true;
  const Image helpNow = renderHud(hud, d);
  EXPECT_EQ(helpNow.rgba, renderOnce(d).rgba);
  EXPECT_NO_GL_ERRORS();
}

TEST(HudRender, RestoresFramebufferAndState) {
  REQUIRE_GL();
  app::Hud hud(nullptr);
  gl::Texture other({GL_TEXTURE_2D, GL_RGBA8, 8, 8}, "test.hud.other");
  gl::Framebuffer fb("test.hud.callerfb");
  fb.attachColor(0, other.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fb.id());
  glViewport(1, 2, 3, 4);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  renderHud(hud, fixedData());
  GLint draw = 0, vp[4] = {};
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
  glGetIntegerv(GL_VIEWPORT, vp);
  EXPECT_EQ(static_cast<GLuint>(draw), fb.id());
  EXPECT_EQ(vp[0], 1);
  EXPECT_EQ(vp[3], 4);
  EXPECT_FALSE(glIsEnabled(GL_BLEND));
  EXPECT_TRUE(glIsEnabled(GL_DEPTH_TEST));
  glDisable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  EXPECT_NO_GL_ERRORS();
}

TEST(HudLifetime, SecondInstanceAfterTheFirstIsDestroyed) {
  REQUIRE_GL();
  const HudData d = fixedData();
  Image first;
  {
    app::Hud hud(nullptr);
    first = renderHud(hud, d);
  }
  app::Hud again(nullptr);
  EXPECT_EQ(renderHud(again, d).rgba, first.rgba);
  // Two live instances keep separate contexts and still draw the same image.
  auto third = std::make_unique<app::Hud>(nullptr);
  EXPECT_EQ(renderHud(*third, d).rgba, first.rgba);
  third.reset();
  EXPECT_EQ(renderHud(again, d).rgba, first.rgba);
  EXPECT_NO_GL_ERRORS();
}

TEST(HudRender, ResizedTargetKeepsCrosshairCentred) {
  REQUIRE_GL();
  app::Hud hud(nullptr);
  const Image small = renderHud(hud, fixedData(), kBg, 320, 181);
  EXPECT_EQ(at(small, 160, 90), (Rgba{255, 255, 255, 255}));
  const Image big = renderHud(hud, fixedData(), kBg, 1280, 720);
  EXPECT_EQ(at(big, 640, 360), (Rgba{255, 255, 255, 255}));
  EXPECT_EQ(differing(big, 0, 0, 1280, 720, kBg) * 20 < 1280 * 720, true); // HUD stays compact
  EXPECT_NO_GL_ERRORS();
}
