// ShadingPass: the low preset's merged full-screen pass (glsl/lighting/shading.comp.glsl). On llvmpipe a
// full-screen compute pass costs about 18 ns per pixel whatever it does, so the sky, the deferred
// lighting (with the froxel aerial perspective), the brush gizmo and the cloud composite, four passes
// and three HDR round trips in the other presets, run here as one dispatch that writes every HDR pixel.
// The cloud march runs before it (it reads depth, the LUTs and the noise, not the HDR). A second image
// keeps the lit HDR before gizmo and clouds, which the exposure meters as before. Every function body
// is the separate passes' own GLSL (#included), so the two paths render the same image
// (tests/passes/shading_test.cpp).
#pragma once
#include "gl/bindings.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "gl/texture.h"
#include "passes/clouds.h"
#include "passes/lighting_pass.h"
#include "passes/pass_params.h"
#include "passes/render_data.h"
#include "render_graph/render_graph.h"

#include <glm/glm.hpp>

#include <optional>

namespace terranaut::passes {

class ShadingPass {
public:
  // pcfSide, cascadeCount, whiteAo: as DeferredLightingPass's (the aerial LUT is always on here);
  // lighting declares and binds the lighting's inputs (its samplers) and must outlive this object.
  ShadingPass(const gl::ShaderLoader& loader, const DeferredLightingPass& lighting, int pcfSide,
              int cascadeCount, bool whiteAo);

  struct Inputs {
    GBufferData gbuffer;
    ShadowData shadow;
    AoData ao;
    IblData ibl;
    CloudShadowData cloudShadow;
    AerialLutData aerial;                   // required (AerialLut::add)
    AtmosphereLutData skyLuts;              // Atmosphere::addFrameLuts: transmittance + sky view are read
    std::optional<CloudOverlayData> clouds; // PlanetClouds::addMarch; nullopt: no clouds this frame
    BrushGizmoParams gizmo;                 // brushGizmoParams(); the default draws no gizmo
    GLuint atmosphereBlock = 0;             // Atmosphere::uniformBuffer()
  };
  struct Outputs {
    rg::TextureHandle hdr; // sky + lighting + gizmo + clouds: the separate passes' f.hdrScene
    rg::TextureHandle lit; // sky + lighting: their f.hdrLit (what the exposure meters)
  };
  // Creates both RGBA16F images at size (every pixel written: no clear) and adds the "Shading" pass.
  Outputs add(rg::RenderGraph& graph, glm::ivec2 size, const Inputs& in);

private:
  const DeferredLightingPass& lighting_;
  gl::Program program_;
  gl::Texture noOverlay_; // 1x1 zero overlay for frames without clouds
  gl::UniformBlock<LightingParams> params_{"shading.lightingParams"};
  gl::UniformBlock<BrushGizmoParams> gizmo_{"shading.gizmoParams"};
};

} // namespace terranaut::passes
