// The preset table: names round-trip, the software default, low does strictly less work than high
// per pass, TAA-era invariants, and fewer cascades cover the same shadow distance.
#include "passes/cascades.h"
#include "passes/quality.h"

#include <gtest/gtest.h>

using namespace terranaut::passes;

TEST(QualityPresets, NamesDefaultsAndDescriptions) {
  for (Quality q : {Quality::Low, Quality::Medium, Quality::High})
    EXPECT_EQ(parseQuality(qualityName(q)), q);
  EXPECT_FALSE(parseQuality("ultra").has_value());
  EXPECT_EQ(defaultQuality(std::nullopt, true), Quality::Low);
  EXPECT_EQ(defaultQuality(std::nullopt, false), Quality::High);
  EXPECT_EQ(defaultQuality(Quality::Medium, true), Quality::Medium);
  EXPECT_EQ(describeQuality(qualitySettings(Quality::Low)).front(),
            "Shadows: 1 cascade fitted to the planet, 1-tap PCF, up to 1024 px");
}

TEST(QualityPresets, LowIsCheaperThanMediumIsCheaperThanHigh) {
  const QualitySettings l = qualitySettings(Quality::Low), m = qualitySettings(Quality::Medium),
                        h = qualitySettings(Quality::High);
  EXPECT_LT(l.shadowCascades, m.shadowCascades);
  EXPECT_LT(m.shadowCascades, h.shadowCascades);
  EXPECT_EQ(h.shadowCascades, kCascadeCount);
  EXPECT_LT(l.shadowPcfSide, h.shadowPcfSide);
  EXPECT_FALSE(l.gtao);
  EXPECT_TRUE(m.gtao && h.gtao);
  EXPECT_LT(m.gtaoSettings.slices * m.gtaoSettings.steps, h.gtaoSettings.slices * h.gtaoSettings.steps);
  EXPECT_GT(l.clouds.downscale(), h.clouds.downscale());
  EXPECT_LT(l.clouds.maxSteps, m.clouds.maxSteps);
  EXPECT_LT(m.clouds.maxSteps, h.clouds.maxSteps);
  EXPECT_LT(l.atmosphere.aerialSteps, m.atmosphere.aerialSteps);
  EXPECT_LT(m.atmosphere.aerialSteps, h.atmosphere.aerialSteps);
  EXPECT_LT(l.bloom.maxLevels, h.bloom.maxLevels);
  EXPECT_LT(l.sky.panoramaWidth * l.sky.prefilterSamples, h.sky.panoramaWidth * h.sky.prefilterSamples);
}

TEST(QualityPresets, FewerCascadesCoverTheSameDistance) {
  CascadeParams p;
  for (int count = 1; count <= kCascadeCount; ++count) {
    p.count = count;
    const auto s = cascadeSplits(0.1f, p.shadowDistance, p.lambda, count);
    EXPECT_FLOAT_EQ(s[static_cast<std::size_t>(count - 1)], p.shadowDistance);
    for (int i = count; i < kCascadeCount; ++i)
      EXPECT_EQ(s[static_cast<std::size_t>(i)], 0.0f);
    const auto c = computeCascades(CascadeCamera{}, {0.0f, 1.0f, 0.0f}, p);
    EXPECT_GT(c[static_cast<std::size_t>(count - 1)].sphereRadius, 0.0f);
    const ShadowUniforms u = packShadowUniforms(c, {0.0f, 1.0f, 0.0f}, 1024, true, count);
    EXPECT_EQ(u.params.w, static_cast<float>(count));
  }
}
