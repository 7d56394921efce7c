// The terrain draw shaders through glslangValidator (stricter than Mesa on some points, closer to what
// the NVIDIA compiler rejects), with includes resolved by the engine's own gl::ShaderLoader.
#include "gl/shader_loader.h"
#include "planet/planet_gpu.h"

#include "common/test_paths.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace terranaut::planet {
namespace {

struct StageCase {
  const char* file;
  const char* stage; // glslangValidator -S
};
void PrintTo(const StageCase& c, std::ostream* os) {
  *os << c.file;
}

class TerrainShader : public ::testing::TestWithParam<StageCase> {};

TEST_P(TerrainShader, CompilesWithGlslang) {
  std::string probe;
  if (testing::runCommand("command -v glslangValidator", &probe) != 0)
    GTEST_SKIP() << "glslangValidator not installed";
  const gl::ShaderLoader loader(testing::sourceDir() / "glsl");
  const std::string src = loader.load(std::string("planet/") + GetParam().file).text;
  ASSERT_EQ(src.rfind("#version 450 core", 0), 0u);
  const std::filesystem::path out =
      testing::outputDir() / "planet" / (std::string(GetParam().file) + ".resolved." + GetParam().stage);
  std::filesystem::create_directories(out.parent_path());
  std::ofstream(out) << src;
  std::string log;
  EXPECT_EQ(testing::runCommand(
                std::string("glslangValidator -S ") + GetParam().stage + " '" + out.string() + "'", &log),
            0)
      << log;
}

INSTANTIATE_TEST_SUITE_P(Planet, TerrainShader,
                         ::testing::Values(StageCase{"terrain_gbuffer.vert.glsl", "vert"},
                                           StageCase{"terrain_gbuffer.frag.glsl", "frag"},
                                           StageCase{"terrain_shadow.vert.glsl", "vert"}));

TEST(TerrainLayout, VertexPullBindingMatchesTheCpp) {
  std::ifstream f(testing::sourceDir() / "glsl" / "planet" / "terrain_layout.glsl");
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_NE(ss.str().find("binding = " + std::to_string(PlanetGpu::kVertexPullBinding) +
                          ") readonly buffer TerrainVertices"),
            std::string::npos);
}

} // namespace
} // namespace terranaut::planet
