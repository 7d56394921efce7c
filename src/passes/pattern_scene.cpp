// PatternScene implementation.
#include "passes/pattern_scene.h"

#include "gl/debug_output.h"
#include "passes/slots.h"

#include <stdexcept>

namespace terranaut::passes {

PatternScene::PatternScene(const gl::ShaderLoader& loader, int width, int height)
    : w_(width), h_(height), patternProg_(gl::Program::compute(loader, "pattern/pattern.comp.glsl")),
      triProg_(gl::Program::graphics(loader, "pattern/triangle.vert.glsl", "pattern/triangle.frag.glsl")),
      compositeProg_(gl::Program::compute(loader, "pattern/composite.comp.glsl")),
      pattern_({GL_TEXTURE_2D, GL_RGBA16F, width, height}, "pattern.background"),
      triangle_({GL_TEXTURE_2D, GL_RGBA8, width, height}, "pattern.triangle"),
      out_({GL_TEXTURE_2D, GL_RGBA8, width, height}, "pattern.final"), fbo_("pattern.fbo"),
      vao_("pattern.vao") {
  fbo_.attachColor(0, triangle_.id());
  fbo_.setDrawBuffers({GL_COLOR_ATTACHMENT0});
  if (!fbo_.complete())
    throw std::runtime_error("pattern FBO incomplete");
  pattern_.setFilter(GL_NEAREST, GL_NEAREST);
  triangle_.setFilter(GL_NEAREST, GL_NEAREST);
}

void PatternScene::render() {
  {
    gl::ScopedDebugGroup g("Pattern.compute");
    patternProg_.use();
    glBindImageTexture(slots::kOutImage, pattern_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    patternProg_.dispatchCovering(w_, h_);
  }
  {
    gl::ScopedDebugGroup g("Pattern.triangle");
    const float clear[4] = {0, 0, 0, 0};
    glClearNamedFramebufferfv(fbo_.id(), GL_COLOR, 0, clear);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    glViewport(0, 0, w_, h_);
    glDisable(GL_DEPTH_TEST);
    triProg_.use();
    glBindVertexArray(vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  {
    gl::ScopedDebugGroup g("Pattern.composite");
    // Image stores from the first dispatch must be visible to the texel fetches below.
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    compositeProg_.use();
    glBindTextureUnit(slots::kPattern, pattern_.id());
    glBindTextureUnit(slots::kPatternTriangle, triangle_.id());
    glBindImageTexture(slots::kOutImage, out_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
    compositeProg_.dispatchCovering(w_, h_);
    glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT);
  }
}

} // namespace terranaut::passes
