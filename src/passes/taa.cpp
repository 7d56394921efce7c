// Taa: history management (resize, reset, ping-pong) and the single resolve dispatch.
#include "passes/taa.h"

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
        glBindTextureUnit(0, res.texture(data.current));
        glBindTextureUnit(1, res.texture(data.history));
        glBindTextureUnit(2, res.texture(data.motion));
        glBindTextureUnit(3, res.texture(data.depth));
        glBindSampler(1, linear_.id());
        glBindImageTexture(0, res.texture(data.out), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
        glUniform1i(resolve_.uniform("uHistoryValid"), valid ? 1 : 0);
        glUniform1f(resolve_.uniform("uBlend"), s.blend);
        glUniform1f(resolve_.uniform("uGamma"), s.gamma);
        glUniform1i(resolve_.uniform("uClip"), s.clip ? 1 : 0);
        resolve_.dispatchCovering(res.desc(data.out).width, res.desc(data.out).height);
        glBindSampler(1, 0);
      });
  write_ = readIndex;
  historyValid_ = true;
  return d.out;
}

} // namespace terranaut::passes
