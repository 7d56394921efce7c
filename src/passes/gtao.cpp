// Gtao: three compute passes (horizon search and denoise at half res, upsample at full res).
#include "passes/gtao.h"

#include "gl/bindings.h"
#include "passes/slots.h"

#include <algorithm>

namespace terranaut::passes {

GtaoSettings GtaoSettings::forQuality(int quality) {
  GtaoSettings s;
  const int q = std::clamp(quality, 0, 3);
  constexpr int kSlices[] = {1, 2, 2, 3};
  constexpr int kSteps[] = {4, 4, 8, 12};
  s.slices = kSlices[q];
  s.steps = kSteps[q];
  // The game's scale (issue 16): terrain cells are ~1 unit and its creases and hollows several units
  // wide, the astronaut 1.8 tall; at radius 1.5 and 10% of the screen the AO view was nearly white.
  // A 5-unit radius reaches across a crease and round the feet; the power darkens it enough to read
  // under the sun (the AO only scales the IBL ambient).
  s.radius = 5.0f;
  s.falloff = 0.5f;
  s.maxRadiusFraction = 0.25f;
  s.power = 2.2f;
  return s;
}

Gtao::Gtao(const gl::ShaderLoader& loader, GtaoSettings settings)
    : settings_(settings), horizon_(gl::Program::compute(loader, "gtao/horizon.comp.glsl")),
      denoise_(gl::Program::compute(loader, "gtao/denoise.comp.glsl")),
      upsample_(gl::Program::compute(loader, "gtao/upsample.comp.glsl")) {}

AoData Gtao::add(rg::RenderGraph& graph, const GBufferData& g, const FrameInputs& in) {
  const glm::ivec2 size{graph.desc(g.depth).width, graph.desc(g.depth).height};
  const glm::ivec2 half = (size + 1) / 2;
  const GtaoSettings s = settings_;
  const rg::TextureDesc halfDesc{GL_TEXTURE_2D, GL_RG16F, half.x, half.y, 1, 1};

  struct HorizonData {
    rg::TextureHandle depth, normal, raw;
  };
  const HorizonData& h = graph.addPass<HorizonData>(
      "GTAO.horizon",
      [&](rg::PassBuilder& b, HorizonData& d) {
        d.depth = b.read(g.depth, rg::Usage::Sampled);
        d.normal = b.read(g.normal, rg::Usage::Sampled);
        d.raw = b.write(b.create("gtao.raw", halfDesc), rg::Usage::StorageWrite);
      },
      [this, s, frameNoise = s.temporalNoise && in.taa ? static_cast<int>(in.frame % 16) : 0,
       size](const HorizonData& d, rg::PassResources& res) {
        horizon_.use();
        gl::ScopedBindings bind;
        bind.texture(slots::kDepth, res.texture(d.depth));
        bind.texture(slots::kNormal, res.texture(d.normal));
        bind.image(slots::kOutImage, res.texture(d.raw), GL_WRITE_ONLY, GL_RG16F);
        // XeGTAO's falloff line: weight 1 up to (1 - falloff) * radius, 0 at the radius.
        const float range = std::max(1e-4f, s.falloff * s.radius);
        const float from = s.radius - range;
        GtaoHorizonParams p;
        p.slices = std::max(1, s.slices);
        p.steps = std::max(1, s.steps);
        p.radius = s.radius;
        p.falloffMul = -1.0f / range;
        p.falloffAdd = from / range + 1.0f;
        p.maxRadiusPx = s.maxRadiusFraction * static_cast<float>(size.y);
        p.power = s.power;
        p.frameNoise = frameNoise;
        horizonParams_.update(p);
        bind.uniformBuffer(slots::kPassBlock, horizonParams_.id());
        const auto& desc = res.desc(d.raw);
        horizon_.dispatchCovering(desc.width, desc.height);
      });

  struct DenoiseData {
    rg::TextureHandle raw, out;
  };
  const DenoiseData& dn = graph.addPass<DenoiseData>(
      "GTAO.denoise",
      [&](rg::PassBuilder& b, DenoiseData& d) {
        d.raw = b.read(h.raw, rg::Usage::Sampled);
        d.out = b.write(b.create("gtao.denoised", halfDesc), rg::Usage::StorageWrite);
      },
      [this, s](const DenoiseData& d, rg::PassResources& res) {
        denoise_.use();
        gl::ScopedBindings bind;
        bind.texture(slots::kGtaoHalf, res.texture(d.raw));
        bind.image(slots::kOutImage, res.texture(d.out), GL_WRITE_ONLY, GL_RG16F);
        GtaoFilterParams p;
        p.depthTolerance = s.depthTolerance;
        denoiseParams_.update(p);
        bind.uniformBuffer(slots::kPassBlock, denoiseParams_.id());
        const auto& desc = res.desc(d.out);
        denoise_.dispatchCovering(desc.width, desc.height);
      });

  struct UpsampleData {
    rg::TextureHandle depth, half, ao;
  };
  const UpsampleData& up = graph.addPass<UpsampleData>(
      "GTAO.upsample",
      [&](rg::PassBuilder& b, UpsampleData& d) {
        d.depth = b.read(g.depth, rg::Usage::Sampled);
        d.half = b.read(dn.out, rg::Usage::Sampled);
        d.ao = b.write(b.create("ao", {GL_TEXTURE_2D, GL_R8, size.x, size.y, 1, 1}), rg::Usage::StorageWrite);
      },
      [this, s](const UpsampleData& d, rg::PassResources& res) {
        upsample_.use();
        gl::ScopedBindings bind;
        bind.texture(slots::kDepth, res.texture(d.depth));
        bind.texture(slots::kGtaoHalf, res.texture(d.half));
        bind.image(slots::kOutImage, res.texture(d.ao), GL_WRITE_ONLY, GL_R8);
        GtaoFilterParams p;
        p.depthTolerance = s.depthTolerance;
        upsampleParams_.update(p);
        bind.uniformBuffer(slots::kPassBlock, upsampleParams_.id());
        const auto& desc = res.desc(d.ao);
        upsample_.dispatchCovering(desc.width, desc.height);
      });
  return AoData{up.ao};
}

} // namespace terranaut::passes
