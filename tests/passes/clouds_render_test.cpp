// PlanetClouds on the GPU: overlay over a sky-only target, clipping by near geometry, the --noclouds
// path, determinism and wind, the fade around a camera inside the shell, sun light through the
// transmittance LUT, and goldens from the surface (a cloudy and a clear view).
#include "common/gl_test_context.h"
#include "common/golden.h"
#include "gl/debug_output.h"
#include "lighting_scene.h"
#include "passes/atmosphere.h"
#include "passes/clouds.h"
#include "passes/clouds_shell.h"
#include "passes/render_data.h"
#include "planet/world_layout.h"
#include "render_graph/gl_backend.h"
#include "sky_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace terranaut::passes {
namespace {

namespace rg = render_graph;
using testing::localFrame;
using testing::toWorld;
constexpr float kRadius = planet::kPlanetRadius;

// The game's atmosphere (world layout) with its LUTs built: the clouds are lit through it.
struct Sky {
  Sky() : atm(testing::shaderLoader()) {
    atm.setPlanet(kRadius, planet::kAtmosphereHeight, planet::kAtmosphereEarthKm);
    atm.updateLutsIfDirty();
  }
  // The sky-view LUT for the view block bound at binding 0 (what the SkyViewLut pass does).
  void bakeSkyView() {
    atm.dispatchSkyViewFromViewBlock();
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  }
  Atmosphere atm;
};

struct Scene {
  ViewUniforms view;
  glm::vec3 camPos;
};

// Camera standing on the surface looking along a local direction (x east, y up, z north).
Scene surfaceView(glm::vec3 localForward, int w, int h) {
  const glm::vec3 pos = glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f)) * (kRadius + 1.5f);
  const auto f = localFrame(pos);
  const glm::vec3 sun = toWorld(f, glm::normalize(glm::vec3(std::sin(0.6f), std::cos(0.6f), 0.3f)));
  const glm::vec3 fwd = toWorld(f, glm::normalize(localForward));
  const glm::vec3 up = std::abs(glm::dot(fwd, f.up)) > 0.99f ? f.north : f.up;
  Scene s{testing::makeView(pos, fwd, up, sun, w, h, kRadius), pos};
  s.view.towardSun.w = 3.0f; // the game's FrameInputs::sunIntensity (and the atmosphere's sun)
  s.view.sunColor = glm::vec4(1.0f, 0.96f, 0.9f, 0.0f);
  return s;
}

struct Targets {
  gl::Texture hdr, depth;
};
Targets makeTargets(int w, int h, const std::vector<float>& depth, glm::vec4 colour) {
  Targets t{gl::Texture({GL_TEXTURE_2D, GL_RGBA16F, w, h}, "test.hdr"),
            gl::Texture({GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, w, h}, "test.depth")};
  glClearTexImage(t.hdr.id(), 0, GL_RGBA, GL_FLOAT, &colour.x);
  t.depth.upload(0, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  return t;
}

// The game's order in one graph: HDR target -> (optional sky, its LUTs) -> clouds.
std::vector<float> renderFrame(PlanetClouds& clouds, Atmosphere* atm, const Scene& s, Targets& t,
                               FrameInputs in) {
  const int w = t.hdr.desc().width, h = t.hdr.desc().height;
  gl::Buffer ubo({.size = sizeof(ViewUniforms), .data = &s.view, .label = "test.view"});
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo.id());
  in.towardSun = glm::vec3(s.view.towardSun);
  rg::GlBackend backend(false);
  rg::GraphRuntime runtime(backend, {.timing = rg::TimingMode::Off});
  {
    rg::RenderGraph g(runtime);
    auto hdr = g.importTexture("hdr", t.hdr.desc(), t.hdr.id());
    auto depth = g.importTexture("depth", t.depth.desc(), t.depth.id());
    AtmosphereLutData luts;
    if (atm)
      hdr = atm->addSkyPass(g, hdr, depth, &luts);
    in.planetRadius = kRadius;
    hdr = clouds.add(g, hdr, depth, atm ? &luts : nullptr, in, {w, h});
    g.execute();
  }
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
  return testing::readRgba32f(t.hdr.id(), w, h);
}

