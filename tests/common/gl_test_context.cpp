// The shared headless test context (lives for the whole test binary).
#include "common/gl_test_context.h"

#include "common/test_paths.h"
#include "gl/debug_output.h"
#include "gl/gl.h"

#include <cstdlib>
#include <memory>

namespace terranaut::testing {

GlTestEnv* glEnv() {
  static std::unique_ptr<platform::GlContext> ctx;
  static GlTestEnv env;
  static bool tried = false;
  if (!tried) {
    tried = true;
    // Every graph a GL test executes runs under the bind check (src/render_graph/bind_check.h):
    // a pass binding a graph resource it did not declare fails the test. 0 in the caller's
    // environment turns it off.
    setenv("TERRANAUT_GRAPH_GUARD", "1", 0);
    platform::ContextRequest req;
    req.headless = true;
    req.size = {256, 256};
    const char* b = std::getenv("TERRANAUT_TEST_BACKEND");
    std::string want = b ? b : "egl";
    platform::ContextError err;
    req.backend = want == "osmesa" ? platform::Backend::OSMesa : platform::Backend::Egl;
    ctx = platform::createContext(req, err);
    if (!ctx && req.backend == platform::Backend::Egl) {
      req.backend = platform::Backend::OSMesa;
      ctx = platform::createContext(req, err);
    }
    if (ctx) {
      gl::installDebugOutput();
      env.context = ctx.get();
      env.caps = gl::queryCaps();
      env.backend = platform::backendName(ctx->backend());
    }
  }
  return env.context ? &env : nullptr;
}

const gl::ShaderLoader& shaderLoader() {
  static gl::ShaderLoader loader(sourceDir() / "glsl");
  return loader;
}

std::string rendererTag() {
  auto* e = glEnv();
  return e ? e->caps.renderer + " | " + e->caps.version : "none";
}

} // namespace terranaut::testing
