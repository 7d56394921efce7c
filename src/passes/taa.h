// Taa: temporal anti-aliasing after the scene is complete. Reprojects a persistent RGBA16F history
// pair (ping-pong, imported into the graph) with the G-buffer motion, clips it to the current frame's
// YCoCg variance box and blends; the resolved history is the new HDR.
#pragma once
#include "gl/bindings.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "gl/texture.h"
#include "passes/pass_params.h"
#include "passes/render_data.h"
#include "render_graph/render_graph.h"

namespace terranaut::passes {

struct TaaSettings {
  float blend = 0.1f; // weight of the current frame
  float gamma = 1.0f; // variance clip box half-size, in standard deviations
  bool clip = true;   // off only to demonstrate ghosting in tests
  // The low preset: the clip box reads the 4 direct neighbours and the centre (a cross) instead of
  // the 3x3 block, the motion is the centre's own (no 3x3 depth dilation to the nearest sample), and
  // the history is one bilinear tap instead of the 5-tap Catmull-Rom: 7 fetches per pixel instead of
  // 25 (glsl/post/taa.comp.glsl).
  bool crossNeighbourhood = false;
};

class Taa {
public:
  explicit Taa(const gl::ShaderLoader& loader, TaaSettings settings = {});
  // Resolves hdr with the G-buffer motion/depth; returns the resolved image, which IS next frame's
  // history: later passes must write a new texture, never into it in place.
  // Returns hdr unchanged (adds nothing) when in.taa is false, and drops the history then.
  rg::TextureHandle add(rg::RenderGraph& graph, rg::TextureHandle hdr, const GBufferData& gbuffer,
                        const FrameInputs& in);
  void reset() { historyValid_ = false; } // camera cut / teleport: next frame starts from current
  bool historyValid() const { return historyValid_; }
  TaaSettings& settings() { return settings_; }

private:
  TaaSettings settings_;
  gl::Program resolve_;
  gl::Sampler linear_;
  gl::UniformBlock<TaaParams> params_{"taa.params"};
  gl::Texture history_[2];
  int write_ = 0; // history_[write_] is written this frame, the other one read
  glm::ivec2 size_{0};
  bool historyValid_ = false;
};

} // namespace terranaut::passes