std::vector<float> readOverlay(PlanetClouds& clouds, Sky& sky, const Scene& s, const gl::Texture& depth,
                               float time) {
  const glm::ivec2 os = clouds.overlaySize({depth.desc().width, depth.desc().height});
  gl::Buffer ubo({.size = sizeof(ViewUniforms), .data = &s.view, .label = "test.view"});
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo.id());
  sky.bakeSkyView();
  gl::Texture overlay({GL_TEXTURE_2D, GL_RGBA16F, os.x, os.y}, "test.overlay");
  clouds.updateUniforms(time, kRadius, glm::vec3(s.view.towardSun));
  clouds.dispatchMarch(overlay.id(), depth.id(), os);
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
  return testing::readRgba32f(overlay.id(), os.x, os.y);
}

glm::vec3 pixelRay(const ViewUniforms& v, int x, int y, int w, int h) {
  const glm::vec2 ndc = (glm::vec2(x, y) + 0.5f) / glm::vec2(w, h) * 2.0f - 1.0f;
  const glm::vec4 p = v.invViewProj * glm::vec4(ndc, 1.0f, 1.0f);
  return glm::normalize(glm::vec3(p) / p.w - glm::vec3(v.cameraPos));
}

TEST(Clouds, OverlayCoversTheShellAndNotTheGround) {
  REQUIRE_GL();
  Sky sky;
  PlanetClouds clouds(testing::shaderLoader(), sky.atm);
  const int w = 96, h = 54;
  const Scene s = surfaceView({0.0f, 0.15f, 1.0f}, w, h);
  const Targets t = makeTargets(w, h, std::vector<float>(w * h, 0.0f), glm::vec4(0));
  const auto px = readOverlay(clouds, sky, s, t.depth, 0.0f);
  const glm::ivec2 os = clouds.overlaySize({w, h});
  const float rIn = kRadius + clouds.settings().baseAltitude, rOut = kRadius + clouds.settings().topAltitude;
  int cloudy = 0, ground = 0;
  for (int y = 0; y < os.y; ++y)
    for (int x = 0; x < os.x; ++x) {
      const float* c = &px[(static_cast<size_t>(y) * os.x + x) * 4];
      ASSERT_GE(c[3], 0.0f);
      ASSERT_LE(c[3], 1.0f);
      for (int k = 0; k < 3; ++k)
        ASSERT_TRUE(std::isfinite(c[k]) && c[k] >= 0.0f);
      const glm::vec3 d = pixelRay(s.view, 2 * x, 2 * y, w, h);
      const float b = glm::dot(s.camPos, d),
                  disc = b * b - (glm::dot(s.camPos, s.camPos) - kRadius * kRadius);
      const bool hitsGround = disc >= 0.0f && -b - std::sqrt(disc) > 0.0f;
      if (hitsGround) {
        ++ground;
        EXPECT_EQ(c[3], 0.0f) << "cloud below the horizon at " << x << "," << y;
      } else {
        ASSERT_FALSE(shellRange(s.camPos, d, rIn, rOut).empty());
        if (c[3] > 0.05f)
          ++cloudy;
      }
    }
  EXPECT_GT(ground, 0);
  EXPECT_GT(cloudy, os.x * os.y / 20) << "no clouds in the sky half";
  EXPECT_NO_GL_ERRORS();
}

