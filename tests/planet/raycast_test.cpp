// PlanetDensity::raycast against an analytic sphere field: accuracy from inside and outside the volume,
// misses, and bad input.
#include "planet/planet_density.h"

#include <glm/gtx/component_wise.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace terranaut::planet {
namespace {

const glm::vec3 kCentre(0.37f, -0.21f, 0.13f);
constexpr float kSphereRadius = 24.0f;

// Signed distance to an off-centre sphere (off-centre so no sample sits on a symmetry plane).
void fillSphere(PlanetDensity& d, glm::vec3 centre, float radius) {
  const int n = d.size();
  auto& v = d.mutableData();
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        v[x + n * (y + n * z)] = glm::length(d.worldOf({x, y, z}) - centre) - radius;
  d.markAllDirty();
}

glm::vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<float> g(0.0f, 1.0f);
  for (;;) {
    const glm::vec3 v(g(rng), g(rng), g(rng));
    if (glm::length(v) > 1e-3f)
      return glm::normalize(v);
  }
}

class SphereRaycast : public ::testing::Test {
protected:
  void SetUp() override { fillSphere(d_, kCentre, kSphereRadius); }
  // Radial error of the hit against the analytic sphere, in cells.
  float errorInCells(const RayHit& hit) const {
    return std::abs(glm::length(hit.position - kCentre) - kSphereRadius) / d_.cellSize();
  }
  PlanetDensity d_{128};
};

TEST_F(SphereRaycast, FromOutsideTheVolumeErrIsBelowAHundredthOfACell) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> far(60.0f, 400.0f), inner(0.0f, 0.8f * kSphereRadius);
  float worst = 0.0f;
  for (int i = 0; i < 500; ++i) {
    const glm::vec3 origin = randomUnit(rng) * far(rng);
    ASSERT_GT(glm::compMax(glm::abs(origin)), kVolumeHalfExtent);
    const glm::vec3 target = kCentre + randomUnit(rng) * inner(rng);
    const glm::vec3 dir = target - origin;
    const auto hit = d_.raycast(origin, dir * 3.0f, 1000.0f); // dir need not be unit length
    ASSERT_TRUE(hit.has_value()) << i;
    worst = std::max(worst, errorInCells(*hit));
    EXPECT_NEAR(glm::length(hit->position - origin), hit->distance, 1e-3f);
    const glm::vec3 analytic = glm::normalize(hit->position - kCentre);
    EXPECT_GT(glm::dot(hit->normal, analytic), 0.999f);
    EXPECT_NEAR(glm::length(hit->normal), 1.0f, 1e-5f);
    EXPECT_LT(glm::dot(hit->normal, glm::normalize(dir)), 0.0f); // facing the ray
  }
  EXPECT_LT(worst, 0.01f);
}

TEST_F(SphereRaycast, FromInsideTheVolumeErrIsBelowAHundredthOfACell) {
  std::mt19937 rng(22);
  std::uniform_real_distribution<float> shell(kSphereRadius + 1.0f, kSphereRadius + 6.0f);
  std::uniform_real_distribution<float> inner(0.0f, 0.8f * kSphereRadius);
  float worst = 0.0f;
  for (int i = 0; i < 500; ++i) {
    const glm::vec3 origin = kCentre + randomUnit(rng) * shell(rng);
    ASSERT_LT(glm::compMax(glm::abs(origin)), kVolumeHalfExtent);
    // Aim inside the disc rather than at the rim: grazing crossings are thinner than the half-cell step.
    const glm::vec3 dir = glm::normalize(kCentre + randomUnit(rng) * inner(rng) - origin);
    const auto hit = d_.raycast(origin, dir, 100.0f);
    ASSERT_TRUE(hit.has_value()) << i;
    worst = std::max(worst, errorInCells(*hit));
    EXPECT_LT(std::abs(d_.sampleDensity(hit->position)), 1e-3f);
    EXPECT_LE(hit->distance, glm::length(origin - kCentre));
  }
  EXPECT_LT(worst, 0.01f);
}

TEST_F(SphereRaycast, MissesAndShortRaysReturnNothing) {
  EXPECT_FALSE(d_.raycast({0, 0, 60}, {0, 0, 1}, 100.0f).has_value());   // pointing away
  EXPECT_FALSE(d_.raycast({0, 40, 60}, {0, 0, -1}, 500.0f).has_value()); // passes beside the volume
  EXPECT_FALSE(d_.raycast({0, 0, 60}, {0, 0, -1}, 20.0f).has_value());   // stops before the surface
  EXPECT_FALSE(d_.raycast({0, 30, 0}, {1, 0, 0}, 100.0f).has_value());   // inside, parallel to the surface
  const auto justEnough = d_.raycast({0, 0, 60}, {0, 0, -1}, 60.0f - kSphereRadius - kCentre.z + 0.1f);
  ASSERT_TRUE(justEnough.has_value());
  EXPECT_NEAR(justEnough->position.z,
              kCentre.z +
                  std::sqrt(kSphereRadius * kSphereRadius - glm::dot(glm::vec2(kCentre), glm::vec2(kCentre))),
              0.01f);
}

TEST_F(SphereRaycast, StartingInsideSolidHitsImmediately) {
  const auto hit = d_.raycast(kCentre, {1, 0, 0}, 10.0f);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->distance, 0.0f);
}

TEST_F(SphereRaycast, BadInputReturnsNothing) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(d_.raycast({0, 0, 60}, {0, 0, 0}, 100.0f).has_value());
  EXPECT_FALSE(d_.raycast({0, 0, 60}, {0, 0, 1e-30f}, 100.0f).has_value());
  EXPECT_FALSE(d_.raycast({0, 0, 60}, {nan, 0, -1}, 100.0f).has_value());
  EXPECT_FALSE(d_.raycast({nan, 0, 60}, {0, 0, -1}, 100.0f).has_value());
  EXPECT_FALSE(d_.raycast({0, inf, 60}, {0, 0, -1}, 100.0f).has_value());
  EXPECT_FALSE(d_.raycast({0, 0, 60}, {0, 0, -inf}, 100.0f).has_value());
  EXPECT_FALSE(d_.raycast({0, 0, 60}, {0, 0, -1}, nan).has_value());
  EXPECT_FALSE(d_.raycast({0, 0, 60}, {0, 0, -1}, inf).has_value());
  EXPECT_FALSE(d_.raycast({0, 0, 60}, {0, 0, -1}, 0.0f).has_value());
  EXPECT_FALSE(d_.raycast({0, 0, 60}, {0, 0, -1}, -5.0f).has_value());
  EXPECT_TRUE(d_.raycast({0, 0, 60}, {0, 0, -1}, 100.0f).has_value()); // the same ray, well-formed
}

TEST(PlanetRaycast, GroundsOnTheGeneratedPlanet) {
  PlanetDensity d(64);
  d.generate(3);
  std::mt19937 rng(8);
  for (int i = 0; i < 100; ++i) {
    const glm::vec3 up = randomUnit(rng);
    const auto hit = d.raycast(up * 100.0f, -up, 200.0f);
    ASSERT_TRUE(hit.has_value());
    EXPECT_LT(std::abs(d.sampleDensity(hit->position)), 0.01f);
    EXPECT_GT(glm::dot(hit->normal, up), 0.0f); // gradient points into air, toward the ray
  }
}

} // namespace
} // namespace terranaut::planet
