// The low preset's temporal cloud march (src/passes/cloud_temporal.h): the march order, Clouds.reproject
// against a CPU reference of every texel (history accepted, rejected where the scene moved across,
// off the old overlay), and the whole temporal march through the graph: with a still camera it
// converges to the full march.
#include "common/gl_test_context.h"
#include "gl/debug_output.h"
#include "passes/atmosphere.h"
#include "passes/cloud_temporal.h"
#include "passes/clouds.h"
#include "passes/slots.h"
#include "planet/world_layout.h"
#include "render_graph/gl_backend.h"
#include "sky_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace terranaut::passes {
namespace {

namespace rg = render_graph;

TEST(CloudTemporal, EveryTexelOfABlockIsMarchedOnceInAnyFourFrames) {
  for (std::uint64_t start = 0; start < 8; ++start) {
    std::set<std::pair<int, int>> seen;
    for (std::uint64_t f = start; f < start + 4; ++f) {
      const glm::ivec2 p = cloudMarchPhase(f);
      ASSERT_TRUE(p.x >= 0 && p.x <= 1 && p.y >= 0 && p.y <= 1);
      seen.insert({p.x, p.y});
    }
    EXPECT_EQ(seen.size(), 4u) << "frames " << start << "..";
  }
  EXPECT_EQ(cloudLatticeCount(9, 0), 5);
  EXPECT_EQ(cloudLatticeCount(9, 1), 4);
  EXPECT_EQ(cloudLatticeCount(10, 1), 5);
}

TEST(CloudTemporal, PreviousOverlayCoordInvertsTheTexelRay) {
  // A still, unjittered camera: every texel's ray lands back on the texel, at any distance.
  const glm::ivec2 full{64, 40};
  const ViewUniforms v =
      testing::makeView({0, 0, 50}, {0, 0.2f, 1}, {0, 1, 0}, {0, 1, 0}, full.x, full.y, 10);
  for (glm::ivec2 o : {glm::ivec2(0, 0), glm::ivec2(7, 3), glm::ivec2(15, 9)})
    for (float t : {2.0f, 30.0f, 400.0f}) {
      const glm::vec3 d = cloudTexelRay(o, 4, full, v.invViewProj, glm::vec3(v.cameraPos));
      const glm::vec2 c = previousOverlayCoord(glm::vec3(v.cameraPos) + d * t, v.viewProj, {}, full, 4);
      EXPECT_NEAR(c.x, o.x, 1e-3f);
      EXPECT_NEAR(c.y, o.y, 1e-3f);
    }
  EXPECT_LT(previousOverlayCoord({0, 0, 40}, v.viewProj, {}, full, 4).x, -1e8f) << "behind the camera";
}

// Reverse-Z infinite projection: depth of a point at view distance z along the axis.
struct Fixture {
  static constexpr int kW = 64, kH = 40, kStride = 4;
  static constexpr float kRadius = 10.0f;
  Fixture() : atm(testing::shaderLoader()), clouds(testing::shaderLoader(), atm, settings()) {
    atm.setPlanet(kRadius, planet::kAtmosphereHeight, planet::kAtmosphereEarthKm);
  }
  static CloudSettings settings() {
    CloudSettings s;
    s.quality.quarterResolution = true;
    s.quality.temporal = true;
    return s;
  }
  Atmosphere atm;
  PlanetClouds clouds;
};

float texelDepth(const std::vector<float>& depth, glm::ivec2 o) {
  const glm::ivec2 f = glm::min(o * Fixture::kStride, glm::ivec2(Fixture::kW, Fixture::kH) - 1);
  return depth[static_cast<size_t>(f.y) * Fixture::kW + f.x];
}

// CPU mirror of cloudRay().tEnd (no planet in view here).
float sceneDistance(const ViewUniforms& v, const std::vector<float>& depth, glm::ivec2 o) {
  const float d = texelDepth(depth, o);
  if (d <= 0.0f)
    return kCloudSkyDistance;
  const glm::ivec2 f = glm::min(o * Fixture::kStride, glm::ivec2(Fixture::kW, Fixture::kH) - 1);
  const glm::vec2 ndc = (glm::vec2(f) + 0.5f) / glm::vec2(Fixture::kW, Fixture::kH) * 2.0f - 1.0f;
  const glm::vec4 w = v.invViewProj * glm::vec4(ndc, d, 1.0f);
  return glm::length(glm::vec3(w) / w.w - glm::vec3(v.cameraPos));
}

float freshWeight(float d, float t) {
  const float rel = std::abs(d - t) / std::max(std::max(d, t), 1e-7f);
  if (rel < 0.1f)
    return 1.0f / (1e-3f + rel);
  return t > d ? 1e-3f : 0.0f;
}

TEST(CloudTemporal, ReprojectMatchesTheCpuReference) {
  REQUIRE_GL();
  Fixture fx;
  constexpr int kW = Fixture::kW, kH = Fixture::kH;
  const glm::ivec2 full{kW, kH}, os = fx.clouds.overlaySize(full);
  ASSERT_EQ(os, glm::ivec2(16, 10));
  // Last frame: camera at (0,0,50) looking out (+z, away from the planet); this frame it moved and
  // turned by 8 degrees; both jittered.
  const glm::vec3 prevPos{0, 0, 50}, pos{0.3f, 0.1f, 50.4f};
  const glm::vec3 prevFwd = glm::normalize(glm::vec3(0, 0.2f, 1));
  const float a = glm::radians(8.0f);
  const glm::vec3 fwd = glm::normalize(glm::vec3(std::sin(a), 0.2f, std::cos(a)));
  ViewUniforms prev = testing::makeView(prevPos, prevFwd, {0, 1, 0}, {0, 1, 0}, kW, kH, Fixture::kRadius);
  ViewUniforms v = testing::makeView(pos, fwd, {0, 1, 0}, {0, 1, 0}, kW, kH, Fixture::kRadius);
  const glm::vec2 jitter{0.3f / kW, -0.4f / kH}, prevJitter{-0.25f / kW, 0.2f / kH};
  v.proj[2][0] += jitter.x;
  v.proj[2][1] += jitter.y;
  v.viewProj = v.proj * v.view;
  v.invViewProj = glm::inverse(v.viewProj);
  v.prevViewProj = prev.viewProj; // unjittered
  v.jitter = glm::vec4(jitter, prevJitter);
  gl::Buffer ubo({.size = sizeof(ViewUniforms), .data = &v, .label = "test.view"});
  glBindBufferBase(GL_UNIFORM_BUFFER, slots::kViewBlock, ubo.id());
  fx.clouds.updateUniforms(0.0f, Fixture::kRadius, {0, 1, 0});

  // This frame's scene: sky, but near ground in the left quarter of the screen.
  std::vector<float> depth(static_cast<size_t>(kW) * kH, 0.0f);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW / 4; ++x)
      depth[static_cast<size_t>(y) * kW + x] = 0.02f;
  gl::Texture depthTex({GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, kW, kH}, "test.depth");
  depthTex.upload(0, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());

