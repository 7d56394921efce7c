// The brush gizmo per kind on the fixed lighting scene: each kind tints in its own colour, the stamp
// draws its cube / cylinder instead of the sphere, and the flatten brush draws its plane as a disc
// that follows the plane. Zero GL errors. The images land in <test output>/brush_gizmo/ to look at.
#include "lighting_scene.h"

#include "common/test_paths.h"
#include "passes/gizmo_pass.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace terranaut::testing {
namespace {

using passes::BrushInputs;
using passes::BrushLook;
using passes::BrushShape;

const glm::vec3 kCentre(-2.5f, 20.3f, 2.5f); // on the planet, in front of the camera

BrushInputs brush(BrushLook look, bool carve = false) {
  BrushInputs b;
  b.visible = true;
  b.center = kCentre;
  b.radius = 2.0f;
  b.carve = carve;
  b.look = look;
  return b;
}

// Which pixels the gizmo changed against a render without it, and the mean change per channel there.
struct Tint {
  std::vector<bool> mask;
  int changed = 0;
  glm::dvec3 mean{0.0};
};

Tint tintOf(const app::Image& base, const app::Image& img) {
  Tint t;
  t.mask.resize(img.pixelCount());
  glm::dvec3 sum(0.0);
  for (std::size_t i = 0; i < img.pixelCount(); ++i) {
    const glm::ivec3 d(img.rgba[i * 4] - base.rgba[i * 4], img.rgba[i * 4 + 1] - base.rgba[i * 4 + 1],
                       img.rgba[i * 4 + 2] - base.rgba[i * 4 + 2]);
    if (std::abs(d.r) > 2 || std::abs(d.g) > 2 || std::abs(d.b) > 2) {
      t.mask[i] = true;
      ++t.changed;
      sum += glm::dvec3(d);
    }
  }
  if (t.changed > 0)
    t.mean = sum / double(t.changed);
  return t;
}

int differing(const std::vector<bool>& a, const std::vector<bool>& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    n += a[i] != b[i];
  return n;
}

struct GizmoScene {
  LightingScene s;
  app::Image base;
  GizmoScene() {
    s.inputs.taa = false; // each render stands alone: no history blended in
    base = renderWith(BrushInputs{}, "none");
  }
  app::Image renderWith(const BrushInputs& b, const std::string& name) {
    s.inputs.brush = b;
    app::Image img = s.render();
    const std::filesystem::path dir = outputDir() / "brush_gizmo";
    std::filesystem::create_directories(dir);
    app::writePng(dir / (name + ".png"), img);
    return img;
  }
  Tint tint(const BrushInputs& b, const std::string& name) { return tintOf(base, renderWith(b, name)); }
};

TEST(BrushGizmo, EachKindTintsInItsOwnColour) {
  REQUIRE_GL();
  GizmoScene g;
  const Tint add = g.tint(brush(BrushLook::Sculpt), "sculpt_add");
  const Tint carve = g.tint(brush(BrushLook::Sculpt, true), "sculpt_carve");
  const Tint smooth = g.tint(brush(BrushLook::Smooth), "smooth");
  const Tint flatten = g.tint(brush(BrushLook::Flatten), "flatten_no_plane");
  ASSERT_GT(add.changed, 200);
  // The same sphere for the three sphere kinds: only the colour differs (a faint rim pixel may change
  // by less than the threshold in one colour and more in another).
  EXPECT_LT(differing(add.mask, smooth.mask), add.changed / 20);
  EXPECT_LT(differing(add.mask, flatten.mask), add.changed / 20);
  EXPECT_GT(add.mean.g, add.mean.r + 20) << "sculpt add is green";
  EXPECT_GT(add.mean.g, add.mean.b + 20);
  EXPECT_GT(carve.mean.r, carve.mean.g + 20) << "sculpt carve is red";
  EXPECT_GT(smooth.mean.b, smooth.mean.g + 10) << "smooth is blue";
  EXPECT_GT(smooth.mean.g, smooth.mean.r) << "smooth is blue, toward cyan";
  EXPECT_GT(flatten.mean.r, flatten.mean.g + 10) << "flatten is amber";
  EXPECT_GT(flatten.mean.g, flatten.mean.b + 10) << "flatten is amber";
  // Pairwise: smooth is bluer than add, flatten redder than smooth.
  EXPECT_GT(smooth.mean.b - add.mean.b, 20);
  EXPECT_GT(flatten.mean.r - smooth.mean.r, 20);
  EXPECT_NO_GL_ERRORS();
}

TEST(BrushGizmo, StampShowsItsShape) {
  REQUIRE_GL();
  GizmoScene g;
  const Tint sphere = g.tint(brush(BrushLook::Sculpt), "sculpt_add");
  BrushInputs b = brush(BrushLook::Stamp);
  b.shapeHalf = b.radius * 0.6f;
  b.shapeUp = glm::normalize(kCentre);
  b.shapeForward = g.s.inputs.camera.forward;
  b.shape = BrushShape::Cube;
  const Tint cube = g.tint(b, "stamp_cube");
  b.shape = BrushShape::Cylinder;
  const Tint cylinder = g.tint(b, "stamp_cylinder");
  b.carve = true;
  const Tint cylinderCarve = g.tint(b, "stamp_cylinder_carve");
  ASSERT_GT(cube.changed, 100);
  EXPECT_LT(cube.changed, sphere.changed * 3 / 4) << "the cube (half 0.6 r) is drawn, not the sphere";
  EXPECT_GT(differing(cube.mask, cylinder.mask), 20) << "cube and cylinder outlines differ";
  EXPECT_GT(cube.mean.b, cube.mean.g + 20) << "stamp add is violet";
  EXPECT_GT(cube.mean.r, cube.mean.g) << "stamp add is violet";
  EXPECT_LT(differing(cylinder.mask, cylinderCarve.mask), cylinder.changed / 20);
  EXPECT_GT(cylinderCarve.mean.r - cylinder.mean.r, 10) << "stamp carve is pinker";
  // A shape with no size falls back to the sphere.
  b.shapeHalf = 0.0f;
  EXPECT_LT(differing(g.tint(b, "stamp_no_size").mask, sphere.mask), sphere.changed / 20);
  EXPECT_NO_GL_ERRORS();
}

TEST(BrushGizmo, FlattenDrawsItsPlane) {
  REQUIRE_GL();
  GizmoScene g;
  BrushInputs b = brush(BrushLook::Flatten);
  const app::Image plain = g.renderWith(b, "flatten_no_plane");
  b.plane = true;
  b.planeNormal = glm::normalize(kCentre);
  b.planePoint = kCentre; // the preview: through the hit, perpendicular to the radial up
  const Tint disc = tintOf(plain, g.renderWith(b, "flatten_plane"));
  EXPECT_GT(disc.changed, 150) << "the disc shows against the plain flatten sphere";
  EXPECT_GT(disc.mean.b, 5.0) << "the disc is whiter than the amber sphere";
  EXPECT_GT(disc.mean.b, disc.mean.r);
  // Mid-stroke the plane stays where the stroke began: 1.6 units below the centre the cut is a
  // smaller disc (radius 1.2 of 2).
  b.planePoint = kCentre - b.planeNormal * 1.6f;
  const Tint low = tintOf(plain, g.renderWith(b, "flatten_plane_low"));
  EXPECT_GT(low.changed, 20);
  EXPECT_LT(low.changed, disc.changed * 3 / 4);
  // The plane is drawn only for the flatten look.
  BrushInputs s = b;
  s.look = BrushLook::Smooth;
  const app::Image smoothPlain = g.renderWith(brush(BrushLook::Smooth), "smooth");
  EXPECT_EQ(tintOf(smoothPlain, g.renderWith(s, "smooth_with_plane_set")).changed, 0);
  EXPECT_NO_GL_ERRORS();
}

TEST(BrushGizmo, ColoursDifferPerKind) {
  const passes::BrushInputs kinds[] = {brush(BrushLook::Sculpt), brush(BrushLook::Sculpt, true),
                                       brush(BrushLook::Smooth), brush(BrushLook::Flatten),
                                       brush(BrushLook::Stamp),  brush(BrushLook::Stamp, true)};
  for (std::size_t i = 0; i < std::size(kinds); ++i)
    for (std::size_t k = 0; k < i; ++k)
      EXPECT_GT(glm::length(passes::brushGizmoColor(kinds[i]) - passes::brushGizmoColor(kinds[k])), 0.3f)
          << i << " " << k;
}

} // namespace
} // namespace terranaut::testing
