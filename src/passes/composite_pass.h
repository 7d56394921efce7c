// CompositePass: the last pass of the frame, exposure x HDR -> tonemap -> sRGB into the imported
// RGBA8 output; or, for --view, the debug-view pass that shows one intermediate instead.
#pragma once
#include "gl/objects.h"
#include "gl/program.h"
#include "passes/render_data.h"
#include "render_graph/render_graph.h"

namespace terranaut::passes {

class CompositePass {
public:
  explicit CompositePass(const gl::ShaderLoader& loader);
  // Reads HdrData + ExposureData (Final) or the view's inputs; writes `output` (imported, RGBA8).
  void addToGraph(rg::RenderGraph& graph, DebugView view, rg::TextureHandle output, glm::vec3 skyColor,
                  float litExposure);

private:
  void addComposite(rg::RenderGraph& graph, rg::TextureHandle output);
  void addDebugView(rg::RenderGraph& graph, DebugView view, rg::TextureHandle output, glm::vec3 skyColor,
                    float litExposure);
  gl::Program composite_, debug_;
  gl::Sampler shadowSampler_, linearSampler_;
};

} // namespace terranaut::passes
