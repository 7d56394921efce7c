// Cascade maths (no GL): split scheme, slice coverage by the bounding sphere, texel snapping and
// rotation-invariant cascade size.
#include "passes/cascades.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace terranaut::passes {
namespace {

TEST(Cascades, SplitsBlendLogAndUniform) {
  const auto uni = cascadeSplits(0.1f, 120.0f, 0.0f);
  const auto lg = cascadeSplits(0.1f, 120.0f, 1.0f);
  const auto mid = cascadeSplits(0.1f, 120.0f, 0.75f);
  EXPECT_NEAR(uni[0], 0.1f + 119.9f * 0.25f, 1e-3f);
  EXPECT_NEAR(lg[1], 0.1f * std::pow(1200.0f, 0.5f), 1e-3f);
  for (int i = 0; i < kCascadeCount; ++i) {
    EXPECT_NEAR(mid[i], 0.75f * lg[i] + 0.25f * uni[i], 1e-3f);
    if (i > 0) {
      EXPECT_GT(mid[i], mid[i - 1]);
    }
  }
  EXPECT_NEAR(mid[3], 120.0f, 1e-3f);
}

CascadeCamera testCamera() {
  CascadeCamera c;
  c.position = glm::vec3(1.0f, 24.0f, 8.0f);
  c.forward = glm::normalize(glm::vec3(0.2f, -0.4f, -1.0f));
  c.up = glm::vec3(0, 1, 0);
  c.fovY = glm::radians(60.0f);
  c.aspect = 16.0f / 9.0f;
  return c;
}

TEST(Cascades, SliceCornersProjectInsideTheirCascade) {
  const CascadeCamera cam = testCamera();
  const auto cs = computeCascades(cam, glm::normalize(glm::vec3(0.3f, 0.9f, 0.2f)), {});
  const glm::vec3 f = cam.forward, r = glm::normalize(glm::cross(f, cam.up)), u = glm::cross(r, f);
  const float ty = std::tan(cam.fovY * 0.5f), tx = ty * cam.aspect;
  for (const Cascade& c : cs)
    for (float d : {c.splitNear, c.splitFar})
      for (float sx : {-1.0f, 1.0f})
        for (float sy : {-1.0f, 1.0f}) {
          const glm::vec3 p = cam.position + f * d + r * (sx * tx * d) + u * (sy * ty * d);
          const glm::vec4 clip = c.viewProj * glm::vec4(p, 1.0f);
          EXPECT_LE(std::abs(clip.x), 1.0f + 1e-3f);
          EXPECT_LE(std::abs(clip.y), 1.0f + 1e-3f);
          EXPECT_GE(clip.z, 0.0f);
          EXPECT_LE(clip.z, 1.0f);
        }
}

TEST(Cascades, LightSpaceOriginIsTexelSnapped) {
  CascadeCamera cam = testCamera();
  CascadeParams p;
  p.resolution = 2048;
  for (float dx : {0.0f, 0.013f, 0.37f, 5.1f}) {
    cam.position.x = 1.0f + dx;
    for (const Cascade& c : computeCascades(cam, glm::normalize(glm::vec3(0.3f, 0.9f, 0.2f)), p)) {
      const glm::vec4 o = c.viewProj * glm::vec4(0, 0, 0, 1);
      const glm::vec2 t = glm::vec2(o) * (p.resolution * 0.5f);
      EXPECT_NEAR(t.x, std::round(t.x), 2e-2f);
      EXPECT_NEAR(t.y, std::round(t.y), 2e-2f);
    }
  }
}

TEST(Cascades, SizeDoesNotChangeWhenTheCameraTurns) {
  CascadeCamera cam = testCamera();
  const auto a = computeCascades(cam, glm::vec3(0, 1, 0), {});
  cam.forward = glm::normalize(glm::vec3(-0.7f, 0.1f, 0.4f));
  const auto b = computeCascades(cam, glm::vec3(0, 1, 0), {});
  for (int i = 0; i < kCascadeCount; ++i) {
    EXPECT_FLOAT_EQ(a[i].sphereRadius, b[i].sphereRadius);
    EXPECT_FLOAT_EQ(a[i].texelWorld, b[i].texelWorld);
  }
}

// worldRadius (the low preset's planet fit): a slice sphere larger than the world's gives way to the
// world's sphere at the origin, which then covers every point of the world wherever the camera is and
// wherever it looks; a slice sphere smaller than the world's is left as it was.
TEST(Cascades, WorldFitCoversTheWholeWorldAndIgnoresTheCamera) {
  CascadeParams p;
  p.count = 1;
  p.resolution = 512;
  p.worldRadius = 33.0f;
  const glm::vec3 sun = glm::normalize(glm::vec3(0.3f, 0.9f, 0.2f));
  CascadeCamera cam = testCamera();
  const Cascade a = computeCascades(cam, sun, p)[0];
  cam.position = glm::vec3(-5.0f, 21.0f, 3.0f);
  cam.forward = glm::normalize(glm::vec3(-0.7f, 0.1f, 0.4f));
  const Cascade b = computeCascades(cam, sun, p)[0];
  EXPECT_FLOAT_EQ(a.sphereRadius, 33.0f);
  EXPECT_EQ(a.sphereCenter, glm::vec3(0.0f));
  EXPECT_FLOAT_EQ(a.texelWorld, 66.0f / 512.0f);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_FLOAT_EQ(a.viewProj[i][j], b.viewProj[i][j]);
  EXPECT_FLOAT_EQ(a.splitFar, p.shadowDistance); // every receiver selects it
  // Points on the world's sphere, every direction: inside the light's box, depth in [0, 1].
  for (float th = 0.0f; th < 6.3f; th += 0.3f)
    for (float ph = -1.5f; ph <= 1.5f; ph += 0.3f) {
      const glm::vec3 d(std::cos(ph) * std::cos(th), std::sin(ph), std::cos(ph) * std::sin(th));
      const glm::vec4 clip = a.viewProj * glm::vec4(d * p.worldRadius, 1.0f);
      EXPECT_LE(std::abs(clip.x), 1.0f + 1e-3f);
      EXPECT_LE(std::abs(clip.y), 1.0f + 1e-3f);
      EXPECT_GE(clip.z, 0.0f);
      EXPECT_LE(clip.z, 1.0f);
    }
  // The near slice of four is smaller than the world: it keeps its own sphere on the view axis.
  p.count = 4;
  const auto four = computeCascades(cam, sun, p);
  EXPECT_LT(four[0].sphereRadius, p.worldRadius);
  EXPECT_NE(four[0].sphereCenter, glm::vec3(0.0f));
  EXPECT_FLOAT_EQ(four[3].sphereRadius, p.worldRadius);
}

} // namespace
} // namespace terranaut::passes
