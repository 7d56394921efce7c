// PlanetClouds on the GPU: overlay over a sky-only target, clipping by near geometry, the --noclouds
// path, determinism and wind, and goldens from the surface (horizon and zenith).
#include "common/gl_test_context.h"
#include "common/golden.h"
#include "gl/debug_output.h"
#include "passes/atmosphere.h"
#include "passes/clouds.h"
#include "passes/clouds_shell.h"
#include "passes/render_data.h"
#include "render_graph/gl_backend.h"
#include "lighting_scene.h"
#include "sky_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace terranaut::passes {
namespace {

namespace rg = render_graph;
using testing::localFrame;
using testing::toWorld;
constexpr float kRadius = 20.0f;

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

// The game's order in one graph: HDR target -> (optional sky) -> clouds via addToGraph.
std::vector<float> renderFrame(PlanetClouds& clouds, Atmosphere* atm, const Scene& s, Targets& t, FrameInputs in) {
  const int w = t.hdr.desc().width, h = t.hdr.desc().height;
  gl::Buffer ubo({.size = sizeof(ViewUniforms), .data = &s.view, .label = "test.view"});
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo.id());
  rg::GlBackend backend(false);
  rg::GraphRuntime runtime(backend, {.timing = rg::TimingMode::Off});
  {
    rg::RenderGraph g(runtime);
    auto hdr = g.importTexture("hdr", t.hdr.desc(), t.hdr.id());
    auto depth = g.importTexture("depth", t.depth.desc(), t.depth.id());
    if (atm) hdr = atm->addSkyPass(g, hdr, depth);
    g.blackboard().add<GBufferData>().depth = depth;
    g.blackboard().add<HdrData>(HdrData{hdr, true});
    in.planetRadius = kRadius;
    clouds.addToGraph(g, in, {w, h});
    g.execute();
  }
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
  return testing::readRgba32f(t.hdr.id(), w, h);
}

std::vector<float> readOverlay(PlanetClouds& clouds, const Scene& s, const gl::Texture& depth, float time) {
  const glm::ivec2 os = clouds.overlaySize({depth.desc().width, depth.desc().height});
  gl::Buffer ubo({.size = sizeof(ViewUniforms), .data = &s.view, .label = "test.view"});
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo.id());
  gl::Texture overlay({GL_TEXTURE_2D, GL_RGBA16F, os.x, os.y}, "test.overlay");
  clouds.dispatchMarch(overlay.id(), depth.id(), os, time, kRadius);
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
  PlanetClouds clouds(testing::shaderLoader());
  const int w = 96, h = 54;
  const Scene s = surfaceView({0.0f, 0.15f, 1.0f}, w, h);
  const Targets t = makeTargets(w, h, std::vector<float>(w * h, 0.0f), glm::vec4(0));
  const auto px = readOverlay(clouds, s, t.depth, 0.0f);
  const glm::ivec2 os = clouds.overlaySize({w, h});
  const float rIn = kRadius + clouds.settings().baseAltitude, rOut = kRadius + clouds.settings().topAltitude;
  int cloudy = 0, ground = 0;
  for (int y = 0; y < os.y; ++y)
    for (int x = 0; x < os.x; ++x) {
      const float* c = &px[(static_cast<size_t>(y) * os.x + x) * 4];
      ASSERT_GE(c[3], 0.0f);
      ASSERT_LE(c[3], 1.0f);
      for (int k = 0; k < 3; ++k) ASSERT_TRUE(std::isfinite(c[k]) && c[k] >= 0.0f);
      const glm::vec3 d = pixelRay(s.view, 2 * x, 2 * y, w, h);
      const float b = glm::dot(s.camPos, d), disc = b * b - (glm::dot(s.camPos, s.camPos) - kRadius * kRadius);
      const bool hitsGround = disc >= 0.0f && -b - std::sqrt(disc) > 0.0f;
      if (hitsGround) {
        ++ground;
        EXPECT_EQ(c[3], 0.0f) << "cloud below the horizon at " << x << "," << y;
      } else {
        ASSERT_FALSE(shellRange(s.camPos, d, rIn, rOut).empty());
        if (c[3] > 0.05f) ++cloudy;
      }
    }
  EXPECT_GT(ground, 0);
  EXPECT_GT(cloudy, os.x * os.y / 20) << "no clouds in the sky half";
  EXPECT_NO_GL_ERRORS();
}