TEST(Clouds, NearGeometryHidesTheClouds) {
  REQUIRE_GL();
  Sky sky;
  PlanetClouds clouds(testing::shaderLoader(), sky.atm);
  const int w = 96, h = 54;
  const Scene s = surfaceView({0.0f, 1.0f, 0.001f}, w, h); // straight up: every pixel sees the shell
  // Left half (x < 37, odd so the wall edge falls between overlay texels): a wall 2 units away.
  const glm::vec4 clip = s.view.proj * glm::vec4(0, 0, -2.0f, 1);
  std::vector<float> depth(w * h, 0.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < 37; ++x)
      depth[y * w + x] = clip.z / clip.w;
  const glm::vec4 grey(0.25f, 0.5f, 0.75f, 1.0f);
  Targets t = makeTargets(w, h, depth, grey);
  FrameInputs in;
  const auto px = renderFrame(clouds, nullptr, s, t, in);
  int changed = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float* c = &px[(static_cast<size_t>(y) * w + x) * 4];
      const bool same = std::abs(c[0] - grey.r) < 1e-3f && std::abs(c[1] - grey.g) < 1e-3f &&
                        std::abs(c[2] - grey.b) < 1e-3f;
      if (x < 37) {
        ASSERT_TRUE(same) << "cloud drawn over the wall at " << x << "," << y;
      } else if (!same) {
        ++changed;
      }
    }
  EXPECT_GT(changed, (w - 37) * h / 10);
  EXPECT_NO_GL_ERRORS();
}

TEST(Clouds, NoCloudsLeavesTheHdrAndGraphUntouched) {
  REQUIRE_GL();
  Sky sky;
  PlanetClouds clouds(testing::shaderLoader(), sky.atm);
  const int w = 32, h = 18;
  const Scene s = surfaceView({0.0f, 1.0f, 0.001f}, w, h);
  const glm::vec4 grey(0.25f, 0.5f, 0.75f, 1.0f);
  Targets t = makeTargets(w, h, std::vector<float>(w * h, 0.0f), grey);
  FrameInputs in;
  in.clouds = false;
  const auto px = renderFrame(clouds, nullptr, s, t, in);
  for (size_t i = 0; i < px.size(); ++i)
    ASSERT_EQ(px[i], grey[i % 4]) << i;

  rg::GlBackend backend(false);
  rg::GraphRuntime runtime(backend, {.timing = rg::TimingMode::Off});
  rg::RenderGraph g(runtime);
  const auto hdr = g.importTexture("hdr", t.hdr.desc(), t.hdr.id());
  const auto depth = g.importTexture("depth", t.depth.desc(), t.depth.id());
  EXPECT_FALSE(clouds.addShadowPass(g, in).has_value());
  EXPECT_EQ(clouds.add(g, hdr, depth, nullptr, in, {w, h}), hdr);
  EXPECT_EQ(g.passCount(), 0u);
  in.clouds = true;
  EXPECT_TRUE(clouds.addShadowPass(g, in).has_value());
  EXPECT_EQ(g.passCount(), 1u);
  EXPECT_NE(clouds.add(g, hdr, depth, nullptr, in, {w, h}), hdr); // the write renamed it
  EXPECT_EQ(g.passCount(), 3u);
  EXPECT_NO_GL_ERRORS();
}

TEST(Clouds, SameFrameSameImageAndWindMovesTheClouds) {
  REQUIRE_GL();
  Sky sky;
  PlanetClouds clouds(testing::shaderLoader(), sky.atm);
  const int w = 64, h = 36;
  const Scene s = surfaceView({0.0f, 0.6f, 1.0f}, w, h);
  const Targets t = makeTargets(w, h, std::vector<float>(w * h, 0.0f), glm::vec4(0));
  const auto a = readOverlay(clouds, sky, s, t.depth, 12.0f);
  const auto b = readOverlay(clouds, sky, s, t.depth, 12.0f);
  EXPECT_EQ(a, b);
  const auto later = readOverlay(clouds, sky, s, t.depth, 42.0f);
  double diff = 0.0;
  for (size_t i = 3; i < a.size(); i += 4)
    diff += std::abs(a[i] - later[i]);
  EXPECT_GT(diff / (a.size() / 4), 0.01) << "30 s of wind should move the clouds";
  EXPECT_NO_GL_ERRORS();
}

