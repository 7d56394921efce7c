// brushGizmoInputs: each game brush kind reaches the renderer as its own look, the stamp with the shape and
// frame planet::stamp uses, the flatten brush with its plane.
#include "app/brush_gizmo.h"

#include <gtest/gtest.h>

namespace terranaut::app {
namespace {

game::BrushHit hitOf(game::BrushKind kind) {
  game::BrushHit h;
  h.valid = true;
  h.position = glm::vec3(0.0f, 0.0f, 21.0f);
  h.radius = 2.5f;
  h.kind = kind;
  return h;
}

TEST(BrushGizmoInputs, SculptKeepsPositionRadiusAndMode) {
  game::BrushHit h = hitOf(game::BrushKind::Sculpt);
  h.mode = game::BrushMode::Carve;
  const passes::BrushInputs b = brushGizmoInputs(h, glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_TRUE(b.visible);
  EXPECT_EQ(b.center, h.position);
  EXPECT_EQ(b.radius, 2.5f);
  EXPECT_TRUE(b.carve);
  EXPECT_EQ(b.look, passes::BrushLook::Sculpt);
  EXPECT_EQ(b.shape, passes::BrushShape::Sphere);
  EXPECT_FALSE(b.plane);
  h.valid = false;
  EXPECT_FALSE(brushGizmoInputs(h, glm::vec3(1.0f, 0.0f, 0.0f)).visible);
}

TEST(BrushGizmoInputs, EachKindHasItsLook) {
  EXPECT_EQ(brushGizmoInputs(hitOf(game::BrushKind::Smooth), {}).look, passes::BrushLook::Smooth);
  EXPECT_EQ(brushGizmoInputs(hitOf(game::BrushKind::Flatten), {}).look, passes::BrushLook::Flatten);
  EXPECT_EQ(brushGizmoInputs(hitOf(game::BrushKind::Stamp), {}).look, passes::BrushLook::Stamp);
}

TEST(BrushGizmoInputs, StampCarriesShapeSizeAndFrame) {
  game::BrushHit h = hitOf(game::BrushKind::Stamp);
  h.shape = planet::StampShape::Cylinder;
  const glm::vec3 aim(1.0f, 0.0f, -0.2f);
  const passes::BrushInputs b = brushGizmoInputs(h, aim);
  EXPECT_EQ(b.shape, passes::BrushShape::Cylinder);
  EXPECT_FLOAT_EQ(b.shapeHalf, 2.5f * game::kStampScale);
  EXPECT_FLOAT_EQ(b.shapeUp.z, 1.0f) << "radial up at the hit";
  EXPECT_EQ(b.shapeForward, aim);
  h.shape = planet::StampShape::Cube;
  EXPECT_EQ(brushGizmoInputs(h, aim).shape, passes::BrushShape::Cube);
}

TEST(BrushGizmoInputs, FlattenPlaneOnlyWhenValid) {
  game::BrushHit h = hitOf(game::BrushKind::Flatten);
  EXPECT_FALSE(brushGizmoInputs(h, {}).plane);
  h.planeValid = true;
  h.planePoint = glm::vec3(0.0f, 0.5f, 20.0f);
  h.planeNormal = glm::vec3(0.0f, 0.0f, 1.0f);
  const passes::BrushInputs b = brushGizmoInputs(h, {});
  EXPECT_TRUE(b.plane);
  EXPECT_EQ(b.planePoint, h.planePoint);
  EXPECT_EQ(b.planeNormal, h.planeNormal);
}

} // namespace
} // namespace terranaut::app
