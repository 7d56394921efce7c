// AerialLut: the froxel LUT pass; the view block (binding 0) is bound by the renderer.
#include "passes/aerial_lut.h"

#include "passes/atmosphere.h"

namespace terranaut::passes {

namespace {
rg::TextureDesc volumeDesc() {
  return {GL_TEXTURE_3D, GL_RGBA16F, AerialLut::kColumns, AerialLut::kColumns, AerialLut::kSlices, 1};
}
} // namespace

AerialLut::AerialLut(const gl::ShaderLoader& loader)
    : program_(gl::Program::compute(loader, "sky/aerial_lut.comp.glsl")),
      inScatter_(volumeDesc(), "aerialLut.inScatter"),
      transmittance_(volumeDesc(), "aerialLut.transmittance") {}

AerialLutData AerialLut::add(rg::RenderGraph& g, const Atmosphere& atmosphere, glm::vec3 cameraPos,
                             float topRadius) {
  struct Data {
    rg::TextureHandle inScatter, transmittance;
  };
  auto trans = g.importTexture(
      "atmosphere.transmittance",
      {GL_TEXTURE_2D, GL_RGBA16F, Atmosphere::kTransmittanceW, Atmosphere::kTransmittanceH, 1, 1},
      atmosphere.transmittanceLut());
  auto ms = g.importTexture(
      "atmosphere.multiScattering",
      {GL_TEXTURE_2D, GL_RGBA16F, Atmosphere::kMultiScatSize, Atmosphere::kMultiScatSize, 1, 1},
      atmosphere.multiScatLut());
  // Any visible point inside the top sphere is nearer than this; past it the medium is empty.
  const float maxDist = glm::length(cameraPos) + topRadius;
  const Data& d = g.addPass<Data>(
      "AerialLut",
      [&](rg::PassBuilder& b, Data& data) {
        b.read(trans, rg::Usage::Sampled);
        b.read(ms, rg::Usage::Sampled);
        data.inScatter = b.write(g.importTexture("aerialLut.inScatter", inScatter_.desc(), inScatter_.id()),
                                 rg::Usage::StorageWrite);
        data.transmittance =
            b.write(g.importTexture("aerialLut.transmittance", transmittance_.desc(), transmittance_.id()),
                    rg::Usage::StorageWrite);
      },
      [this, &atmosphere, maxDist](const Data& data, rg::PassResources& res) {
        atmosphere.bindShared(atmosphere.skyViewLut());
        program_.use();
        glUniform1f(program_.uniform("uMaxDist"), maxDist);
        glBindImageTexture(0, res.texture(data.inScatter), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
        glBindImageTexture(1, res.texture(data.transmittance), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
        program_.dispatchCovering(kColumns, kColumns);
      });
  return AerialLutData{d.inScatter, d.transmittance, maxDist};
}

} // namespace terranaut::passes
