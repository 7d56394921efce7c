// Bloom: threshold-free, energy-conserving bloom (Jimenez, "Next Generation Post Processing in Call of
// Duty: Advanced Warfare", 2014) after TAA: 13-tap downsample chain to ~1/32
// res (Karis average on the first mip), 3x3 tent upsample-and-accumulate; the lerp into the HDR is
// done by the composite (glsl/post/bloom_mix.glsl), or by Bloom.mix for the debug views.
#pragma once
#include "gl/bindings.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "passes/pass_params.h"
#include "passes/render_data.h"
#include "render_graph/render_graph.h"

#include <vector>

namespace terranaut::passes {

struct BloomSettings {
  float intensity = 0.04f; // lerp weight of the bloom image (1 = bloom only)
  int maxLevels = 5;       // 1/2 .. 1/32 of the render size
  bool karis = true;       // partial Karis average on the first downsample (firefly suppression)
  // The chain starts at 1/4 of the render size instead of 1/2, its first level a 4x4 box of the HDR
  // (four bilinear taps, each a 2x2 box, Karis-weighted; glsl/post/bloom_down.comp.glsl BOX4):
  // a quarter of the first level's texels at 4 taps instead of 13 (quality low, llvmpipe).
  bool quarterStart = false;
  int startShift() const { return quarterStart ? 2 : 1; } // the first level is size >> startShift
};

class Bloom {
public:
  explicit Bloom(const gl::ShaderLoader& loader, BloomSettings settings = {});
  // Reads hdr, returns the accumulated chain (half its size, a quarter with quarterStart) and the mix
  // weights.
  BloomData add(rg::RenderGraph& graph, rg::TextureHandle hdr);
  // The Bloom.mix pass: a new HDR texture of hdr's size with the bloom mixed in (the debug views, and
  // the tests' reference for the composite's fold).
  rg::TextureHandle mix(rg::RenderGraph& graph, rg::TextureHandle hdr, const BloomData& bloom);
  BloomSettings& settings() { return settings_; }
  // Levels of the chain for a render size: halvings from 1/2 (1/4: startShift 2) while both sides stay >= 2.
  static int levelCount(glm::ivec2 size, int maxLevels, int startShift = 1);

private:
  BloomSettings settings_;
  gl::Program down_, down4_, up_, mix_;                       // down4_: the quarterStart first level
  std::vector<gl::UniformBlock<BloomDownParams>> downParams_; // one per level
  std::vector<gl::UniformBlock<BloomUpParams>> upParams_;
  gl::UniformBlock<BloomMixParams> mixParams_{"bloom.mixParams"};
  gl::Sampler sampler_;
};

} // namespace terranaut::passes