TEST(Clouds, NearGeometryHidesTheClouds) {
  REQUIRE_GL();
  PlanetClouds clouds(testing::shaderLoader());
  const int w = 96, h = 54;
  const Scene s = surfaceView({0.0f, 1.0f, 0.001f}, w, h); // straight up: every pixel sees the shell
  // Left half (x < 37, odd so the wall edge falls between overlay texels): a wall 2 units away.
  const glm::vec4 clip = s.view.proj * glm::vec4(0, 0, -2.0f, 1);
  std::vector<float> depth(w * h, 0.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < 37; ++x) depth[y * w + x] = clip.z / clip.w;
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
  PlanetClouds clouds(testing::shaderLoader());
  const int w = 32, h = 18;
  const Scene s = surfaceView({0.0f, 1.0f, 0.001f}, w, h);
  const glm::vec4 grey(0.25f, 0.5f, 0.75f, 1.0f);
  Targets t = makeTargets(w, h, std::vector<float>(w * h, 0.0f), grey);
  FrameInputs in;
  in.clouds = false;
  const auto px = renderFrame(clouds, nullptr, s, t, in);
  for (size_t i = 0; i < px.size(); ++i) ASSERT_EQ(px[i], grey[i % 4]) << i;

  rg::GlBackend backend(false);
  rg::GraphRuntime runtime(backend, {.timing = rg::TimingMode::Off});
  rg::RenderGraph g(runtime);
  const auto hdr = g.importTexture("hdr", t.hdr.desc(), t.hdr.id());
  g.blackboard().add<GBufferData>().depth = g.importTexture("depth", t.depth.desc(), t.depth.id());
  g.blackboard().add<HdrData>(HdrData{hdr, true});
  clouds.addToGraph(g, in, {w, h});
  EXPECT_EQ(g.passCount(), 0u);
  EXPECT_EQ(g.blackboard().get<HdrData>().hdr, hdr);
  in.clouds = true;
  clouds.addToGraph(g, in, {w, h});
  EXPECT_EQ(g.passCount(), 2u);
  EXPECT_NE(g.blackboard().get<HdrData>().hdr, hdr); // the write renamed it
  EXPECT_NO_GL_ERRORS();
}

TEST(Clouds, SameFrameSameImageAndWindMovesTheClouds) {
  REQUIRE_GL();
  PlanetClouds clouds(testing::shaderLoader());
  const int w = 64, h = 36;
  const Scene s = surfaceView({0.0f, 0.6f, 1.0f}, w, h);
  const Targets t = makeTargets(w, h, std::vector<float>(w * h, 0.0f), glm::vec4(0));
  const auto a = readOverlay(clouds, s, t.depth, 12.0f);
  const auto b = readOverlay(clouds, s, t.depth, 12.0f);
  EXPECT_EQ(a, b);
  const auto later = readOverlay(clouds, s, t.depth, 42.0f);
  double diff = 0.0;
  for (size_t i = 3; i < a.size(); i += 4) diff += std::abs(a[i] - later[i]);
  EXPECT_GT(diff / (a.size() / 4), 0.01) << "30 s of wind should move the clouds";
  EXPECT_NO_GL_ERRORS();
}

// Wired into the Renderer as the game does (the clouds feature): after the gizmo, before composite;
// the cloud passes change the final image where the camera sees sky and leave no GL errors.
TEST(Clouds, RunsInTheRenderersFrame) {
  REQUIRE_GL();
  RendererOptions o = testing::LightingScene::makeOptions();
  o.features.clouds = true;
  testing::LightingScene s(testing::kSceneSize, o);
  s.inputs.camera.forward = glm::normalize(glm::vec3(0.2f, 0.5f, -1.0f)); // mostly sky
  s.inputs.clouds = false;
  const app::Image before = s.render();
  s.inputs.clouds = true;
  --s.inputs.frame; // same jitter as the cloudless frame
  const app::Image after = s.render();
  const auto order = s.renderer.lastExecutionOrder();
  const auto at = [&](const char* name) { return std::find(order.begin(), order.end(), name) - order.begin(); };
  ASSERT_LT(at("Clouds.composite"), static_cast<long>(order.size()));
  EXPECT_LT(at("Exposure.adapt"), at("Clouds.march"));
  EXPECT_LT(at("Clouds.march"), at("Clouds.composite"));
  EXPECT_LT(at("Clouds.composite"), at("Composite"));
  EXPECT_NE(before.rgba, after.rgba);
  EXPECT_NO_GL_ERRORS();
}

TEST(Clouds, GoldenSurfaceViews) {
  REQUIRE_GL();
  Atmosphere atm(testing::shaderLoader());
  atm.setPlanet(kRadius, 12.0f);
  PlanetClouds clouds(testing::shaderLoader());
  const int w = 160, h = 90;
  const struct {
    const char* name;
    glm::vec3 forward;
  } views[] = {{"clouds_horizon", {0.0f, 0.08f, 1.0f}}, {"clouds_zenith", {0.0f, 1.0f, 0.001f}}};
  for (const auto& v : views) {
    const Scene s = surfaceView(v.forward, w, h);
    Targets t = makeTargets(w, h, std::vector<float>(w * h, 0.0f), glm::vec4(1, 0, 1, 1));
    FrameInputs in;
    in.time = 5.0f;
    const auto px = renderFrame(clouds, &atm, s, t, in);
    for (float f : px) ASSERT_TRUE(std::isfinite(f)) << v.name;
    EXPECT_TRUE(testing::matchesGolden(v.name, testing::tonemapToImage(px, w, h, 1.5f), {}, testing::rendererTag()));
  }
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::passes
