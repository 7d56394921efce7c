// Taa: temporal anti-aliasing as a PostProcess hook. Reprojects a persistent RGBA16F history pair
// (ping-pong, imported into the graph) with the G-buffer motion, clips it to the current frame's
// YCoCg variance box and blends; the resolved history is published as the new HdrData.
#pragma once
#include "gl/objects.h"
#include "gl/program.h"
#include "gl/texture.h"
#include "passes/render_data.h"
#include "render_graph/render_graph.h"

namespace terranaut::passes {

struct TaaSettings {
  float blend = 0.1f;  // weight of the current frame
  float gamma = 1.0f;  // variance clip box half-size, in standard deviations
  bool clip = true;    // off only to demonstrate ghosting in tests
};

class Taa {
public:
  explicit Taa(const gl::ShaderLoader& loader, TaaSettings settings = {});
  // PostProcess: reads HdrData + GBufferData motion/depth; publishes the resolved HdrData, which IS
  // next frame's history: later passes must write a new texture, never into it in place.
  // Passes through (adds nothing) when in.taa is false, and drops the history then.
  void addToGraph(rg::RenderGraph& graph, const FrameInputs& in, glm::ivec2 size);
  void reset() { historyValid_ = false; } // camera cut / teleport: next frame starts from current
  bool historyValid() const { return historyValid_; }
  TaaSettings& settings() { return settings_; }

private:
  TaaSettings settings_;
  gl::Program resolve_;
  gl::Sampler linear_;
  gl::Texture history_[2];
  int write_ = 0; // history_[write_] is written this frame, the other one read
  glm::ivec2 size_{0};
  bool historyValid_ = false;
};

} // namespace terranaut::passes