// Wired into the Renderer as the game does (the clouds feature): after the gizmo, before composite;
// the cloud passes change the final image where the camera sees sky and leave no GL errors.
TEST(Clouds, RunsInTheRenderersFrame) {
  REQUIRE_GL();
  RendererOptions o = testing::LightingScene::makeOptions();
  o.features.sky = true; // the clouds are lit and hazed through the atmosphere
  o.features.clouds = true;
  testing::LightingScene s(testing::kSceneSize, o);
  s.inputs.camera.forward = glm::normalize(glm::vec3(0.2f, 0.5f, -1.0f)); // mostly sky
  s.inputs.clouds = false;
  const app::Image before = s.render();
  s.inputs.clouds = true;
  --s.inputs.frame; // same jitter as the cloudless frame
  const app::Image after = s.render();
  const auto order = s.renderer.lastExecutionOrder();
  const auto at = [&](const char* name) {
    return std::find(order.begin(), order.end(), name) - order.begin();
  };
  ASSERT_LT(at("Clouds.composite"), static_cast<long>(order.size()));
  EXPECT_LT(at("Clouds.shadowMap"), at("DeferredLighting"));
  EXPECT_LT(at("Exposure.adapt"), at("Clouds.march"));
  EXPECT_LT(at("Clouds.march"), at("Clouds.composite"));
  EXPECT_LT(at("Clouds.composite"), at("Composite"));
  EXPECT_NE(before.rgba, after.rgba);
  EXPECT_NO_GL_ERRORS();
}

// A camera that enters the shell (a tower, a jump from an island): clouds within the fade start are
// gone and the rest ramp in over a few units, so the screen never turns into a flat fog.
TEST(Clouds, CloudsAroundACameraInsideTheShellFadeOut) {
  REQUIRE_GL();
  Sky sky;
  PlanetClouds faded(testing::shaderLoader(), sky.atm);
  CloudSettings noFade;
  noFade.coverage = 0.8f; // dense, so the no-fade control surely meets cloud
  noFade.cameraFadeStart = -2.0f, noFade.cameraFadeEnd = -1.0f;
  CloudSettings fade = noFade;
  fade.cameraFadeStart = planet::kCloudCameraFadeStart, fade.cameraFadeEnd = planet::kCloudCameraFadeEnd;
  faded.setSettings(fade);
  PlanetClouds control(testing::shaderLoader(), sky.atm, noFade);
  const int w = 48, h = 27;
  const float mid = kRadius + 0.5f * (planet::kCloudBaseAltitude + planet::kCloudTopAltitude);
  const glm::vec3 pos = glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f)) * mid;
  const auto f = localFrame(pos);
  const glm::vec3 sun = toWorld(f, glm::normalize(glm::vec3(0.4f, 1.0f, 0.2f)));
  Scene s{testing::makeView(pos, toWorld(f, glm::normalize(glm::vec3(0.0f, 0.1f, 1.0f))), f.up, sun, w, h,
                            kRadius),
          pos};
  s.view.towardSun.w = 3.0f;
  auto meanAlpha = [&](PlanetClouds& c, float wall) {
    const glm::vec4 clip = s.view.proj * glm::vec4(0, 0, -wall, 1);
    const Targets t = makeTargets(w, h, std::vector<float>(w * h, clip.z / clip.w), glm::vec4(0));
    const auto px = readOverlay(c, sky, s, t.depth, 3.0f);
    double a = 0.0;
    for (size_t i = 3; i < px.size(); i += 4)
      a += px[i];
    return a / static_cast<double>(px.size() / 4);
  };
  const double near = meanAlpha(faded, 0.5f * planet::kCloudCameraFadeStart); // corner rays: 1.75x longer
  EXPECT_EQ(near, 0.0) << "cloud drawn closer than the fade start";
  ASSERT_GT(meanAlpha(control, 6.0f), 0.2) << "the control view meets no cloud: the test proves nothing";
  double last = 0.0;
  for (float wall : {1.0f, 2.0f, 3.0f, 4.5f, 6.0f}) {
    const double a = meanAlpha(faded, wall), c = meanAlpha(control, wall);
    EXPECT_GE(a + 1e-4, last) << "opacity must grow with distance, wall " << wall;
    EXPECT_LE(a, c + 1e-4) << "wall " << wall;
    last = a;
  }
  // Within the first unit the fog that filled the screen (issue 19) is mostly gone.
  EXPECT_LT(meanAlpha(faded, 1.0f), 0.25 * meanAlpha(control, 1.0f) + 1e-3);
  EXPECT_NO_GL_ERRORS();
}

