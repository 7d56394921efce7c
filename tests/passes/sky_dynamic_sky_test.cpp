// DynamicSky tests: BRDF LUT against a CPU split-sum reference, irradiance pi factors on constant and
// linear panoramas, prefiltered mip 0 against the panorama, and the baked sky itself.
#include "common/gl_test_context.h"
#include "gl/debug_output.h"
#include "passes/dynamic_sky.h"
#include "sky_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

namespace terranaut::passes {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// CPU split-sum (Karis 2013) with many more samples than the GPU LUT.
glm::vec2 cpuBrdf(float nDotV, float roughness, unsigned n) {
  const glm::vec3 v(std::sqrt(1.0f - nDotV * nDotV), 0.0f, nDotV);
  const float a = roughness * roughness, k = a / 2.0f;
  auto g1 = [k](float x) { return x / (x * (1.0f - k) + k); };
  glm::vec2 sum(0.0f);
  for (unsigned i = 0; i < n; ++i) {
    unsigned b = i;
    b = (b << 16u) | (b >> 16u);
    b = ((b & 0x55555555u) << 1u) | ((b & 0xAAAAAAAAu) >> 1u);
    b = ((b & 0x33333333u) << 2u) | ((b & 0xCCCCCCCCu) >> 2u);
    b = ((b & 0x0F0F0F0Fu) << 4u) | ((b & 0xF0F0F0F0u) >> 4u);
    b = ((b & 0x00FF00FFu) << 8u) | ((b & 0xFF00FF00u) >> 8u);
    const float x1 = float(i) / float(n), x2 = float(b) * 2.3283064365386963e-10f;
    const float phi = 2.0f * kPi * x1;
    const float ct = std::sqrt((1.0f - x2) / (1.0f + (a * a - 1.0f) * x2)), st = std::sqrt(1.0f - ct * ct);
    const glm::vec3 h(st * std::cos(phi), st * std::sin(phi), ct);
    const glm::vec3 l = 2.0f * glm::dot(v, h) * h - v;
    if (l.z <= 0.0f)
      continue;
    const float vDotH = std::max(glm::dot(v, h), 0.0f);
    const float gVis = g1(nDotV) * g1(l.z) * vDotH / (h.z * nDotV);
    const float fc = std::pow(1.0f - vDotH, 5.0f);
    sum += glm::vec2((1.0f - fc) * gVis, fc * gVis);
  }
  return sum / float(n);
}

glm::vec3 equirectDir(float u, float v) {
  const float phi = u * 2.0f * kPi, theta = v * kPi;
  return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}
glm::vec3 cubeDir(int face, int x, int y, int size) {
  const float sc = (x + 0.5f) / size * 2.0f - 1.0f, tc = (y + 0.5f) / size * 2.0f - 1.0f;
  const glm::vec3 d[6] = {{1, -tc, -sc}, {-1, -tc, sc}, {sc, 1, tc},
                          {sc, -1, -tc}, {sc, -tc, 1},  {-sc, -tc, -1}};
  return glm::normalize(d[face]);
}

// An RGBA16F equirect of the DynamicSky's panorama size from a function of direction, full mips.
gl::Texture makePanorama(const DynamicSky& sky, const std::function<glm::vec3(glm::vec3)>& f) {
  const int w = sky.quality().panoramaWidth, h = w / 2;
  gl::Texture t({GL_TEXTURE_2D, GL_RGBA16F, w, h, 1, gl::fullMipCount(w, h)}, "test.panorama");
  std::vector<float> px(static_cast<size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::vec3 c = f(equirectDir((x + 0.5f) / w, (y + 0.5f) / h));
      float* p = &px[(static_cast<size_t>(y) * w + x) * 4];
      p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 1.0f;
    }
  t.upload(0, GL_RGBA, GL_FLOAT, px.data());
  t.setFilter(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  t.generateMipmaps();
  return t;
}

// All six faces of a cube level, face-major (glGetTextureImage on a cube returns them in order).
std::vector<float> readCube(GLuint tex, int level, int size) {
  std::vector<float> px(static_cast<size_t>(size) * size * 6 * 4);
  glGetTextureImage(tex, level, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(px.size() * sizeof(float)),
                    px.data());
  return px;
}

struct Fixture {
  Atmosphere atmosphere{testing::shaderLoader()};
  DynamicSky sky{testing::shaderLoader(), atmosphere};
};

TEST(SkyDynamicSky, BrdfLutMatchesCpuReference) {
  REQUIRE_GL();
  Fixture f;
  const int n = f.sky.quality().brdfSize;
  std::vector<float> px(static_cast<size_t>(n) * n * 2);
  glGetTextureImage(f.sky.brdfLut(), 0, GL_RG, GL_FLOAT, static_cast<GLsizei>(px.size() * sizeof(float)),
                    px.data());
  for (auto [x, y] : {std::pair{3, 3}, {64, 10}, {20, 64}, {100, 100}, {127, 127}, {5, 120}}) {
    const float nDotV = std::max((x + 0.5f) / n, 1e-3f), rough = (y + 0.5f) / n;
    const glm::vec2 ref = cpuBrdf(nDotV, rough, 8192);
    EXPECT_NEAR(px[(static_cast<size_t>(y) * n + x) * 2 + 0], ref.x, 0.02f) << x << "," << y;
    EXPECT_NEAR(px[(static_cast<size_t>(y) * n + x) * 2 + 1], ref.y, 0.02f) << x << "," << y;
    EXPECT_LE(ref.x + ref.y, 1.0f + 1e-3f); // energy of a white-F0 specular lobe never exceeds 1
  }
  EXPECT_NO_GL_ERRORS();
}

TEST(SkyDynamicSky, IrradianceOfConstantPanoramaIsTheConstant) {
  REQUIRE_GL();
  Fixture f;
  const glm::vec3 c(0.3f, 0.5f, 0.7f);
  gl::Texture pano = makePanorama(f.sky, [&](glm::vec3) { return c; });
  f.sky.convolve(pano.id());
  const int s = f.sky.quality().irradianceSize;
  auto irr = readCube(f.sky.irradiance(), 0, s);
  for (size_t i = 0; i < irr.size(); i += 4)
    for (int k = 0; k < 3; ++k)
      ASSERT_NEAR(irr[i + k], c[k], 0.01f * c[k]) << "texel " << i / 4;
  // Every prefiltered mip of a constant environment is that constant too (normalised weights).
  for (int m = 0; m < f.sky.prefilteredMips(); ++m) {
    const int ms = f.sky.quality().prefilteredSize >> m;
    auto pre = readCube(f.sky.prefiltered(), m, ms);
    for (size_t i = 0; i < pre.size(); i += 4)
      for (int k = 0; k < 3; ++k)
        ASSERT_NEAR(pre[i + k], c[k], 0.01f * c[k]) << "mip " << m << " texel " << i / 4;
  }
  EXPECT_NO_GL_ERRORS();
}

TEST(SkyDynamicSky, IrradianceOfLinearPanoramaHasTheCosineLobeFactor) {
  REQUIRE_GL();
  Fixture f;
  // L(w) = a + b (w . axis): E(n)/pi = a + (2/3) b (n . axis), so the lobe and pi factors both show.
  const glm::vec3 axis = glm::normalize(glm::vec3(0.3f, 0.8f, -0.5f));
  const float a = 0.5f, b = 0.4f;
  gl::Texture pano = makePanorama(f.sky, [&](glm::vec3 d) { return glm::vec3(a + b * glm::dot(d, axis)); });
  f.sky.convolve(pano.id());
  const int s = f.sky.quality().irradianceSize;
  auto irr = readCube(f.sky.irradiance(), 0, s);
  for (int face = 0; face < 6; ++face)
    for (int y = 0; y < s; y += 5)
      for (int x = 0; x < s; x += 5) {
        const float expected = a + (2.0f / 3.0f) * b * glm::dot(cubeDir(face, x, y, s), axis);
        ASSERT_NEAR(irr[((static_cast<size_t>(face) * s + y) * s + x) * 4], expected, 0.01f)
            << "face " << face << " texel " << x << "," << y;
      }
  // Prefiltered mip 0 (roughness 0) reproduces the panorama.
  const int ps = f.sky.quality().prefilteredSize;
  auto pre = readCube(f.sky.prefiltered(), 0, ps);
  for (int face = 0; face < 6; ++face)
    for (int y = 0; y < ps; y += 9)
      for (int x = 0; x < ps; x += 9) {
        const float expected = a + b * glm::dot(cubeDir(face, x, y, ps), axis);
        ASSERT_NEAR(pre[((static_cast<size_t>(face) * ps + y) * ps + x) * 4], expected, 0.01f)
            << "face " << face << " texel " << x << "," << y;
      }
  EXPECT_NO_GL_ERRORS();
}

TEST(SkyDynamicSky, BakedSkyIsBlueAboveAndScalesWithExposure) {
  REQUIRE_GL();
  Fixture f;
  const glm::vec3 pos = glm::normalize(glm::vec3(0.2f, -0.9f, 0.4f)) * 21.5f; // southern hemisphere
  const auto frame = testing::localFrame(pos);
  const glm::vec3 sun = testing::toWorld(frame, {std::sin(0.45f), std::cos(0.45f), 0.0f});
  f.sky.bake(sun, pos);
  EXPECT_EQ(f.sky.bakeCount(), 1);
  const int w = f.sky.quality().panoramaWidth, h = w / 2;
  auto p1 = testing::readRgba32f(f.sky.panorama(), w, h);
  for (float v : p1)
    ASSERT_TRUE(std::isfinite(v) && v >= 0.0f);

  // Facing the local zenith the irradiance is the blue sky; facing the nadir it is the sunlit ground
  // (albedo 0.25, brighter than a 5 km-equivalent sky, so compare colour, not level). Looked up on the
  // CPU through the cube texel nearest each direction.
  const int s = f.sky.quality().irradianceSize;
  auto irr = readCube(f.sky.irradiance(), 0, s);
  auto lookup = [&](glm::vec3 d) {
    float best = -2.0f;
    size_t idx = 0;
    for (int face = 0; face < 6; ++face)
      for (int y = 0; y < s; ++y)
        for (int x = 0; x < s; ++x) {
          const float c = glm::dot(cubeDir(face, x, y, s), d);
          if (c > best)
            best = c, idx = (static_cast<size_t>(face) * s + y) * s + x;
        }
    return glm::vec3(irr[idx * 4], irr[idx * 4 + 1], irr[idx * 4 + 2]);
  };
  const glm::vec3 up = lookup(frame.up), down = lookup(-frame.up);
  EXPECT_GT(up.b, 0.0f);
  EXPECT_GT(up.b, 1.5f * up.r); // a blue sky
  EXPECT_GT(up.b / up.r, down.b / down.r);
  EXPECT_GT(down.r, 0.0f);

  f.sky.setBakeExposure(1.4f);
  f.sky.bake(sun, pos);
  auto p2 = testing::readRgba32f(f.sky.panorama(), w, h);
  for (size_t i = 0; i < p1.size(); i += 97) {
    if (i % 4 == 3)
      continue;
    ASSERT_NEAR(p2[i], 2.0f * p1[i], 2e-3f + 2e-3f * p2[i]) << i;
  }
  EXPECT_EQ(f.sky.bakeCount(), 2);
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::passes
