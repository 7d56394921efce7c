// AutoExposurePass: histogram + metering/adaptation compute passes over the lit HDR. The exposure
// and histogram SSBOs persist across frames and are imported into each frame's graph.
#pragma once
#include "gl/bindings.h"
#include "gl/buffer.h"
#include "gl/program.h"
#include "passes/exposure_reference.h"
#include "passes/pass_params.h"
#include "passes/render_data.h"
#include "render_graph/render_graph.h"

#include <vector>

namespace terranaut::passes {

struct ExposureSettings {
  bool autoExposure = true;
  float fixedExposure = 1.5f;
  float dt = 1.0f / 60.0f;
  MeteringParams metering;
};

class AutoExposurePass {
public:
  explicit AutoExposurePass(const gl::ShaderLoader& loader);
  // Meters hdr into the histogram and adapts the exposure state (both persistent, imported).
  ExposureData add(rg::RenderGraph& graph, rg::TextureHandle hdr, const ExposureSettings& settings);

  // Synchronous read-backs for tests and the HUD on request (they stall: not for every frame).
  ExposureState readState() const;
  std::vector<std::uint32_t> readHistogram() const;
  void reset(float exposure); // next frame adapts from `exposure`

private:
  gl::Program histogramProg_, adaptProg_;
  gl::UniformBlock<AdaptParams> adaptParams_{"exposure.adaptParams"};
  gl::UniformBlock<ExposureHistogramParams> histogramParams_{"exposure.histogramParams"};
  gl::Buffer state_, histogram_;
};

} // namespace terranaut::passes
