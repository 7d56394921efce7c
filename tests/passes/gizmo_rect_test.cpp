// brushGizmoRect (no GL): the screen rectangle the gizmo dispatch covers holds every projected point of
// the sphere and of the stamp's cube, is the whole target when the brush straddles the camera plane,
// and is empty when the brush is behind the camera or off-screen.
#include "passes/frame_inputs.h"
#include "passes/gizmo_pass.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace terranaut::passes {
namespace {

const glm::ivec2 kSize(448, 252);

glm::mat4 viewProj() {
  const glm::mat4 view =
      glm::lookAt(glm::vec3(0.0f, 0.0f, 10.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  return reverseZPerspective(0.9f, 448.0f / 252.0f, 0.1f) * view;
}

bool inside(const PixelRect& r, const glm::mat4& vp, glm::vec3 p) {
  const glm::vec4 c = vp * glm::vec4(p, 1.0f);
  const glm::vec2 px = (glm::vec2(c) / c.w * 0.5f + 0.5f) * glm::vec2(kSize);
  // Points off the target need not be inside the (clamped) rectangle.
  if (px.x < 0.0f || px.y < 0.0f || px.x >= kSize.x || px.y >= kSize.y)
    return true;
  return px.x >= r.min.x && px.y >= r.min.y && px.x < r.max.x && px.y < r.max.y;
}

TEST(GizmoRect, HoldsEveryPointOfTheSphereAndIsSmallerThanTheTarget) {
  BrushInputs b;
  b.center = glm::vec3(1.5f, -0.5f, 2.0f);
  b.radius = 1.2f;
  const PixelRect r = brushGizmoRect(b, viewProj(), kSize);
  EXPECT_LT((r.max - r.min).x * (r.max - r.min).y, kSize.x * kSize.y / 4);
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j <= 32; ++j) {
      const float phi = 6.2831853f * static_cast<float>(i) / 64.0f,
                  th = 3.1415927f * static_cast<float>(j) / 32.0f;
      const glm::vec3 d(std::sin(th) * std::cos(phi), std::cos(th), std::sin(th) * std::sin(phi));
      EXPECT_TRUE(inside(r, viewProj(), b.center + b.radius * d)) << i << "," << j;
    }
}

TEST(GizmoRect, HoldsTheStampCubeCornersBeyondTheSphere) {
  BrushInputs b;
  b.center = glm::vec3(-2.0f, 1.0f, 0.0f);
  b.radius = 0.5f;
  b.shapeHalf = 1.0f; // corners at sqrt(3) from the centre, far outside the sphere
  const PixelRect r = brushGizmoRect(b, viewProj(), kSize);
  const float k = 0.70710678f;
  for (int i = 0; i < 8; ++i) // a cube rotated 45 degrees about y still has its corners within sqrt(3)
    for (float s : {-1.0f, 1.0f}) {
      const glm::vec3 corner((i & 1 ? 1.0f : -1.0f) * k + s * k, i & 2 ? 1.0f : -1.0f,
                             (i & 4 ? 1.0f : -1.0f) * k);
      EXPECT_TRUE(inside(r, viewProj(), b.center + corner * (1.7320508f / glm::length(corner))));
    }
}

TEST(GizmoRect, WholeTargetWhenTheBrushHoldsTheCameraEmptyWhenOffScreen) {
  BrushInputs b;
  b.center = glm::vec3(0.0f, 0.0f, 9.5f); // the camera at z = 10 is inside
  b.radius = 1.0f;
  const PixelRect all = brushGizmoRect(b, viewProj(), kSize);
  EXPECT_EQ(all.min, glm::ivec2(0));
  EXPECT_EQ(all.max, kSize);
  b.center = glm::vec3(40.0f, 0.0f, 0.0f); // far to the right, in front of the camera
  const PixelRect off = brushGizmoRect(b, viewProj(), kSize);
  EXPECT_TRUE(off.max.x <= off.min.x || off.max.y <= off.min.y);
}

} // namespace
} // namespace terranaut::passes