  // History: a linear ramp (bilinear reproduces it exactly), clouds 30 units out; last frame saw a
  // nearby surface in its right quarter (taps there disagree with this frame's sky).
  const size_t n = static_cast<size_t>(os.x) * os.y;
  std::vector<float> hist(n * 4), histAux(n * 2), cur(n * 4), curAux(n * 2);
  const CloudTemporalParams lattice{{1, 0, 2, 0}};
  auto onLattice = [&](glm::ivec2 o) { return ((o.x - 1) & 1) == 0 && (o.y & 1) == 0; };
  for (int y = 0; y < os.y; ++y)
    for (int x = 0; x < os.x; ++x) {
      const size_t i = static_cast<size_t>(y) * os.x + x;
      const float h[4] = {x / 16.0f, y / 10.0f, 0.25f, 0.5f};
      std::copy(h, h + 4, &hist[i * 4]);
      histAux[i * 2] = 30.0f;
      histAux[i * 2 + 1] = x >= 12 ? 8.0f : kCloudSkyDistance;
      const bool fresh = onLattice({x, y});
      const float c[4] = {fresh ? 0.5f + 0.01f * x : -1.0f, fresh ? 0.5f + 0.01f * y : -1.0f, 1.0f, 0.75f};
      std::copy(c, c + 4, &cur[i * 4]);
      curAux[i * 2] = fresh ? 20.0f + x : -1.0f;
      curAux[i * 2 + 1] = fresh ? sceneDistance(v, depth, {x, y}) : -1.0f;
    }
  gl::Texture histTex({GL_TEXTURE_2D, GL_RGBA16F, os.x, os.y}, "test.history");
  gl::Texture histAuxTex({GL_TEXTURE_2D, GL_RG32F, os.x, os.y}, "test.historyAux");
  gl::Texture curTex({GL_TEXTURE_2D, GL_RGBA16F, os.x, os.y}, "test.overlay");
  gl::Texture curAuxTex({GL_TEXTURE_2D, GL_RG32F, os.x, os.y}, "test.overlayAux");
  histTex.upload(0, GL_RGBA, GL_FLOAT, hist.data());
  histAuxTex.upload(0, GL_RG, GL_FLOAT, histAux.data());
  curTex.upload(0, GL_RGBA, GL_FLOAT, cur.data());
  curAuxTex.upload(0, GL_RG, GL_FLOAT, curAux.data());
  fx.clouds.dispatchReproject(curTex.id(), curAuxTex.id(), histTex.id(), histAuxTex.id(), depthTex.id(), os,
                              lattice);
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
  const std::vector<float> got = testing::readRgba32f(curTex.id(), os.x, os.y);
  std::vector<float> gotAux(n * 2);
  glGetTextureImage(curAuxTex.id(), 0, GL_RG, GL_FLOAT, static_cast<GLsizei>(gotAux.size() * sizeof(float)),
                    gotAux.data());

