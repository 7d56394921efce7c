// The rasterising passes: G-buffer fill and the cascaded shadow maps. Both walk the registered
// GeometryDrawers and declare the buffers each drawer pulls from (GeometryBufferHandles).
#pragma once
#include "gl/objects.h"
#include "passes/cascades.h"
#include "passes/render_data.h"
#include "render_graph/render_graph.h"

#include <array>
#include <vector>

namespace terranaut::passes {

class GBufferPass {
public:
  GBufferPass();
  // Creates and clears the G-buffer, draws every drawer; publishes GBufferData.
  void addToGraph(rg::RenderGraph& graph, glm::ivec2 size, const std::vector<GeometryDrawer*>& drawers,
                  GLuint viewUbo);

private:
  gl::Framebuffer fbo_;
  gl::VertexArray emptyVao_;
};

class ShadowPass {
public:
  ShadowPass(int resolution, bool polygonOffsetClamp);
  int resolution() const { return resolution_; }
  // One sub-pass per cascade layer (clear + draw); publishes ShadowData.
  // Only the first `count` cascades are drawn (quality presets); the map keeps kCascadeCount layers.
  void addToGraph(rg::RenderGraph& graph, const std::array<Cascade, kCascadeCount>& cascades,
                  const std::vector<GeometryDrawer*>& drawers, int count = kCascadeCount);

private:
  int resolution_;
  bool offsetClamp_;
  std::array<gl::Framebuffer, kCascadeCount> fbos_;
  gl::VertexArray emptyVao_;
};

} // namespace terranaut::passes
