// Include resolver, define injection and file:line error mapping (the resolver is GL-free; the
// compile-error tests need the headless context).
#include "common/gl_test_context.h"
#include "common/test_paths.h"
#include "gl/buffer.h"
#include "gl/debug_output.h"
#include "gl/program.h"
#include "gl/shader_loader.h"

#include <gtest/gtest.h>

using namespace terranaut;
namespace tt = terranaut::testing;

namespace {
gl::ShaderLoader testLoader() {
  return gl::ShaderLoader(tt::sourceDir() / "tests/data/shaders");
}
int count(const std::string& s, const std::string& needle) {
  int n = 0;
  for (size_t p = s.find(needle); p != std::string::npos; p = s.find(needle, p + 1))
    ++n;
  return n;
}
} // namespace

TEST(ShaderLoader, ResolvesIncludesOncePerShader) {
  auto src = testLoader().load("main.comp.glsl");
  EXPECT_EQ(count(src.text, "const int B_VALUE"), 1) << src.text; // b is included by main and by a
  EXPECT_EQ(count(src.text, "const int A_VALUE"), 1);
  ASSERT_EQ(src.files.size(), 3u);
  EXPECT_EQ(src.files[0], "main.comp.glsl");
  EXPECT_EQ(src.files[1], "inc/a.glsl");
  EXPECT_EQ(src.files[2], "inc/b.glsl");
  EXPECT_EQ(src.text.rfind("#version 450 core", 0), 0u); // #version stays first
}

TEST(ShaderLoader, MissingIncludeNamesIt) {
  try {
    testLoader().load("missing.comp.glsl");
    FAIL() << "expected ShaderError";
  } catch (const gl::ShaderError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("inc/nope.glsl"), std::string::npos) << m;
    EXPECT_NE(m.find("missing.comp.glsl:2"), std::string::npos) << m;
  }
}

TEST(ShaderLoader, MissingFileAndDirectoryAreErrors) {
  EXPECT_THROW(testLoader().load("does_not_exist.glsl"), gl::ShaderError);
  EXPECT_THROW(gl::ShaderLoader("/nonexistent/shader/dir"), gl::ShaderError);
}

TEST(ShaderLoader, DefinesInjectedAfterVersion) {
  auto src = testLoader().load("defines.comp.glsl", {"FEATURE", "FEATURE_VALUE 42"});
  auto v = src.text.find("#version");
  auto d = src.text.find("#define FEATURE 1");
  auto d2 = src.text.find("#define FEATURE_VALUE 42");
  ASSERT_NE(d, std::string::npos);
  ASSERT_NE(d2, std::string::npos);
  EXPECT_LT(v, d);
}

TEST(ShaderLoader, RemapsMesaAndNvidiaLogs) {
  std::vector<std::string> files{"main.glsl", "lib/x.glsl"};
  EXPECT_EQ(gl::remapShaderLog("1:7(12): error: `foo' undeclared", files),
            "lib/x.glsl:7:12: error: `foo' undeclared\n");
  EXPECT_EQ(gl::remapShaderLog("0(3) : error C1008: undefined variable", files),
            "main.glsl:3: error C1008: undefined variable\n");
}

TEST(ShaderProgram, CompileErrorReportsOriginalFileAndLine) {
  REQUIRE_GL();
  try {
    gl::Program::compute(testLoader(), "broken.comp.glsl");
    FAIL() << "expected ShaderError";
  } catch (const gl::ShaderError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("broken.comp.glsl:6"), std::string::npos) << m;
  }
  try {
    gl::Program::compute(testLoader(), "broken_in_include.comp.glsl");
    FAIL() << "expected ShaderError";
  } catch (const gl::ShaderError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("inc/broken_inc.glsl:2"), std::string::npos) << m;
  }
  gl::resetDebugCounts(); // a failed compile is reported through the log, not as a GL error
}

TEST(ShaderProgram, DefinesReachTheShader) {
  REQUIRE_GL();
  auto prog = gl::Program::compute(testLoader(), "defines.comp.glsl", {"FEATURE", "FEATURE_VALUE 42"});
  gl::Buffer out({.size = 4, .flags = GL_DYNAMIC_STORAGE_BIT, .label = "test.out"});
  out.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
  prog.use();
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  int v = 0;
  out.read(&v, 4);
  EXPECT_EQ(v, 42);
  EXPECT_NO_GL_ERRORS();
}
