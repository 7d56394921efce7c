// Headless GL context for tests: one per test binary, created on first use on the backend named by
// $TERRANAUT_TEST_BACKEND (egl by default, falling back to osmesa), with KHR_debug installed.
// GL tests call requireGl() first and expectNoGlErrors() at the end.
#pragma once

#include "gl/caps.h"
#include "gl/shader_loader.h"
#include "platform/gl_context.h"

#include <gtest/gtest.h>

namespace terranaut::testing {

struct GlTestEnv {
  platform::GlContext* context = nullptr;
  gl::GlCaps caps;
  std::string backend;
};

// Returns null (and the test should GTEST_SKIP / FAIL) when no context can be made.
GlTestEnv* glEnv();
const gl::ShaderLoader& shaderLoader();
std::string rendererTag(); // "renderer | version" for golden sidecars

// Usage: REQUIRE_GL(); at the start of a GL test.
#define REQUIRE_GL()                                                                                         \
  do {                                                                                                       \
    if (!::terranaut::testing::glEnv())                                                                      \
      FAIL() << "no headless GL context (egl or osmesa) available";                                          \
    ::terranaut::gl::resetDebugCounts();                                                                     \
  } while (0)

#define EXPECT_NO_GL_ERRORS()                                                                                \
  do {                                                                                                       \
    glFinish();                                                                                              \
    EXPECT_EQ(::terranaut::gl::debugErrorCount(), 0) << ::terranaut::gl::lastDebugError();                   \
  } while (0)

} // namespace terranaut::testing