  int accepted = 0, rejected = 0, offGrid = 0;
  for (int y = 0; y < os.y; ++y)
    for (int x = 0; x < os.x; ++x) {
      const glm::ivec2 o{x, y};
      const size_t i = static_cast<size_t>(y) * os.x + x;
      glm::vec4 want(cur[i * 4], cur[i * 4 + 1], cur[i * 4 + 2], cur[i * 4 + 3]);
      glm::vec2 wantAux(curAux[i * 2], curAux[i * 2 + 1]);
      if (!onLattice(o)) {
        // The reference: reprojection with the fixed point, bilinear taps that agree on the surface.
        const float tEnd = sceneDistance(v, depth, o);
        const glm::vec3 dir = cloudTexelRay(o, Fixture::kStride, full, v.invViewProj, pos);
        auto auxAt = [&](glm::ivec2 t) { return histAux[(static_cast<size_t>(t.y) * os.x + t.x) * 2]; };
        auto coordAt = [&](float t) {
          return previousOverlayCoord(pos + dir * (t > 0.0f ? t : kCloudSkyDistance), v.prevViewProj,
                                      prevJitter, full, Fixture::kStride);
        };
        glm::vec2 c = coordAt(auxAt(o));
        c = coordAt(auxAt(glm::clamp(glm::ivec2(glm::floor(c + 0.5f)), glm::ivec2(0), os - 1)));
        glm::vec4 sum(0.0f);
        float tsum = 0.0f, wsum = 0.0f;
        const bool inside = c.x >= -0.5f && c.y >= -0.5f && c.x <= os.x - 0.5f && c.y <= os.y - 0.5f;
        if (inside) {
          const glm::ivec2 i0(glm::floor(c));
          const glm::vec2 f = c - glm::vec2(i0);
          for (int k = 0; k < 4; ++k) {
            const glm::ivec2 d(k & 1, k >> 1);
            const glm::ivec2 tap = glm::clamp(i0 + d, glm::ivec2(0), os - 1);
            const size_t ti = static_cast<size_t>(tap.y) * os.x + tap.x;
            const float bil = (d.x ? f.x : 1.0f - f.x) * (d.y ? f.y : 1.0f - f.y);
            const float w = cloudSameSurface(histAux[ti * 2 + 1], tEnd) ? bil : 0.0f;
            sum += w * glm::vec4(hist[ti * 4], hist[ti * 4 + 1], hist[ti * 4 + 2], hist[ti * 4 + 3]);
            tsum += w * histAux[ti * 2];
            wsum += w;
          }
        }
        if (wsum >= 0.5f) {
          ++accepted;
          want = sum / wsum;
          wantAux = {tsum / wsum, tEnd};
        } else {
          ++(inside ? rejected : offGrid);
          const glm::ivec2 r((x - 1) & 1, y & 1);
          sum = glm::vec4(0.0f);
          tsum = wsum = 0.0f;
          for (int k = 0; k < 4; ++k) {
            const glm::ivec2 nb = o + glm::ivec2((k & 1) == 0 ? -r.x : r.x, (k >> 1) == 0 ? -r.y : r.y);
            if (nb.x < 0 || nb.y < 0 || nb.x >= os.x || nb.y >= os.y)
              continue;
            const size_t ni = static_cast<size_t>(nb.y) * os.x + nb.x;
            const float w = freshWeight(texelDepth(depth, o), texelDepth(depth, nb));
            sum += w * glm::vec4(cur[ni * 4], cur[ni * 4 + 1], cur[ni * 4 + 2], cur[ni * 4 + 3]);
            tsum += w * curAux[ni * 2];
            wsum += w;
          }
          want = sum / std::max(wsum, 1e-12f);
          wantAux = {tsum / std::max(wsum, 1e-12f), tEnd};
        }
      }
      for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(got[i * 4 + k], want[k], 2e-3f) << "texel " << x << "," << y << " channel " << k;
      EXPECT_NEAR(gotAux[i * 2], wantAux.x, 1e-3f * std::max(1.0f, wantAux.x)) << x << "," << y;
      EXPECT_NEAR(gotAux[i * 2 + 1], wantAux.y, 1e-3f * std::max(1.0f, wantAux.y)) << x << "," << y;
    }
  // The case exercises all three outcomes.
  EXPECT_GT(accepted, 20);
  EXPECT_GT(rejected, 5);
  EXPECT_GT(offGrid, 0);
  EXPECT_NO_GL_ERRORS();
}

