// AutoExposurePass: clear + histogram dispatch, then a one-group metering/adaptation dispatch.
#include "passes/exposure_pass.h"

#include "gl/bindings.h"
#include "passes/slots.h"

#include "gl/readback.h"

#include <algorithm>

namespace terranaut::passes {

AutoExposurePass::AutoExposurePass(const gl::ShaderLoader& loader)
    : histogramProg_(gl::Program::compute(loader, "exposure/histogram.comp.glsl")),
      adaptProg_(gl::Program::compute(loader, "exposure/adapt.comp.glsl")),
      state_(gl::BufferDesc{sizeof(ExposureState), GL_DYNAMIC_STORAGE_BIT, nullptr, "exposure.state"}),
      histogram_(gl::BufferDesc{kHistogramBins * sizeof(std::uint32_t), GL_DYNAMIC_STORAGE_BIT, nullptr,
                                "exposure.histogram"}) {
  reset(1.5f);
}

void AutoExposurePass::reset(float exposure) {
  ExposureState s;
  s.exposure = exposure;
  s.target = exposure;
  gl::hostAccessBarrier(); // the adapt dispatch may still be storing into it
  state_.upload(&s, sizeof(s));
}

ExposureData AutoExposurePass::add(rg::RenderGraph& graph, rg::TextureHandle hdr,
                                   const ExposureSettings& settings) {
  // Last frame's histogram and adapt dispatches stored into these with SSBO writes; the graph carried
  // those hazards and derives this frame's barriers from them.
  rg::BufferHandle state = graph.importBuffer("exposure.state", {sizeof(ExposureState)}, state_.id());
  rg::BufferHandle hist = graph.importBuffer("exposure.histogram", {histogram_.size()}, histogram_.id());

  struct HistData {
    rg::TextureHandle hdr;
    rg::BufferHandle hist;
  };
  const HistData& h = graph.addPass<HistData>(
      "Exposure.histogram",
      [&](rg::PassBuilder& b, HistData& d) {
        d.hdr = b.read(hdr, rg::Usage::Sampled);
        // Cleared by a buffer update, then accumulated by atomics in the same pass.
        d.hist = b.write(b.write(hist, rg::Usage::TransferWrite), rg::Usage::SsboWrite);
      },
      [this, stride = std::max(settings.metering.stride, 1)](const HistData& d, rg::PassResources& res) {
        const GLuint buf = res.buffer(d.hist);
        glClearNamedBufferData(buf, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
        histogramProg_.use();
        gl::ScopedBindings bind;
        bind.texture(slots::kHdr, res.texture(d.hdr));
        bind.storageBuffer(slots::kExposureHistogram, buf);
        histogramParams_.update({stride, {}});
        bind.uniformBuffer(slots::kPassBlock, histogramParams_.id());
        const auto& desc = res.desc(d.hdr);
        // The metered grid (every stride-th pixel), kHistogramTexelsPerThread^2 of it per thread.
        const auto perThread = [stride](int n) {
          const int metered = (n + stride - 1) / stride;
          return (metered + kHistogramTexelsPerThread - 1) / kHistogramTexelsPerThread;
        };
        histogramProg_.dispatchCovering(perThread(desc.width), perThread(desc.height));
      });

  struct AdaptData {
    rg::BufferHandle hist, state;
  };
  const float alpha = adaptationAlpha(settings.dt, settings.metering.tau);
  const AdaptData& a = graph.addPass<AdaptData>(
      "Exposure.adapt",
      [&](rg::PassBuilder& b, AdaptData& d) {
        d.hist = b.read(h.hist, rg::Usage::SsboRead);
        d.state = b.write(state, rg::Usage::SsboWrite);
      },
      [this, settings, alpha](const AdaptData& d, rg::PassResources& res) {
        adaptProg_.use();
        gl::ScopedBindings bind;
        const MeteringParams& m = settings.metering;
        adaptParams_.update({m.lowPercentile, m.highPercentile, m.key, m.minExposure, m.maxExposure, alpha,
                             settings.autoExposure ? 1 : 0, settings.fixedExposure});
        bind.uniformBuffer(slots::kPassBlock, adaptParams_.id());
        bind.storageBuffer(slots::kExposureHistogram, res.buffer(d.hist));
        bind.storageBuffer(slots::kExposureState, res.buffer(d.state));
        glDispatchCompute(1, 1, 1);
      });
  return ExposureData{a.state, a.hist};
}

ExposureState AutoExposurePass::readState() const {
  gl::hostAccessBarrier();
  ExposureState s;
  state_.read(&s, sizeof(s));
  return s;
}

std::vector<std::uint32_t> AutoExposurePass::readHistogram() const {
  gl::hostAccessBarrier();
  return histogram_.readAll<std::uint32_t>();
}

} // namespace terranaut::passes
