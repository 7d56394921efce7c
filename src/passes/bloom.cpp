// Bloom: the chain as one graph pass per mip level (downsample 0..n-1, upsample n-2..0) and the mix.
// Each pass declares the levels it samples and the level it stores (rg::Subresource::mip), so the
// graph derives the texture-fetch barrier between levels like any other; this file issues none.
#include "passes/bloom.h"

#include "gl/bindings.h"
#include "passes/slots.h"

#include <algorithm>
#include <string>

namespace terranaut::passes {

namespace {
glm::ivec2 levelSize(glm::ivec2 first, int level) {
  return glm::max(first >> level, glm::ivec2(1));
}
// Level 0 keeps the chain's plain name ("Bloom.downsample", "Bloom.upsample"); level n adds ".mipN".
std::string levelPassName(const char* chain, int level) {
  std::string name = std::string("Bloom.") + chain;
  return level == 0 ? name : name + ".mip" + std::to_string(level);
}
} // namespace

Bloom::Bloom(const gl::ShaderLoader& loader, BloomSettings settings)
    : settings_(settings), down_(gl::Program::compute(loader, "post/bloom_down.comp.glsl")),
      down4_(gl::Program::compute(loader, "post/bloom_down.comp.glsl", {"BOX4"})),
      up_(gl::Program::compute(loader, "post/bloom_up.comp.glsl")),
      mix_(gl::Program::compute(loader, "post/bloom_mix.comp.glsl")),
      sampler_({GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR, GL_CLAMP_TO_EDGE}, "bloom.sampler") {}

int Bloom::levelCount(glm::ivec2 size, int maxLevels, int startShift) {
  int n = 0;
  for (glm::ivec2 s = size >> startShift; n < maxLevels && std::min(s.x, s.y) >= 2; s /= 2)
    ++n;
  return std::max(n, 1);
}

BloomData Bloom::add(rg::RenderGraph& graph, rg::TextureHandle hdr) {
  const glm::ivec2 size{graph.desc(hdr).width, graph.desc(hdr).height};
  const int levels = levelCount(size, settings_.maxLevels, settings_.startShift());
  const glm::ivec2 half = glm::max(size >> settings_.startShift(), glm::ivec2(1)); // the first level
  const BloomSettings s = settings_;
  // One block per level: the per-level LODs never change, so steady frames upload nothing.
  while (static_cast<int>(downParams_.size()) < levels)
    downParams_.emplace_back("bloom.downParams");
  while (static_cast<int>(upParams_.size()) < levels)
    upParams_.emplace_back("bloom.upParams");

  // down[0] = filter(hdr), down[n] = filter(down[n - 1]): each level samples only the one before.
  rg::TextureHandle down =
      graph.createTexture("bloom.down", {GL_TEXTURE_2D, GL_RGBA16F, half.x, half.y, 1, levels});
  struct DownData {
    rg::TextureHandle src, down;
  };
  for (int level = 0; level < levels; ++level) {
    const DownData& dn = graph.addPass<DownData>(
        levelPassName("downsample", level),
        [&](rg::PassBuilder& b, DownData& d) {
          d.src = level == 0 ? b.read(hdr, rg::Usage::Sampled)
                             : b.read(down, rg::Usage::Sampled, rg::Subresource::mip(level - 1));
          d.down = b.write(down, rg::Usage::StorageWrite, rg::Subresource::mip(level));
        },
        [this, level, half, s](const DownData& d, rg::PassResources& res) {
          BloomDownParams p;
          p.srcLod = level == 0 ? 0.0f : static_cast<float>(level - 1);
          p.karis = level == 0 && s.karis ? 1 : 0;
          downParams_[static_cast<std::size_t>(level)].update(p);
          const gl::Program& prog = level == 0 && s.quarterStart ? down4_ : down_;
          prog.use();
          gl::ScopedBindings bind;
          bind.texture(slots::kBloomSource, res.texture(d.src), sampler_.id());
          bind.uniformBuffer(slots::kPassBlock, downParams_[static_cast<std::size_t>(level)].id());
          bind.image(slots::kOutImage, res.texture(d.down), GL_WRITE_ONLY, GL_RGBA16F, level);
          const glm::ivec2 ls = levelSize(half, level);
          prog.dispatchCovering(ls.x, ls.y);
        });
    down = dn.down;
  }

  // up[i] = down[i] + tent(up[i + 1]), up[levels - 2] = down[levels - 2] + tent(down[levels - 1]):
  // the finest level ends up holding the sum of them all.
  rg::TextureHandle accumulated = down;
  if (levels > 1) {
    rg::TextureHandle up =
        graph.createTexture("bloom.up", {GL_TEXTURE_2D, GL_RGBA16F, half.x, half.y, 1, levels - 1});
    struct UpData {
      rg::TextureHandle low, base, up;
    };
    for (int level = levels - 2; level >= 0; --level) {
      const bool fromDown = level == levels - 2; // the coarsest level was never accumulated
      const UpData& u = graph.addPass<UpData>(
          levelPassName("upsample", level),
          [&](rg::PassBuilder& b, UpData& d) {
            d.low = fromDown ? b.read(down, rg::Usage::Sampled, rg::Subresource::mip(level + 1))
                             : b.read(up, rg::Usage::Sampled, rg::Subresource::mip(level + 1));
            d.base = b.read(down, rg::Usage::Sampled, rg::Subresource::mip(level));
            d.up = b.write(up, rg::Usage::StorageWrite, rg::Subresource::mip(level));
          },
          [this, level, half](const UpData& d, rg::PassResources& res) {
            BloomUpParams p;
            p.lowLod = static_cast<float>(level + 1);
            p.baseLod = static_cast<float>(level);
            p.hasBase = 1;
            upParams_[static_cast<std::size_t>(level)].update(p);
            up_.use();
            gl::ScopedBindings bind;
            bind.texture(slots::kBloomChain, res.texture(d.base));
            bind.texture(slots::kBloomSource, res.texture(d.low), sampler_.id());
            bind.uniformBuffer(slots::kPassBlock, upParams_[static_cast<std::size_t>(level)].id());
            bind.image(slots::kOutImage, res.texture(d.up), GL_WRITE_ONLY, GL_RGBA16F, level);
            const glm::ivec2 ls = levelSize(half, level);
            up_.dispatchCovering(ls.x, ls.y);
          });
      up = u.up;
    }
    accumulated = up;
  }

  return BloomData{accumulated, s.intensity, 1.0f / static_cast<float>(levels)};
}

rg::TextureHandle Bloom::mix(rg::RenderGraph& graph, rg::TextureHandle hdr, const BloomData& bloom) {
  const glm::ivec2 size{graph.desc(hdr).width, graph.desc(hdr).height};
  struct MixData {
    rg::TextureHandle hdr, bloom, out;
  };
  const MixData& mx = graph.addPass<MixData>(
      "Bloom.mix",
      [&](rg::PassBuilder& b, MixData& d) {
        d.hdr = b.read(hdr, rg::Usage::Sampled);
        d.bloom = b.read(bloom.chain, rg::Usage::Sampled, rg::Subresource::mip(0)); // textureLod 0
        d.out = b.write(b.create("hdr.bloom", {GL_TEXTURE_2D, GL_RGBA16F, size.x, size.y, 1, 1}),
                        rg::Usage::StorageWrite);
      },
      [this, w = BloomMixParams{bloom.intensity, bloom.invLevels, {}}](const MixData& d,
                                                                       rg::PassResources& res) {
        mix_.use();
        gl::ScopedBindings bind;
        bind.texture(slots::kHdr, res.texture(d.hdr));
        bind.texture(slots::kBloomChain, res.texture(d.bloom), sampler_.id());
        mixParams_.update(w);
        bind.uniformBuffer(slots::kPassBlock, mixParams_.id());
        bind.image(slots::kOutImage, res.texture(d.out), GL_WRITE_ONLY, GL_RGBA16F);
        mix_.dispatchCovering(res.desc(d.out).width, res.desc(d.out).height);
      });
  return mx.out;
}

} // namespace terranaut::passes