// The temporal march through the graph, five frames of a still camera: frame 0 sees near ground
// everywhere (no clouds), frames 1..4 the sky. Frame 1 has no history that matches (the fallback), and
// by frame 4 every texel has been marched once since, the rest reprojected in place: the overlay is
// the full march's.
TEST(CloudTemporal, StillCameraConvergesToTheFullMarch) {
  REQUIRE_GL();
  const float radius = planet::kPlanetRadius;
  Atmosphere atm(testing::shaderLoader());
  atm.setPlanet(radius, planet::kAtmosphereHeight, planet::kAtmosphereEarthKm);
  atm.updateLutsIfDirty();
  const int w = 96, h = 64;
  const glm::vec3 pos{0, radius + 1.5f, 0}, sun = glm::normalize(glm::vec3(0.5f, 0.8f, 0.3f));
  ViewUniforms v =
      testing::makeView(pos, glm::normalize(glm::vec3(0, 0.5f, 1)), {0, 1, 0}, sun, w, h, radius);
  v.towardSun.w = 3.0f;
  gl::Buffer ubo({.size = sizeof(ViewUniforms), .data = &v, .label = "test.view"});
  glBindBufferBase(GL_UNIFORM_BUFFER, slots::kViewBlock, ubo.id());
  atm.dispatchSkyViewFromViewBlock();
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);

  CloudSettings fullSettings;
  fullSettings.quality.quarterResolution = true;
  CloudSettings temporalSettings = fullSettings;
  temporalSettings.quality.temporal = true;
  PlanetClouds full(testing::shaderLoader(), atm, fullSettings),
      temporal(testing::shaderLoader(), atm, temporalSettings);
  const glm::ivec2 os = full.overlaySize({w, h});
  gl::Texture sky({GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, w, h}, "test.skyDepth");
  gl::Texture ground({GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, w, h}, "test.groundDepth");
  sky.upload(0, GL_DEPTH_COMPONENT, GL_FLOAT, std::vector<float>(static_cast<size_t>(w) * h, 0.0f).data());
  ground.upload(0, GL_DEPTH_COMPONENT, GL_FLOAT, std::vector<float>(static_cast<size_t>(w) * h, 0.5f).data());
  gl::Texture fullOverlay({GL_TEXTURE_2D, GL_RGBA16F, os.x, os.y}, "test.overlay");
  full.updateUniforms(0.0f, radius, sun);
  full.dispatchMarch(fullOverlay.id(), sky.id(), os);
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
  const std::vector<float> want = testing::readRgba32f(fullOverlay.id(), os.x, os.y);

  rg::GlBackend backend(false);
  rg::GraphRuntime runtime(backend, {.timing = rg::TimingMode::Off});
  std::vector<float> got(want.size(), -1.0f);
  for (std::uint64_t frame = 0; frame < 5; ++frame) {
    rg::RenderGraph g(runtime);
    const gl::Texture& depth = frame == 0 ? ground : sky;
    FrameInputs in;
    in.frame = frame;
    in.planetRadius = radius;
    in.towardSun = sun;
    const auto overlay =
        temporal.addMarch(g, g.importTexture("depth", depth.desc(), depth.id()), nullptr, in, {w, h});
    ASSERT_TRUE(overlay);
    struct Data {
      rg::TextureHandle t;
    };
    g.addPass<Data>(
        "readback",
        [&](rg::PassBuilder& b, Data& d) {
          d.t = b.read(overlay->overlay, rg::Usage::HostRead);
          b.sideEffect();
        },
        [&got](const Data& d, rg::PassResources& res) {
          glGetTextureImage(res.texture(d.t), 0, GL_RGBA, GL_FLOAT,
                            static_cast<GLsizei>(got.size() * sizeof(float)), got.data());
        });
    g.execute();
    if (frame == 0) {
      for (size_t i = 3; i < got.size(); i += 4)
        ASSERT_EQ(got[i], 0.0f) << "near ground hides every cloud";
    }
  }
  EXPECT_EQ(temporal.reprojectedFrames(), 4);
  int cloudy = 0;
  for (size_t i = 0; i < want.size(); ++i) {
    // Each reprojection lands within ~3e-3 texel of the texel (float matrices): its bilinear tap
    // mixes in that much of a neighbour, a few fp16 ulps after three frames. Half a texel off would
    // differ by ~0.1.
    EXPECT_NEAR(got[i], want[i], 5e-3f * std::max(1.0f, std::abs(want[i])))
        << "texel " << i / 4 << " channel " << i % 4;
    cloudy += i % 4 == 3 && want[i] > 0.05f;
  }
  EXPECT_GT(cloudy, os.x * os.y / 20) << "the view should hold clouds";
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::passes
