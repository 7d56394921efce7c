// Gtao: ground-truth ambient occlusion (Jimenez et al. 2016) after the G-buffer: half-res horizon
// search over the G-buffer depth + normal, depth-aware 4x4 denoise, depth-aware upsample -> AoData.
#pragma once
#include "gl/bindings.h"
#include "gl/program.h"
#include "passes/pass_params.h"
#include "passes/render_data.h"
#include "render_graph/render_graph.h"

namespace terranaut::passes {

struct GtaoSettings {
  int slices = 2;                 // directions per pixel (x16 rotations across the denoise window)
  int steps = 8;                  // horizon samples per side of each slice
  float radius = 1.5f;            // world units
  float falloff = 0.6f;           // fraction of the radius over which far samples fade out
  float maxRadiusFraction = 0.1f; // cap on the projected radius, fraction of the render height
  float power = 1.0f;             // visibility^power (artistic contrast; 1 = physically based)
  float depthTolerance = 0.1f;    // relative view-distance difference the filters treat as an edge
  bool temporalNoise = false;     // rotate the noise per frame (only worth it when TAA accumulates)

  // 0 = low (1x4), 1 = medium (2x4), 2 = high (2x8, the default), 3 = ultra (3x12).
  static GtaoSettings forQuality(int quality);
};

class Gtao {
public:
  explicit Gtao(const gl::ShaderLoader& loader, GtaoSettings settings = {});
  // Reads the G-buffer depth + normal; returns AoData (R8, the depth's size).
  AoData add(rg::RenderGraph& graph, const GBufferData& gbuffer, const FrameInputs& in);
  GtaoSettings& settings() { return settings_; }

private:
  GtaoSettings settings_;
  gl::Program horizon_, denoise_, upsample_;
  gl::UniformBlock<GtaoHorizonParams> horizonParams_{"gtao.horizonParams"};
  gl::UniformBlock<GtaoFilterParams> denoiseParams_{"gtao.denoiseParams"},
      upsampleParams_{"gtao.upsampleParams"};
};

} // namespace terranaut::passes
