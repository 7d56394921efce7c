// AerialLut: the aerial-perspective froxel volume of the low preset (AtmosphereQuality::aerialLut).
// One small compute pass per frame fills two 32^3 RGBA16F volumes (in-scatter, transmittance; screen
// x, y and a quadratic distance) from the camera (glsl/sky/aerial_lut.comp.glsl); the deferred lighting
// applies them per pixel (AERIAL_LUT in glsl/lighting/deferred.comp.glsl), so the per-pixel
// AerialPerspective march (9.5 ms of CPU per frame at 448x252 on llvmpipe) and its full-screen
// read-modify-write pass do not run.
#pragma once
#include "gl/bindings.h"
#include "gl/program.h"
#include "gl/texture.h"
#include "passes/pass_params.h"
#include "passes/render_data.h"
#include "render_graph/render_graph.h"

#include <glm/glm.hpp>

namespace terranaut::passes {

class Atmosphere;

class AerialLut {
public:
  static constexpr int kColumns = 32, kSlices = 32;
  explicit AerialLut(const gl::ShaderLoader& loader);
  // The LUT pass (after Atmosphere::addSkyPass, which keeps the atmosphere's own LUTs current) for the
  // camera at cameraPos; topRadius: the atmosphere's outer radius (the last slice reaches past it).
  // luts: this frame's atmosphere LUT handles (addSkyPass's lutsOut).
  AerialLutData add(rg::RenderGraph& graph, const Atmosphere& atmosphere, const AtmosphereLutData& luts,
                    glm::vec3 cameraPos, float topRadius);

private:
  gl::Program program_;
  gl::Texture inScatter_, transmittance_;
  gl::UniformBlock<AerialLutParams> params_{"aerialLut.params"};
};

} // namespace terranaut::passes
