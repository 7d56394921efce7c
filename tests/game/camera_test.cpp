// Orbit camera: clamps, basis-built view matrix, shoulder framing, sphere-cast pull-in and the smooth
// return outwards, the minimum distance to the head, the fade curve and the smoothed pivot.
#include "game/framing.h"
#include "game/orbit_camera.h"
#include "game/planet_controller.h"
#include "game_test_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace terranaut::game {
namespace {

using namespace testutil;
using planet::kPlanetRadius;

TEST(OrbitCamera, PitchAndZoomAreClamped) {
  OrbitCamera cam;
  cam.reset({0, 0, 1}, {0, 1, 0});
  cam.look({0.0f, 1e6f});
  EXPECT_EQ(cam.pitch(), kCamPitchMax);
  cam.look({0.0f, -1e6f});
  EXPECT_EQ(cam.pitch(), kCamPitchMin);
  cam.zoom(100.0f);
  EXPECT_EQ(cam.distance(), kCamMinDistance);
  cam.zoom(-100.0f);
  EXPECT_EQ(cam.distance(), kCamMaxDistance);
  cam.zoom(1.0f);
  EXPECT_NEAR(cam.distance(), kCamMaxDistance - kWheelStep, 1e-5f);
}

TEST(OrbitCamera, MouseRightTurnsViewRightAndViewMatrixMatchesBasis) {
  PlanetDensity d = sphereDensity();
  OrbitCamera cam;
  const glm::vec3 up(0, 0, 1), foot = up * kPlanetRadius;
  cam.reset(up, {0, 1, 0});
  cam.update(d, foot, up, kFixedDt);
  glm::vec3 right0 = cam.right();
  glm::vec3 fwd0 = cam.moveForward(up);
  cam.look({100.0f, 0.0f});
  glm::vec3 fwd1 = cam.moveForward(up);
  EXPECT_GT(glm::dot(fwd1 - fwd0, right0), 0.1f);
  EXPECT_NEAR(glm::dot(fwd1, up), 0.0f, 1e-5f);

  cam.update(d, foot, up, kFixedDt);
  // Over the right shoulder: the view is parallel to the arm from the shoulder point, so the head sits
  // left of the crosshair and below it (positive default pitch), and the pivot is the head.
  EXPECT_NEAR(glm::length(cam.target() - (foot + up * kLookHeight)), 0.0f, 1e-4f);
  const glm::vec3 shoulder = cam.target() + cam.moveRight(up) * kCamShoulder;
  EXPECT_GT(glm::dot(glm::normalize(shoulder - cam.position()), cam.forward()), 0.9999f);
  EXPECT_LT(glm::dot(cam.target() - cam.position(), cam.right()), -0.5f * kCamShoulder);
  EXPECT_GT(glm::dot(cam.position() - cam.target(), up), 0.0f);
  // View maps the camera position to the origin and forward to -Z, right to +X, up to +Y.
  glm::mat4 v = cam.view();
  glm::vec4 o = v * glm::vec4(cam.position(), 1.0f);
  EXPECT_LT(glm::length(glm::vec3(o)), 1e-3f);
  EXPECT_GT(glm::dot(glm::vec3(v * glm::vec4(cam.forward(), 0.0f)), glm::vec3(0, 0, -1)), 0.9999f);
  EXPECT_GT(glm::dot(glm::vec3(v * glm::vec4(cam.right(), 0.0f)), glm::vec3(1, 0, 0)), 0.9999f);
  EXPECT_GT(glm::dot(glm::vec3(v * glm::vec4(cam.up(), 0.0f)), glm::vec3(0, 1, 0)), 0.9999f);
  // Depth [0, 1]: a point on the near plane maps to 0, on the far plane to 1.
  glm::mat4 p = cam.projection(16.0f / 9.0f);
  glm::vec4 n = p * glm::vec4(0, 0, -kCamNear, 1), f = p * glm::vec4(0, 0, -kCamFar, 1);
  EXPECT_NEAR(n.z / n.w, 0.0f, 1e-5f);
  EXPECT_NEAR(f.z / f.w, 1.0f, 1e-5f);
}

TEST(OrbitCamera, PullsInFrontOfAWallAndEasesBackOut) {
  // The astronaut stands at +Z facing +Y; the camera orbits behind (toward -Y). A wall stands 3
  // units behind, taller than the camera.
  const glm::vec3 up(0, 0, 1), foot = up * kPlanetRadius;
  glm::vec3 wallDir = glm::normalize(glm::vec3(0.0f, -3.0f, kPlanetRadius));
  Box wall = radialBox(wallDir, {0, 1, 0}, kPlanetRadius - 1.0f, kPlanetRadius + 12.0f, 0.5f, 6.0f);
  PlanetDensity d(64);
  fillField(d, [wall](glm::vec3 p) { return std::min(sphereSdf(p), wall.sdf(p)); });

  OrbitCamera cam;
  cam.reset(up, {0, 1, 0});
  cam.update(d, foot, up, kFixedDt);
  ASSERT_TRUE(cam.occluded());
  float pulled = cam.actualDistance();
  // Where the wanted arm (from the shoulder point) meets the analytic wall (sphere-traced on the SDF).
  const glm::vec3 from = cam.target() + cam.moveRight(up) * kCamShoulder;
  glm::vec3 back = glm::normalize(cam.position() - from);
  float tWall = 0.0f;
  for (int i = 0; i < 200; ++i)
    tWall += std::max(wall.sdf(from + back * tWall), 1e-4f);
  ASSERT_LT(tWall, kCamDefaultDistance);
  EXPECT_LT(pulled, tWall - 0.5f * kCamCollisionMargin); // in front of the wall
  // ...but no closer than margin + the sphere's rim on the inclined arm + the trilinear blur.
  EXPECT_GT(pulled, tWall - kCamCollisionMargin - kCamProbeRadius - 0.5f);
  EXPECT_GE(cam.headDistance(), kCamHelmetMinDistance);
  EXPECT_FALSE(d.raycast(from, cam.position() - from, cam.actualDistance()).has_value())
      << "terrain still between head and camera";
  EXPECT_GT(d.sampleDensity(cam.position()), 0.0f);
  EXPECT_EQ(cam.distance(), kCamDefaultDistance); // the zoom the player chose is kept

  // Remove the wall: the camera returns outward smoothly, not in one jump.
  fillField(d, [](glm::vec3 p) { return sphereSdf(p); });
  float prev = cam.actualDistance();
  cam.update(d, foot, up, kFixedDt);
  EXPECT_FALSE(cam.occluded());
  EXPECT_GT(cam.actualDistance(), prev);
  EXPECT_LT(cam.actualDistance() - prev, 0.1f * (kCamDefaultDistance - prev));
  for (int i = 0; i < 180; ++i) {
    prev = cam.actualDistance();
    cam.update(d, foot, up, kFixedDt);
    ASSERT_GE(cam.actualDistance(), prev);
  }
  EXPECT_NEAR(cam.actualDistance(), kCamDefaultDistance, 0.01f);
}

// A wall 0.8 behind the head, taller than any camera: the arm cannot get 1.5 units back, so it swings
// up over the head (or round it) instead of collapsing onto the helmet.
TEST(OrbitCamera, NeverComesCloserThanTheMinimumToTheHead) {
  const glm::vec3 up(0, 0, 1), foot = up * kPlanetRadius;
  // 2 units thick (a thinner one falls between the 1-unit density samples), its face 0.8 behind.
  glm::vec3 wallDir = glm::normalize(glm::vec3(0.0f, -1.8f, kPlanetRadius));
  Box wall = radialBox(wallDir, {0, 1, 0}, kPlanetRadius - 1.0f, kPlanetRadius + 14.0f, 1.0f, 8.0f);
  PlanetDensity d(64);
  fillField(d, [wall](glm::vec3 p) { return std::min(sphereSdf(p), wall.sdf(p)); });
  ASSERT_LT(wall.sdf(foot + up * kLookHeight + glm::vec3(0, -1.0f, 0)), 0.0f)
      << "the wall is really right behind";

  OrbitCamera cam;
  cam.reset(up, {0, 1, 0});
  for (int i = 0; i < 30; ++i) {
    cam.update(d, foot, up, kFixedDt);
    ASSERT_GE(cam.headDistance(), kCamHelmetMinDistance - 1e-3f) << "update " << i;
    ASSERT_GT(d.sampleDensity(cam.position()), 0.0f);
  }
  EXPECT_GT(cam.lift() + std::fabs(cam.swing()), 0.05f); // it had to move round the wall
  // Open ground: the swing eases back to the player's pitch.
  fillField(d, [](glm::vec3 p) { return sphereSdf(p); });
  for (int i = 0; i < 600; ++i)
    cam.update(d, foot, up, kFixedDt);
  EXPECT_NEAR(cam.lift(), 0.0f, 1e-3f);
  EXPECT_EQ(cam.swing(), 0.0f);
}

// A brush raised the ground over the astronaut's head (playtest seed 19, walls): every arm from the
// head starts inside terrain. The view rises out of the ground instead of collapsing onto the helmet.
TEST(OrbitCamera, HeadBuriedByRaisedGroundKeepsTheMinimumDistance) {
  const glm::vec3 up(0, 0, 1), foot = up * kPlanetRadius;
  Box mound = radialBox(up, {0, 1, 0}, kPlanetRadius - 1.0f, kPlanetRadius + 2.4f, 2.5f, 2.5f);
  PlanetDensity open = sphereDensity();
  PlanetDensity buried(64);
  fillField(buried, [mound](glm::vec3 p) { return std::min(sphereSdf(p), mound.sdf(p)); });
  ASSERT_LT(buried.sampleDensity(foot + up * kLookHeight), 0.0f) << "the head is really inside";

  for (bool warm : {false, true}) {
    OrbitCamera cam;
    cam.reset(up, {0, 1, 0});
    if (warm)
      for (int i = 0; i < 10; ++i)
        cam.update(open, foot, up, kFixedDt); // a settled view first, then the ground rises
    for (int i = 0; i < 20; ++i) {
      cam.update(buried, foot, up, i == 0 && !warm ? 0.0f : kFixedDt);
      ASSERT_GE(cam.headDistance(), kCamHelmetMinDistance - 1e-3f) << "warm " << warm << " update " << i;
      ASSERT_GT(buried.sampleDensity(cam.position()), 0.0f) << "warm " << warm << " update " << i;
    }
    EXPECT_NEAR(glm::length(cam.helmet() - (foot + up * kLookHeight)), 0.0f, 1e-4f);
  }
}

TEST(OrbitCamera, FadeCurve) {
  EXPECT_EQ(astronautFadeForDistance(kFadeStart + 0.01f), 0.0f);
  EXPECT_EQ(astronautFadeForDistance(10.0f), 0.0f);
  EXPECT_EQ(astronautFadeForDistance(kFadeEnd), 1.0f);
  EXPECT_EQ(astronautFadeForDistance(0.0f), 1.0f);
  float prev = 1.0f;
  for (float x = kFadeEnd; x <= kFadeStart; x += 0.05f) {
    EXPECT_LE(astronautFadeForDistance(x), prev + 1e-6f);
    prev = astronautFadeForDistance(x);
  }
  OrbitCamera cam;
  cam.reset({0, 0, 1}, {0, 1, 0});
  PlanetDensity d = sphereDensity();
  cam.update(d, glm::vec3(0, 0, kPlanetRadius), {0, 0, 1}, kFixedDt);
  EXPECT_EQ(cam.astronautFade(), 0.0f); // the default framing draws the astronaut
}

// Feet snapping over ground that steps +-0.15 every frame: the pivot moves far less.
TEST(OrbitCamera, PivotHeightIsSmoothedOnRoughGround) {
  PlanetDensity d = sphereDensity();
  OrbitCamera cam;
  const glm::vec3 up(0, 0, 1);
  cam.reset(up, {0, 1, 0});
  cam.update(d, up * kPlanetRadius, up, 0.0f);
  float maxStep = 0.0f;
  float prev = glm::length(cam.target());
  for (int i = 0; i < 120; ++i) {
    const float r = kPlanetRadius + (i % 2 == 0 ? 0.15f : -0.15f);
    cam.update(d, up * r, up, kFixedDt);
    const float t = glm::length(cam.target());
    if (i > 10)
      maxStep = std::max(maxStep, std::fabs(t - prev));
    prev = t;
  }
  EXPECT_LT(maxStep, 0.3f * 0.3f); // the foot jumps 0.3 per frame
}

} // namespace
} // namespace terranaut::game
