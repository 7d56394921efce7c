// CompositePass: the last pass of the frame, (HDR + bloom) x exposure -> tonemap -> sRGB into the
// imported RGBA8 output; or, for --view, the debug-view pass that shows one intermediate instead.
#pragma once
#include "gl/bindings.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "passes/pass_params.h"
#include "passes/render_data.h"
#include "render_graph/render_graph.h"

namespace terranaut::passes {

class CompositePass {
public:
  explicit CompositePass(const gl::ShaderLoader& loader);
  struct Params {
    glm::vec3 skyColor{0.0f}; // debug views: the sky where no sky pass ran
    float litExposure = 1.0f; // --view lit: HDR x this
    bool hasSky = false;      // a sky pass wrote the HDR's depth == 0 pixels: --view sky shows them
  };
  // Final: frame.hdr with frame.bloom mixed in (when valid) x frame.exposure, tonemapped; other views: the
  // intermediate they name. Writes `output` (imported, RGBA8) and returns its new version.
  rg::TextureHandle add(rg::RenderGraph& graph, DebugView view, const FrameResources& frame,
                        rg::TextureHandle output, Params params);

private:
  rg::TextureHandle addComposite(rg::RenderGraph& graph, const FrameResources& frame,
                                 rg::TextureHandle output);
  rg::TextureHandle addDebugView(rg::RenderGraph& graph, DebugView view, const FrameResources& frame,
                                 rg::TextureHandle output, Params params);
  gl::Program composite_, debug_;
  gl::Sampler shadowSampler_, linearSampler_;
  gl::UniformBlock<DebugViewParams> debugParams_{"debugView.params"};
  gl::UniformBlock<BloomMixParams> bloomParams_{"composite.bloomParams"};
};

} // namespace terranaut::passes