// The sun reaches every cloud sample through the transmittance LUT: light that grazes the lower air
// (a sun low at the cloud, near the terminator) arrives redder than light from overhead.
TEST(Clouds, SunLightThroughTheAtmosphereIsRedderAtGrazingLight) {
  REQUIRE_GL();
  Sky sky;
  CloudSettings cs;
  cs.coverage = 0.8f;
  PlanetClouds clouds(testing::shaderLoader(), sky.atm, cs);
  const int w = 32, h = 18;
  const glm::vec3 pos = glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f)) * (kRadius + 1.5f);
  const auto f = localFrame(pos);
  auto redOverBlue = [&](glm::vec3 localSun) {
    Scene s{testing::makeView(pos, f.up, f.north, toWorld(f, glm::normalize(localSun)), w, h, kRadius), pos};
    s.view.towardSun.w = 3.0f;
    const Targets t = makeTargets(w, h, std::vector<float>(w * h, 0.0f), glm::vec4(0));
    const auto px = readOverlay(clouds, sky, s, t.depth, 2.0f);
    double r = 0.0, b = 0.0;
    for (size_t i = 0; i < px.size(); i += 4)
      r += px[i], b += px[i + 2];
    EXPECT_GT(b, 0.0);
    return r / std::max(b, 1e-9);
  };
  const double overhead = redOverBlue({0.0f, 1.0f, 0.0f});
  // cos = -0.78 to the local up of the clouds overhead: the sun ray dips to about 5 units above the
  // ground before it reaches them, but the planet does not block it yet (that starts at -0.87).
  const double grazing = redOverBlue({std::sqrt(1.0f - 0.78f * 0.78f), -0.78f, 0.0f});
  EXPECT_GT(grazing, 1.3 * overhead) << "overhead " << overhead << " grazing " << grazing;
  EXPECT_NO_GL_ERRORS();
}

TEST(Clouds, GoldenSurfaceViews) {
  REQUIRE_GL();
  Sky sky;
  Atmosphere& atm = sky.atm;
  PlanetClouds clouds(testing::shaderLoader(), atm);
  const int w = 160, h = 90;
  const struct {
    const char* name;
    glm::vec3 forward;
    float coverage;
  } views[] = {{"clouds_horizon", {0.0f, 0.08f, 1.0f}, 0.38f}, // the game's coverage: no grey wall
               {"clouds_zenith", {0.0f, 1.0f, 0.001f}, 0.38f}, // a cloudy view
               {"clouds_clear", {0.0f, 0.45f, 1.0f}, 0.15f}};  // a clear day: a few wisps
  for (const auto& v : views) {
    CloudSettings cs = clouds.settings();
    cs.coverage = v.coverage;
    clouds.setSettings(cs);
    const Scene s = surfaceView(v.forward, w, h);
    Targets t = makeTargets(w, h, std::vector<float>(w * h, 0.0f), glm::vec4(1, 0, 1, 1));
    FrameInputs in;
    in.time = 5.0f;
    const auto px = renderFrame(clouds, &atm, s, t, in);
    for (float f : px)
      ASSERT_TRUE(std::isfinite(f)) << v.name;
    EXPECT_TRUE(
        testing::matchesGolden(v.name, testing::tonemapToImage(px, w, h, 1.5f), {}, testing::rendererTag()));
  }
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::passes
