// BrushGizmoPass: one small rasterised draw with alpha blending into the HDR target.
#include "passes/gizmo_pass.h"

namespace terranaut::passes {

BrushGizmoPass::BrushGizmoPass(const gl::ShaderLoader& loader)
    : program_(gl::Program::compute(loader, "gizmo/brush.comp.glsl")) {}

rg::TextureHandle BrushGizmoPass::add(rg::RenderGraph& graph, rg::TextureHandle hdr, rg::TextureHandle depth,
                                      const BrushInputs& brush) {
  struct Data {
    rg::TextureHandle depth, hdr;
  };
  const Data& d = graph.addPass<Data>(
      "BrushGizmo",
      [&](rg::PassBuilder& b, Data& data) {
        data.depth = b.read(depth, rg::Usage::Sampled);
        data.hdr = b.write(hdr, rg::Usage::StorageWrite); // load + store per pixel
      },
      [this, brush](const Data& data, rg::PassResources& res) {
        program_.use();
        const glm::vec3 color = brush.carve ? glm::vec3(1.0f, 0.12f, 0.08f) : glm::vec3(0.15f, 1.0f, 0.2f);
        glUniform4f(program_.uniform("uSphere"), brush.center.x, brush.center.y, brush.center.z, brush.radius);
        glUniform3f(program_.uniform("uColor"), color.x, color.y, color.z);
        glUniform1f(program_.uniform("uAlpha"), 0.3f);
        glBindTextureUnit(0, res.texture(data.depth));
        glBindImageTexture(0, res.texture(data.hdr), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA16F);
        const auto& desc = res.desc(data.hdr);
        program_.dispatchCovering(desc.width, desc.height);
      });
  return d.hdr;
}

} // namespace terranaut::passes
