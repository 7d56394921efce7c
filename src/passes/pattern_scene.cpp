// PatternScene implementation.
#include "passes/pattern_scene.h"

#include "passes/slots.h"
#include "render_graph/render_graph.h"

#include <stdexcept>

namespace terranaut::passes {

namespace rg = render_graph;

PatternScene::PatternScene(const gl::ShaderLoader& loader, int width, int height)
    : w_(width), h_(height), patternProg_(gl::Program::compute(loader, "pattern/pattern.comp.glsl")),
      triProg_(gl::Program::graphics(loader, "pattern/triangle.vert.glsl", "pattern/triangle.frag.glsl")),
      compositeProg_(gl::Program::compute(loader, "pattern/composite.comp.glsl")),
      pattern_({GL_TEXTURE_2D, GL_RGBA16F, width, height}, "pattern.background"),
      triangle_({GL_TEXTURE_2D, GL_RGBA8, width, height}, "pattern.triangle"),
      out_({GL_TEXTURE_2D, GL_RGBA8, width, height}, "pattern.final"), fbo_("pattern.fbo"),
      vao_("pattern.vao"), graph_(std::make_unique<render_graph::ImmediateGraph>()) {
  fbo_.attachColor(0, triangle_.id());
  fbo_.setDrawBuffers({GL_COLOR_ATTACHMENT0});
  if (!fbo_.complete())
    throw std::runtime_error("pattern FBO incomplete");
  pattern_.setFilter(GL_NEAREST, GL_NEAREST);
  triangle_.setFilter(GL_NEAREST, GL_NEAREST);
}

// One frame as a graph of its own: the graph derives the fetch barrier before the composite and the
// present barrier before the caller reads output() back.
void PatternScene::render() {
  graph_->run([this](rg::RenderGraph& g) {
    struct One {
      rg::TextureHandle t;
    };
    const One& pattern = g.addPass<One>(
        "Pattern.compute",
        [&](rg::PassBuilder& b, One& d) {
          d.t = b.write(g.importTexture("pattern.background", pattern_.desc(), pattern_.id()),
                        rg::Usage::StorageWrite);
        },
        [this](const One& d, rg::PassResources& res) {
          patternProg_.use();
          glBindImageTexture(slots::kOutImage, res.texture(d.t), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
          patternProg_.dispatchCovering(w_, h_);
        });
    const One& triangle = g.addPass<One>(
        "Pattern.triangle",
        [&](rg::PassBuilder& b, One& d) {
          d.t = b.write(g.importTexture("pattern.triangle", triangle_.desc(), triangle_.id()),
                        rg::Usage::ColorAttachment); // cleared, then drawn through fbo_
        },
        [this](const One&, rg::PassResources&) {
          const float clear[4] = {0, 0, 0, 0};
          glClearNamedFramebufferfv(fbo_.id(), GL_COLOR, 0, clear);
          glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
          glViewport(0, 0, w_, h_);
          glDisable(GL_DEPTH_TEST);
          triProg_.use();
          glBindVertexArray(vao_.id());
          glDrawArrays(GL_TRIANGLES, 0, 3);
          glBindFramebuffer(GL_FRAMEBUFFER, 0);
        });
    struct CompositeData {
      rg::TextureHandle pattern, triangle, out;
    };
    const CompositeData& c = g.addPass<CompositeData>(
        "Pattern.composite",
        [&](rg::PassBuilder& b, CompositeData& d) {
          d.pattern = b.read(pattern.t, rg::Usage::Sampled);
          d.triangle = b.read(triangle.t, rg::Usage::Sampled);
          d.out = b.write(g.importTexture("pattern.final", out_.desc(), out_.id()), rg::Usage::StorageWrite);
        },
        [this](const CompositeData& d, rg::PassResources& res) {
          compositeProg_.use();
          glBindTextureUnit(slots::kPattern, res.texture(d.pattern));
          glBindTextureUnit(slots::kPatternTriangle, res.texture(d.triangle));
          glBindImageTexture(slots::kOutImage, res.texture(d.out), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
          compositeProg_.dispatchCovering(w_, h_);
        });
    g.present(c.out); // read back or blitted by the caller
  });
}

} // namespace terranaut::passes
