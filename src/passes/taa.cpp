// Taa: history management (resize, reset, ping-pong) and the single resolve dispatch.
#include "passes/taa.h"

#include "gl/bindings.h"
#include "passes/slots.h"

namespace terranaut::passes {

Taa::Taa(const gl::ShaderLoader& loader, TaaSettings settings)
    : settings_(settings),
      resolve_(settings.crossNeighbourhood ? gl::Program::compute(loader, "post/taa.comp.glsl", {"TAA_CROSS"})
                                           : gl::Program::compute(loader, "post/taa.comp.glsl")),
      linear_({GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE}, "taa.linear") {}

rg::TextureHandle Taa::add(rg::RenderGraph& graph, rg::TextureHandle hdr, const GBufferData& g,
                           const FrameInputs& in) {
  if (!in.taa) {
    historyValid_ = false; // re-enabling must not resurrect a stale image
    return hdr;
  }
  const glm::ivec2 size{graph.desc(hdr).width, graph.desc(hdr).height};
  if (size != size_) {
    const rg::TextureDesc desc{GL_TEXTURE_2D, GL_RGBA16F, size.x, size.y, 1, 1};
    history_[0] = gl::Texture(desc, "taa.history0");
    history_[1] = gl::Texture(desc, "taa.history1");
    size_ = size;
    historyValid_ = false;
  }
  const int readIndex = 1 - write_;
  const rg::TextureDesc& desc = history_[0].desc();

  struct Data {
    rg::TextureHandle current, history, motion, depth, out;
  };
  const Data& d = graph.addPass<Data>(
      "TAA",
      [&](rg::PassBuilder& b, Data& data) {
        data.current = b.read(hdr, rg::Usage::Sampled);
        // Last frame's image stores into it: the graph carried them and barriers the fetch.
        data.history =
            b.read(graph.importTexture("taa.historyIn", desc, history_[readIndex].id()), rg::Usage::Sampled);
        data.motion = b.read(g.motion, rg::Usage::Sampled);
        data.depth = b.read(g.depth, rg::Usage::Sampled);
        data.out = b.write(graph.importTexture("taa.historyOut", desc, history_[write_].id()),
                           rg::Usage::StorageWrite);
      },
      [this, valid = historyValid_, s = settings_](const Data& data, rg::PassResources& res) {
        resolve_.use();
        gl::ScopedBindings bind;
        bind.texture(slots::kTaaCurrent, res.texture(data.current));
        bind.texture(slots::kTaaHistory, res.texture(data.history), linear_.id());
        bind.texture(slots::kMotion, res.texture(data.motion));
        bind.texture(slots::kDepth, res.texture(data.depth));
        bind.image(slots::kOutImage, res.texture(data.out), GL_WRITE_ONLY, GL_RGBA16F);
        params_.update({valid ? 1 : 0, s.blend, s.gamma, s.clip ? 1 : 0});
        bind.uniformBuffer(slots::kPassBlock, params_.id());
        resolve_.dispatchCovering(res.desc(data.out).width, res.desc(data.out).height);
      });
  write_ = readIndex;
  historyValid_ = true;
  return d.out;
}

} // namespace terranaut::passes
