// PatternScene: the foundation's screenshot scene (compute-written pattern + a rasterised triangle,
// composited by compute into an RGBA8 image). Proves contexts, shaders, FBOs and read-back work.
#pragma once

#include "gl/objects.h"
#include "gl/program.h"
#include "gl/texture.h"
#include "render_graph/gl_backend.h"

#include <memory>

namespace terranaut::passes {

class PatternScene {
public:
  PatternScene(const gl::ShaderLoader& loader, int width, int height);
  void render();                                     // one frame into output()
  const gl::Texture& output() const { return out_; } // RGBA8, sRGB-encoded values

private:
  int w_, h_;
  gl::Program patternProg_, triProg_, compositeProg_;
  gl::Texture pattern_, triangle_, out_;
  gl::Framebuffer fbo_;
  gl::VertexArray vao_;
  std::unique_ptr<render_graph::ImmediateGraph> graph_; // render()'s graph, kept across frames
};

} // namespace terranaut::passes
