// Smooth, flatten and stamp on known fields: what each does inside its footprint, that nothing outside
// it changes, that the dirty box covers every change, and that bad input leaves the field untouched.
#include "planet/brushes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

using namespace terranaut::planet;

namespace {

// Sphere of radius 20 written into every interior sample (outer ring at the border density).
PlanetDensity sphereField(int n = 64) {
  PlanetDensity d(n);
  for (int z = 1; z < n - 1; ++z)
    for (int y = 1; y < n - 1; ++y)
      for (int x = 1; x < n - 1; ++x)
        d.at(x, y, z) = glm::length(d.worldOf({x, y, z})) - kPlanetRadius;
  d.clearDirty();
  return d;
}

// Every sample that differs between a and b lies inside box (and no border sample changed).
void expectChangesInside(const PlanetDensity& a, const PlanetDensity& b, const DirtyBox& box) {
  const int n = a.size();
  int changed = 0;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        if (a.at(x, y, z) == b.at(x, y, z))
          continue;
        ++changed;
        const glm::ivec3 i(x, y, z);
        ASSERT_TRUE(glm::all(glm::greaterThanEqual(i, box.min)) && glm::all(glm::lessThan(i, box.max)))
            << x << "," << y << "," << z;
        ASSERT_TRUE(x > 0 && y > 0 && z > 0 && x < n - 1 && y < n - 1 && z < n - 1);
      }
  EXPECT_GT(changed, 0);
}

float laplacianEnergy(const PlanetDensity& d, glm::vec3 c, float r) {
  double e = 0.0;
  const int n = d.size();
  for (int z = 2; z < n - 2; ++z)
    for (int y = 2; y < n - 2; ++y)
      for (int x = 2; x < n - 2; ++x) {
        if (glm::length(d.worldOf({x, y, z}) - c) > r)
          continue;
        const float l = d.at(x - 1, y, z) + d.at(x + 1, y, z) + d.at(x, y - 1, z) + d.at(x, y + 1, z) +
                        d.at(x, y, z - 1) + d.at(x, y, z + 1) - 6.0f * d.at(x, y, z);
        e += l * l;
      }
  return static_cast<float>(e);
}

} // namespace

TEST(Brushes, SmoothRelaxesNoiseAndKeepsALinearField) {
  PlanetDensity d = sphereField();
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const glm::vec3 c(0.0f, 0.0f, 20.0f);
  for (int z = 1; z < 63; ++z)
    for (int y = 1; y < 63; ++y)
      for (int x = 1; x < 63; ++x)
        if (glm::length(d.worldOf({x, y, z}) - c) < 6.0f)
          d.at(x, y, z) += u(rng);
  const PlanetDensity before = d;
  const float e0 = laplacianEnergy(d, c, 2.0f);
  d.clearDirty();
  ASSERT_TRUE(smoothSphere(d, c, 4.0f, 1.0f));
  ASSERT_TRUE(smoothSphere(d, c, 4.0f, 1.0f));
  EXPECT_LT(laplacianEnergy(d, c, 2.0f), 0.2f * e0);
  expectChangesInside(before, d, d.dirty());
  // Nothing beyond the radius changes.
  const int n = d.size();
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        if (glm::length(d.worldOf({x, y, z}) - c) >= 4.0f) {
          ASSERT_EQ(d.at(x, y, z), before.at(x, y, z));
        }

  // A linear field is its own neighbour mean: smoothing leaves it (to rounding).
  PlanetDensity lin(32);
  for (int z = 0; z < 32; ++z)
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x)
        lin.at(x, y, z) = 0.5f * static_cast<float>(x) - 3.0f;
  const PlanetDensity lin0 = lin;
  ASSERT_TRUE(smoothSphere(lin, lin.worldOf({16, 16, 16}), 6.0f, 1.0f));
  for (int z = 0; z < 32; ++z)
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x)
        ASSERT_NEAR(lin.at(x, y, z), lin0.at(x, y, z), 1e-5f);
}

