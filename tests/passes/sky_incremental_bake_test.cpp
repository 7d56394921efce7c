// DynamicSky incremental re-bake: the lighting's (front) maps stay untouched for every step but the
// last, the finished set equals a whole bake for the same sun, and a request during a bake is queued.
#include "common/gl_test_context.h"
#include "gl/debug_output.h"
#include "passes/dynamic_sky.h"

#include <gtest/gtest.h>

#include <vector>

namespace terranaut::passes {
namespace {

std::vector<float> readCube(GLuint tex, int size, int level = 0) {
  std::vector<float> px(static_cast<size_t>(size) * size * 6 * 4);
  glFinish();
  glGetTextureImage(tex, level, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(px.size() * sizeof(float)),
                    px.data());
  return px;
}

struct Maps {
  std::vector<float> irradiance, prefiltered0, prefiltered2;
  bool operator==(const Maps&) const = default;
};
Maps read(const DynamicSky& sky) {
  const auto& q = sky.quality();
  return {readCube(sky.irradiance(), q.irradianceSize), readCube(sky.prefiltered(), q.prefilteredSize),
          readCube(sky.prefiltered(), q.prefilteredSize >> 2, 2)};
}

DynamicSkyQuality small() {
  DynamicSkyQuality q;
  q.panoramaWidth = 64;
  q.prefilteredSize = 16;
  q.prefilteredMips = 4;
  q.prefilterSamples = 8;
  q.irradianceSize = 8;
  q.brdfSize = 16;
  q.brdfSamples = 16;
  return q;
}

} // namespace

TEST(DynamicSkyIncremental, FrontStaysUntilTheLastStepThenEqualsAWholeBake) {
  REQUIRE_GL();
  const auto& loader = testing::shaderLoader();
  Atmosphere atm(loader);
  atm.setPlanet(20.0f, 12.0f);
  const glm::vec3 pos(0.0f, 21.0f, 0.0f);
  const glm::vec3 sunA = glm::normalize(glm::vec3(0.3f, 1.0f, 0.0f));
  const glm::vec3 sunB = glm::normalize(glm::vec3(-0.8f, 0.4f, 0.2f));

  DynamicSky sky(loader, atm, 0.7f, small());
  sky.bake(sunA, pos);
  const Maps a = read(sky);
  sky.requestBake(sunB, pos);
  ASSERT_TRUE(sky.bakeInProgress());
  EXPECT_EQ(sky.bakeSteps(), 2 + small().prefilteredMips);
  for (int i = 0; i + 1 < sky.bakeSteps(); ++i) {
    EXPECT_FALSE(sky.stepBake());
    if (i == 0)
      sky.requestBake(sunA, pos); // queued behind the running bake
  }
  EXPECT_TRUE(read(sky) == a) << "the lighting's maps changed mid-bake";
  EXPECT_TRUE(sky.stepBake());
  EXPECT_EQ(sky.bakeCount(), 2);

  DynamicSky whole(loader, atm, 0.7f, small());
  whole.bake(sunB, pos);
  const Maps b = read(sky);
  EXPECT_FALSE(b == a);
  EXPECT_TRUE(b == read(whole)) << "incremental and whole bakes differ";

  // The queued request runs next and brings back sun A's maps.
  ASSERT_TRUE(sky.bakeInProgress());
  while (!sky.stepBake()) {
  }
  EXPECT_FALSE(sky.bakeInProgress());
  EXPECT_TRUE(read(sky) == a);
  EXPECT_NO_GL_ERRORS();
}

} // namespace terranaut::passes
