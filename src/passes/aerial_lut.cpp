// AerialLut: the froxel LUT pass; the view block (binding 0) is bound by the renderer.
#include "passes/aerial_lut.h"

#include "gl/bindings.h"
#include "passes/atmosphere.h"
#include "passes/slots.h"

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

AerialLutData AerialLut::add(rg::RenderGraph& g, const Atmosphere& atmosphere, const AtmosphereLutData& luts,
                             glm::vec3 cameraPos, float topRadius) {
  struct Data {
    rg::TextureHandle inScatter, transmittance;
  };
  // Any visible point inside the top sphere is nearer than this; past it the medium is empty.
  const float maxDist = glm::length(cameraPos) + topRadius;
  const Data& d = g.addPass<Data>(
      "AerialLut",
      [&](rg::PassBuilder& b, Data& data) {
        b.read(luts.transmittance, rg::Usage::Sampled);
        b.read(luts.multiScat, rg::Usage::Sampled);
        data.inScatter = b.write(g.importTexture("aerialLut.inScatter", inScatter_.desc(), inScatter_.id()),
                                 rg::Usage::StorageWrite);
        data.transmittance =
            b.write(g.importTexture("aerialLut.transmittance", transmittance_.desc(), transmittance_.id()),
                    rg::Usage::StorageWrite);
      },
      [this, &atmosphere, maxDist](const Data& data, rg::PassResources& res) {
        atmosphere.bindShared(0, atmosphere.multiScatLut()); // no sky-view read
        program_.use();
        AerialLutParams p;
        p.maxDist = maxDist;
        params_.update(p);
        gl::ScopedBindings bind;
        bind.uniformBuffer(slots::kPassBlock, params_.id())
            .image(slots::kAerialInScatterImage, res.texture(data.inScatter), GL_WRITE_ONLY, GL_RGBA16F, 0,
                   GL_TRUE)
            .image(slots::kAerialTransmittanceImage, res.texture(data.transmittance), GL_WRITE_ONLY,
                   GL_RGBA16F, 0, GL_TRUE);
        program_.dispatchCovering(kColumns, kColumns);
      });
  return AerialLutData{d.inScatter, d.transmittance, maxDist};
}

} // namespace terranaut::passes