TEST(Brushes, FlattenPullsTheSurfaceOntoThePlane) {
  PlanetDensity d = sphereField();
  // A bump on the sphere at the north pole (+z), then flatten at the plane through its base.
  ASSERT_TRUE(d.edit({0.0f, 0.0f, 20.0f}, 3.0f, 6.0f));
  const glm::vec3 p0(0.0f, 0.0f, 20.0f), up(0.0f, 0.0f, 1.0f);
  const PlanetDensity before = d;
  d.clearDirty();
  for (int i = 0; i < 30; ++i)
    ASSERT_TRUE(flattenSphere(d, p0, 4.0f, p0, up, 1.0f));
  expectChangesInside(before, d, d.dirty());
  // Within half the radius the falloff weight is >= 0.5 per step, so 30 steps converge: the samples equal
  // the signed distance to the plane, and the surface crossing on the axis sits on it.
  for (int z = 1; z < 63; ++z)
    for (int y = 1; y < 63; ++y)
      for (int x = 1; x < 63; ++x) {
        const glm::vec3 p = d.worldOf({x, y, z});
        if (glm::length(p - p0) < 2.0f) {
          ASSERT_NEAR(d.at(x, y, z), p.z - 20.0f, 1e-4f);
        }
      }
  auto hit = d.raycast({0.0f, 0.0f, 30.0f}, {0.0f, 0.0f, -1.0f}, 20.0f);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->position.z, 20.0f, 0.02f);
  // Before flattening the bump stood well above the plane.
  auto bump = before.raycast({0.0f, 0.0f, 30.0f}, {0.0f, 0.0f, -1.0f}, 20.0f);
  ASSERT_TRUE(bump);
  EXPECT_GT(bump->position.z, 21.0f);
}

TEST(Brushes, StampIsTheUnionOrDifferenceWithTheShape) {
  const glm::vec3 c(0.0f, 0.0f, 20.0f), up(0.0f, 0.0f, 1.0f), fwd(0.0f, 1.0f, 0.0f);
  for (StampShape shape : {StampShape::Cube, StampShape::Cylinder}) {
    for (bool add : {true, false}) {
      PlanetDensity d = sphereField();
      const PlanetDensity before = d;
      ASSERT_TRUE(stamp(d, shape, c, up, fwd, 3.0f, add));
      expectChangesInside(before, d, d.dirty());
      // Inside the box the result is exactly the union / difference; the box holds the whole shape plus a
      // cell, so the surface beyond it is unaffected (only air distances there would differ).
      const DirtyBox box = d.dirty();
      for (int z = box.min.z; z < box.max.z; ++z)
        for (int y = box.min.y; y < box.max.y; ++y)
          for (int x = box.min.x; x < box.max.x; ++x) {
            const float s = stampDistance(shape, d.worldOf({x, y, z}), c, up, fwd, 3.0f);
            const float want = add ? std::min(before.at(x, y, z), s) : std::max(before.at(x, y, z), -s);
            ASSERT_EQ(d.at(x, y, z), want);
            if (glm::all(glm::equal(glm::ivec3(x, y, z), box.min)) || x == box.min.x || x == box.max.x - 1) {
              ASSERT_GT(s, 0.0f) << "the box edge lies outside the shape";
            }
          }
    }
  }
  // The shapes differ where they should: a point near the cube's vertical edge is inside the cube and
  // outside the cylinder of the same size.
  const glm::vec3 corner = c + glm::vec3(2.8f, 2.8f, 0.0f);
  EXPECT_LT(stampDistance(StampShape::Cube, corner, c, up, fwd, 3.0f), 0.0f);
  EXPECT_GT(stampDistance(StampShape::Cylinder, corner, c, up, fwd, 3.0f), 0.0f);
  EXPECT_NEAR(stampDistance(StampShape::Cylinder, c + glm::vec3(0.0f, 0.0f, 5.0f), c, up, fwd, 3.0f), 2.0f,
              1e-5f);
  EXPECT_NEAR(stampDistance(StampShape::Cube, c + glm::vec3(4.0f, 0.0f, 0.0f), c, up, fwd, 3.0f), 1.0f,
              1e-5f);
}

TEST(Brushes, BadInputLeavesTheFieldUntouched) {
  PlanetDensity d = sphereField(32);
  const PlanetDensity before = d;
  const float nan = std::nanf("");
  const glm::vec3 c(0.0f, 0.0f, 20.0f), up(0.0f, 0.0f, 1.0f);
  EXPECT_FALSE(smoothSphere(d, glm::vec3(nan), 3.0f, 1.0f));
  EXPECT_FALSE(smoothSphere(d, c, -1.0f, 1.0f));
  EXPECT_FALSE(flattenSphere(d, c, 3.0f, c, glm::vec3(0.0f), 1.0f));
  EXPECT_FALSE(flattenSphere(d, c, 3.0f, glm::vec3(nan), up, 1.0f));
  EXPECT_FALSE(stamp(d, StampShape::Cube, c, up, up, 2.0f, true)); // forward parallel to up: no frame
  EXPECT_FALSE(stamp(d, StampShape::Cube, c, up, glm::vec3(1, 0, 0), 0.0f, true));
  // Far outside the volume: valid, but nothing to touch.
  EXPECT_TRUE(smoothSphere(d, glm::vec3(1e9f), 3.0f, 1.0f));
  EXPECT_EQ(std::memcmp(d.data().data(), before.data().data(), d.data().size() * 4), 0);
  EXPECT_FALSE(d.isDirty());
}
