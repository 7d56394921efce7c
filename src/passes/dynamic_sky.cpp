// DynamicSky implementation: panorama, SH9 irradiance, GGX prefilter and BRDF LUT dispatches, each a
// pass of the bake's own graph (bakeGraph_), so this file issues no barrier.
#include "passes/dynamic_sky.h"

#include "gl/bindings.h"
#include "gl/debug_output.h"
#include "passes/slots.h"

#include <algorithm>

namespace terranaut::passes {

namespace rg = render_graph;

namespace {
gl::Texture cube(int size, int mips, const char* label) {
  gl::Texture t({GL_TEXTURE_CUBE_MAP, GL_RGBA16F, size, size, 1, mips}, label);
  t.setFilter(mips > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR, GL_LINEAR);
  t.setWrap(GL_CLAMP_TO_EDGE);
  return t;
}
} // namespace

DynamicSky::DynamicSky(const gl::ShaderLoader& loader, Atmosphere& atmosphere, float bakeExposure,
                       DynamicSkyQuality q)
    : atmosphere_(atmosphere), exposure_(bakeExposure), quality_(q),
      panoramaProg_(gl::Program::compute(loader, "sky/panorama.comp.glsl")),
      shProg_(gl::Program::compute(loader, "sky/sh_project.comp.glsl")),
      irradianceProg_(gl::Program::compute(loader, "sky/irradiance.comp.glsl")),
      prefilterProg_(gl::Program::compute(loader, "sky/prefilter.comp.glsl")),
      brdfProg_(gl::Program::compute(loader, "sky/brdf_lut.comp.glsl")),
      skyView_({GL_TEXTURE_2D, GL_RGBA16F, Atmosphere::kSkyViewW, Atmosphere::kSkyViewH},
               "dynamicSky.skyView"),
      panorama_({GL_TEXTURE_2D, GL_RGBA16F, q.panoramaWidth, q.panoramaWidth / 2, 1,
                 gl::fullMipCount(q.panoramaWidth, q.panoramaWidth / 2)},
                "dynamicSky.panorama"),
      irradiance_{cube(q.irradianceSize, 1, "dynamicSky.irradiance0"),
                  cube(q.irradianceSize, 1, "dynamicSky.irradiance1")},
      prefiltered_{cube(q.prefilteredSize, q.prefilteredMips, "dynamicSky.prefiltered0"),
                   cube(q.prefilteredSize, q.prefilteredMips, "dynamicSky.prefiltered1")},
      brdf_({GL_TEXTURE_2D, GL_RG16F, q.brdfSize, q.brdfSize}, "dynamicSky.brdfLut"),
      sh_({.size = 9 * 16, .flags = 0, .label = "dynamicSky.sh9"}),
      bakeGraph_(std::make_unique<rg::ImmediateGraph>()) {
  skyView_.setFilter(GL_LINEAR, GL_LINEAR);
  skyView_.setWrap(GL_CLAMP_TO_EDGE);
  panorama_.setFilter(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  glTextureParameteri(panorama_.id(), GL_TEXTURE_WRAP_S, GL_REPEAT); // azimuth wraps
  glTextureParameteri(panorama_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  brdf_.setFilter(GL_LINEAR, GL_LINEAR);
  brdf_.setWrap(GL_CLAMP_TO_EDGE);
  computeBrdfLut();
}

void DynamicSky::computeBrdfLut() {
  gl::ScopedDebugGroup group("DynamicSky.brdfLut");
  bakeGraph_->run([this](rg::RenderGraph& g) {
    struct Data {
      rg::TextureHandle lut;
    };
    const auto lut = g.importTexture("ibl.brdfLut", brdf_.desc(), brdf_.id());
    g.addPass<Data>(
        "DynamicSky.brdfLut",
        [&](rg::PassBuilder& b, Data& d) { d.lut = b.write(lut, rg::Usage::StorageWrite); },
        [this](const Data& d, rg::PassResources& res) {
          SkyBakeParams p;
          p.samples = quality_.brdfSamples;
          brdfParams_.update(p);
          brdfProg_.use();
          gl::ScopedBindings bind;
          bind.uniformBuffer(slots::kPassBlock, brdfParams_.id());
          bind.image(slots::kOutImage, res.texture(d.lut), GL_WRITE_ONLY, GL_RG16F);
          brdfProg_.dispatchCovering(quality_.brdfSize, quality_.brdfSize);
        });
  });
}

// One step through the bake's own graph (see the file comment of dynamic_sky.h): the barriers between
// its dispatches are derived from the passes below, and the graph's closing barrier makes the step's
// results visible to the frame (and to the next step, possibly a frame later).
void DynamicSky::runStep(int step, int set, glm::vec3 towardSun, glm::vec3 position, GLuint panorama) {
  if (step == 0)
    atmosphere_.updateLutsIfDirty(); // a graph of its own, closed by a full barrier
  bakeGraph_->run([&](rg::RenderGraph& g) {
    const rg::TextureHandle pano = g.importTexture("dynamicSky.panorama", panorama_.desc(), panorama);
    if (step == 0)
      addPanoramaPasses(g, pano, glm::normalize(towardSun), position);
    else if (step == 1)
      addIrradiancePasses(g, pano, set);
    else
      addPrefilterPass(g, pano, set, step - 2);
  });
}

// Sky view for the bake point, the panorama from it, then the panorama's mips (a transfer).
void DynamicSky::addPanoramaPasses(rg::RenderGraph& g, rg::TextureHandle pano, glm::vec3 sun,
                                   glm::vec3 position) {
  const auto trans =
      g.importTexture("atmosphere.transmittance",
                      {GL_TEXTURE_2D, GL_RGBA16F, Atmosphere::kTransmittanceW, Atmosphere::kTransmittanceH},
                      atmosphere_.transmittanceLut());
  const auto ms =
      g.importTexture("atmosphere.multiScattering",
                      {GL_TEXTURE_2D, GL_RGBA16F, Atmosphere::kMultiScatSize, Atmosphere::kMultiScatSize},
                      atmosphere_.multiScatLut());
  struct One {
    rg::TextureHandle t;
  };
  const One& view = g.addPass<One>(
      "DynamicSky.skyView",
      [&](rg::PassBuilder& b, One& d) {
        b.read(trans, rg::Usage::Sampled);
        b.read(ms, rg::Usage::Sampled);
        d.t = b.write(g.importTexture("dynamicSky.skyView", skyView_.desc(), skyView_.id()),
                      rg::Usage::StorageWrite);
      },
      [this, sun, position](const One& d, rg::PassResources& res) {
        atmosphere_.dispatchSkyView(res.texture(d.t), position, sun);
      });
  const One& panorama = g.addPass<One>(
      "DynamicSky.panorama",
      [&](rg::PassBuilder& b, One& d) {
        b.read(trans, rg::Usage::Sampled);
        b.read(ms, rg::Usage::Sampled); // bound by bindShared (the bind check holds passes to it)
        b.read(view.t, rg::Usage::Sampled);
        d.t = b.write(pano, rg::Usage::StorageWrite, rg::Subresource::mip(0));
      },
      [this, sun, position](const One& d, rg::PassResources& res) {
        atmosphere_.bindShared(skyView_.id(), atmosphere_.multiScatLut());
        SkyBakeParams p;
        p.origin = position;
        p.towardSun = sun;
        p.exposure = exposure_;
        panoramaParams_.update(p);
        panoramaProg_.use();
        gl::ScopedBindings bind;
        bind.uniformBuffer(slots::kPassBlock, panoramaParams_.id());
        bind.image(slots::kOutImage, res.texture(d.t), GL_WRITE_ONLY, GL_RGBA16F);
        panoramaProg_.dispatchCovering(res.desc(d.t).width, res.desc(d.t).height);
      });
  g.addPass<One>(
      "DynamicSky.panoramaMips",
      [&](rg::PassBuilder& b, One& d) {
        b.read(panorama.t, rg::Usage::TransferRead, rg::Subresource::mip(0));
        d.t = b.write(panorama.t, rg::Usage::TransferWrite, {1, rg::Subresource::kAll});
      },
      [](const One& d, rg::PassResources& res) { glGenerateTextureMipmap(res.texture(d.t)); });
}

// SH9 projection of the panorama into the SSBO, then the irradiance cube from it.
void DynamicSky::addIrradiancePasses(rg::RenderGraph& g, rg::TextureHandle pano, int set) {
  struct ShData {
    rg::TextureHandle pano;
    rg::BufferHandle sh;
  };
  const ShData& sh = g.addPass<ShData>(
      "DynamicSky.sh",
      [&](rg::PassBuilder& b, ShData& d) {
        d.pano = b.read(pano, rg::Usage::Sampled);
        d.sh = b.write(g.importBuffer("dynamicSky.sh9", {sh_.size()}, sh_.id()), rg::Usage::SsboWrite);
      },
      [this](const ShData& d, rg::PassResources& res) {
        shProg_.use();
        gl::ScopedBindings bind;
        bind.texture(slots::kPanorama, res.texture(d.pano));
        bind.storageBuffer(slots::kShBuffer, res.buffer(d.sh));
        glDispatchCompute(1, 1, 1);
      });
  struct IrrData {
    rg::BufferHandle sh;
    rg::TextureHandle cube;
  };
  g.addPass<IrrData>(
      "DynamicSky.irradiance",
      [&](rg::PassBuilder& b, IrrData& d) {
        d.sh = b.read(sh.sh, rg::Usage::SsboRead);
        d.cube = b.write(g.importTexture("ibl.irradiance", irradiance_[set].desc(), irradiance_[set].id()),
                         rg::Usage::StorageWrite);
      },
      [this](const IrrData& d, rg::PassResources& res) {
        irradianceProg_.use();
        gl::ScopedBindings bind;
        bind.storageBuffer(slots::kShBuffer, res.buffer(d.sh));
        bind.image(slots::kOutImage, res.texture(d.cube), GL_WRITE_ONLY, GL_RGBA16F, 0, GL_TRUE);
        irradianceProg_.dispatchCovering(quality_.irradianceSize, quality_.irradianceSize, 6);
      });
}

// GGX prefilter of mip m of the specular cube from the mipped panorama.
void DynamicSky::addPrefilterPass(rg::RenderGraph& g, rg::TextureHandle pano, int set, int m) {
  struct Data {
    rg::TextureHandle pano, cube;
  };
  while (static_cast<int>(prefilterParams_.size()) <= m)
    prefilterParams_.emplace_back("dynamicSky.prefilterParams");
  g.addPass<Data>(
      "DynamicSky.prefilter",
      [&](rg::PassBuilder& b, Data& d) {
        d.pano = b.read(pano, rg::Usage::Sampled);
        d.cube = b.write(g.importTexture("ibl.prefiltered", prefiltered_[set].desc(), prefiltered_[set].id()),
                         rg::Usage::StorageWrite, rg::Subresource::mip(m));
      },
      [this, m](const Data& d, rg::PassResources& res) {
        const int size = std::max(quality_.prefilteredSize >> m, 1);
        SkyBakeParams p;
        p.roughness = mipRoughness(m);
        p.samples = quality_.prefilterSamples;
        gl::UniformBlock<SkyBakeParams>& block = prefilterParams_[static_cast<std::size_t>(m)];
        block.update(p);
        prefilterProg_.use();
        gl::ScopedBindings bind;
        bind.texture(slots::kPanorama, res.texture(d.pano));
        bind.uniformBuffer(slots::kPassBlock, block.id());
        bind.image(slots::kOutImage, res.texture(d.cube), GL_WRITE_ONLY, GL_RGBA16F, m, GL_TRUE);
        prefilterProg_.dispatchCovering(size, size, 6);
      });
}

void DynamicSky::bake(glm::vec3 towardSun, glm::vec3 position) {
  gl::ScopedDebugGroup group("DynamicSky.bake");
  runStep(0, front_, towardSun, position, panorama_.id());
  convolve(panorama_.id());
  ++bakes_;
}

void DynamicSky::convolve(GLuint panorama) {
  gl::ScopedDebugGroup group("DynamicSky.convolve");
  for (int step = 1; step < bakeSteps(); ++step)
    runStep(step, front_, {}, {}, panorama);
}

void DynamicSky::requestBake(glm::vec3 towardSun, glm::vec3 position) {
  BakeJob& j = job_.active ? queued_ : job_;
  j = BakeJob{towardSun, position, 0, true};
}

bool DynamicSky::stepBake() {
  if (!job_.active)
    return false;
  gl::ScopedDebugGroup group("DynamicSky.bakeStep");
  runStep(job_.step, 1 - front_, job_.towardSun, job_.position, panorama_.id());
  if (++job_.step < bakeSteps())
    return false;
  front_ = 1 - front_;
  ++bakes_;
  job_ = queued_; // the queued request (if any) starts next frame
  queued_ = BakeJob{};
  return true;
}

DynamicSky::Handles DynamicSky::import(rg::RenderGraph& g) const {
  return {g.importTexture("ibl.irradiance", irradiance_[front_].desc(), irradiance_[front_].id()),
          g.importTexture("ibl.prefiltered", prefiltered_[front_].desc(), prefiltered_[front_].id()),
          g.importTexture("ibl.brdfLut", brdf_.desc(), brdf_.id())};
}

DynamicSky::Handles DynamicSky::addBakePass(rg::RenderGraph& g, glm::vec3 towardSun, glm::vec3 position) {
  Handles in = import(g);
  const auto& out = g.addPass<Handles>(
      "DynamicSkyBake",
      [&](rg::PassBuilder& b, Handles& d) {
        d.irradiance = b.write(in.irradiance, rg::Usage::StorageWrite);
        d.prefiltered = b.write(in.prefiltered, rg::Usage::StorageWrite);
        d.brdfLut = b.read(in.brdfLut, rg::Usage::Sampled);
        b.sideEffect();
      },
      [this, towardSun, position](const Handles&, rg::PassResources&) { bake(towardSun, position); });
  return out;
}

DynamicSky::Handles DynamicSky::addBakeStepPass(rg::RenderGraph& g) {
  const int back = 1 - front_;
  struct StepData {
    rg::TextureHandle irradiance, prefiltered;
  };
  const auto irr = g.importTexture("ibl.irradiance.back", irradiance_[back].desc(), irradiance_[back].id());
  const auto pre =
      g.importTexture("ibl.prefiltered.back", prefiltered_[back].desc(), prefiltered_[back].id());
  g.addPass<StepData>(
      "DynamicSkyBake.step",
      [&](rg::PassBuilder& b, StepData& d) {
        d.irradiance = b.write(irr, rg::Usage::StorageWrite);
        d.prefiltered = b.write(pre, rg::Usage::StorageWrite);
        b.sideEffect();
      },
      [this](const StepData&, rg::PassResources&) { stepBake(); });
  return import(g); // the front set as it is now: the swap, if this step completes it, shows next frame
}

} // namespace terranaut::passes
