// The marching-cubes shaders: syntax-checked by glslangValidator (includes resolved by gl::ShaderLoader), and
// the GLSL layout checked against the C++ mirror in mc_gpu_layout.h.
#include "gl/shader_loader.h"
#include "planet/mc_gpu_layout.h"

#include "common/test_paths.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

namespace terranaut::planet {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& p) {
  std::ifstream f(p);
  EXPECT_TRUE(f.good()) << "cannot read " << p;
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

class McShader : public ::testing::TestWithParam<const char*> {};

TEST_P(McShader, CompilesWithGlslang) {
  std::string probe;
  if (testing::runCommand("command -v glslangValidator", &probe) != 0)
    GTEST_SKIP() << "glslangValidator not installed";
  // The engine's own resolver, so the check sees exactly what the driver will be given.
  const gl::ShaderLoader loader(testing::sourceDir() / "glsl");
  const std::string src = loader.load(std::string("planet/") + GetParam()).text;
  ASSERT_EQ(src.rfind("#version 450 core", 0), 0u) << "the #version line must come first";
  const fs::path out = testing::outputDir() / "planet" / (std::string(GetParam()) + ".resolved.comp");
  fs::create_directories(out.parent_path());
  std::ofstream(out) << src;
  std::string log;
  EXPECT_EQ(testing::runCommand("glslangValidator -S comp '" + out.string() + "'", &log), 0) << log;
}

INSTANTIATE_TEST_SUITE_P(Planet, McShader, ::testing::Values("march.comp.glsl", "write_commands.comp.glsl"));

TEST(McLayout, GlslBindingsMatchTheCppMirror) {
  const std::string layout = readText(testing::sourceDir() / "glsl" / "planet" / "mc_layout.glsl");
  auto bindingOf = [&](const std::string& block) {
    const std::regex re("binding\\s*=\\s*(\\d+)\\)\\s*(uniform|(readonly\\s+|writeonly\\s+)?buffer)\\s+" +
                        block + "\\b");
    std::smatch m;
    EXPECT_TRUE(std::regex_search(layout, m, re)) << block;
    return m.empty() ? -1 : std::stoi(m[1]);
  };
  EXPECT_EQ(bindingOf("MarchParams"), static_cast<int>(gpu::kParamsBinding));
  EXPECT_EQ(bindingOf("DensityBuffer"), static_cast<int>(gpu::kDensityBinding));
  EXPECT_EQ(bindingOf("EdgeTableBuffer"), static_cast<int>(gpu::kEdgeTableBinding));
  EXPECT_EQ(bindingOf("TriTableBuffer"), static_cast<int>(gpu::kTriTableBinding));
  EXPECT_EQ(bindingOf("VertexBuffer"), static_cast<int>(gpu::kVertexBinding));
  EXPECT_EQ(bindingOf("CounterBuffer"), static_cast<int>(gpu::kCounterBinding));
  EXPECT_EQ(bindingOf("CommandBuffer"), static_cast<int>(gpu::kCommandBinding));
  EXPECT_EQ(bindingOf("JobBuffer"), static_cast<int>(gpu::kJobBinding));
  EXPECT_TRUE(std::regex_search(
      layout,
      std::regex(R"(struct ChunkJob \{\s*ivec4 cellMin;[^\n]*\n\s*ivec4 cellMax;[^\n]*\n\s*uvec4 range;)")));
  // The params block's member order and types, as the C++ struct has them.
  EXPECT_TRUE(std::regex_search(
      layout, std::regex(R"(uniform MarchParams \{\s*uvec4 grid;[^\n]*\n\s*vec4 originCell;)")));
  const std::string march = readText(testing::sourceDir() / "glsl" / "planet" / "march.comp.glsl");
  EXPECT_NE(march.find("local_size_x = " + std::to_string(gpu::kLocalSize) +
                       ", local_size_y = " + std::to_string(gpu::kLocalSize) +
                       ", local_size_z = " + std::to_string(gpu::kLocalSize)),
            std::string::npos);
  const std::string commands =
      readText(testing::sourceDir() / "glsl" / "planet" / "write_commands.comp.glsl");
  EXPECT_NE(commands.find("local_size_x = " + std::to_string(gpu::kCommandGroupSize) + ")"),
            std::string::npos);
  const gpu::MarchParams p = gpu::makeMarchParams(64, glm::vec3(-32.0f), 64.0f / 63.0f, 12u, 64u);
  EXPECT_EQ(p.grid, glm::uvec4(64, 63, 12, 64));
}

} // namespace
} // namespace terranaut::planet
