// Bloom: the chain as three graph passes (downsample, upsample, mix); the per-level dispatches inside
// a pass are ordered with explicit texture-fetch barriers since they touch levels of one texture.
#include "passes/bloom.h"

#include "gl/bindings.h"
#include "passes/slots.h"

#include <algorithm>

namespace terranaut::passes {

namespace {
glm::ivec2 levelSize(glm::ivec2 half, int level) {
  return glm::max(half >> level, glm::ivec2(1));
}
} // namespace

Bloom::Bloom(const gl::ShaderLoader& loader, BloomSettings settings)
    : settings_(settings), down_(gl::Program::compute(loader, "post/bloom_down.comp.glsl")),
      up_(gl::Program::compute(loader, "post/bloom_up.comp.glsl")),
      mix_(gl::Program::compute(loader, "post/bloom_mix.comp.glsl")),
      sampler_({GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR, GL_CLAMP_TO_EDGE}, "bloom.sampler") {}

int Bloom::levelCount(glm::ivec2 size, int maxLevels) {
  int n = 0;
  for (glm::ivec2 s = size / 2; n < maxLevels && std::min(s.x, s.y) >= 2; s /= 2)
    ++n;
  return std::max(n, 1);
}

rg::TextureHandle Bloom::add(rg::RenderGraph& graph, rg::TextureHandle hdr) {
  const glm::ivec2 size{graph.desc(hdr).width, graph.desc(hdr).height};
  const int levels = levelCount(size, settings_.maxLevels);
  const glm::ivec2 half = glm::max(size / 2, glm::ivec2(1));
  const BloomSettings s = settings_;

  struct DownData {
    rg::TextureHandle hdr, down;
  };
  const DownData& dn = graph.addPass<DownData>(
      "Bloom.downsample",
      [&](rg::PassBuilder& b, DownData& d) {
        d.hdr = b.read(hdr, rg::Usage::Sampled);
        d.down = b.write(b.create("bloom.down", {GL_TEXTURE_2D, GL_RGBA16F, half.x, half.y, 1, levels}),
                         rg::Usage::StorageWrite);
      },
      [this, levels, half, s](const DownData& d, rg::PassResources& res) {
        down_.use();
        gl::ScopedBindings bind;
        for (int level = 0; level < levels; ++level) {
          if (level > 0)
            glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
          bind.texture(slots::kBloomSource, res.texture(level == 0 ? d.hdr : d.down), sampler_.id());
          BloomDownParams p;
          p.srcLod = level == 0 ? 0.0f : static_cast<float>(level - 1);
          p.karis = level == 0 && s.karis ? 1 : 0;
          downParams_.update(p);
          bind.uniformBuffer(slots::kPassBlock, downParams_.id());
          bind.image(slots::kOutImage, res.texture(d.down), GL_WRITE_ONLY, GL_RGBA16F, level);
          const glm::ivec2 ls = levelSize(half, level);
          down_.dispatchCovering(ls.x, ls.y);
        }
      });

  // up[i] = down[i] + tent(up[i + 1]), up[levels - 1] = down[levels - 1]: the finest level sums them all.
  rg::TextureHandle accumulated = dn.down;
  if (levels > 1) {
    struct UpData {
      rg::TextureHandle down, up;
    };
    const UpData& up = graph.addPass<UpData>(
        "Bloom.upsample",
        [&](rg::PassBuilder& b, UpData& d) {
          d.down = b.read(dn.down, rg::Usage::Sampled);
          d.up = b.write(b.create("bloom.up", {GL_TEXTURE_2D, GL_RGBA16F, half.x, half.y, 1, levels - 1}),
                         rg::Usage::StorageWrite);
        },
        [this, levels, half](const UpData& d, rg::PassResources& res) {
          up_.use();
          gl::ScopedBindings bind;
          bind.texture(slots::kBloomChain, res.texture(d.down));
          for (int level = levels - 2; level >= 0; --level) {
            if (level < levels - 2)
              glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
            const bool fromDown = level == levels - 2; // the coarsest level was never accumulated
            bind.texture(slots::kBloomSource, res.texture(fromDown ? d.down : d.up), sampler_.id());
            BloomUpParams p;
            p.lowLod = static_cast<float>(level + 1);
            p.baseLod = static_cast<float>(level);
            p.hasBase = 1;
            upParams_.update(p);
            bind.uniformBuffer(slots::kPassBlock, upParams_.id());
            bind.image(slots::kOutImage, res.texture(d.up), GL_WRITE_ONLY, GL_RGBA16F, level);
            const glm::ivec2 ls = levelSize(half, level);
            up_.dispatchCovering(ls.x, ls.y);
          }
        });
    accumulated = up.up;
  }

  struct MixData {
    rg::TextureHandle hdr, bloom, out;
  };
  const MixData& mx = graph.addPass<MixData>(
      "Bloom.mix",
      [&](rg::PassBuilder& b, MixData& d) {
        d.hdr = b.read(hdr, rg::Usage::Sampled);
        d.bloom = b.read(accumulated, rg::Usage::Sampled);
        d.out = b.write(b.create("hdr.bloom", {GL_TEXTURE_2D, GL_RGBA16F, size.x, size.y, 1, 1}),
                        rg::Usage::StorageWrite);
      },
      [this, levels, s](const MixData& d, rg::PassResources& res) {
        mix_.use();
        gl::ScopedBindings bind;
        bind.texture(slots::kHdr, res.texture(d.hdr));
        bind.texture(slots::kBloomChain, res.texture(d.bloom), sampler_.id());
        BloomMixParams p;
        p.intensity = s.intensity;
        p.invLevels = 1.0f / static_cast<float>(levels);
        mixParams_.update(p);
        bind.uniformBuffer(slots::kPassBlock, mixParams_.id());
        bind.image(slots::kOutImage, res.texture(d.out), GL_WRITE_ONLY, GL_RGBA16F);
        mix_.dispatchCovering(res.desc(d.out).width, res.desc(d.out).height);
      });
  return mx.out;
}

} // namespace terranaut::passes
