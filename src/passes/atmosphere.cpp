// Atmosphere implementation: LUT programs, the UBO, and the sky / aerial-perspective graph passes.
#include "passes/atmosphere.h"

#include "gl/bindings.h"
#include "gl/debug_output.h"
#include "passes/render_data.h"
#include "passes/slots.h"
#include "passes/tile_classify.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace terranaut::passes {

namespace rg = render_graph;

namespace {
std::string def(const char* name, int v) {
  return std::string(name) + " " + std::to_string(v);
}
gl::Texture lut(int w, int h, const char* label) {
  gl::Texture t({GL_TEXTURE_2D, GL_RGBA16F, w, h}, label);
  t.setFilter(GL_LINEAR, GL_LINEAR);
  t.setWrap(GL_CLAMP_TO_EDGE);
  return t;
}
} // namespace

Atmosphere::Atmosphere(const gl::ShaderLoader& loader, AtmosphereQuality q, bool tiledSky)
    : settings_(earthLikeAtmosphere(20.0f, 12.0f)), quality_(q),
      transmittanceProg_(gl::Program::compute(loader, "sky/transmittance_lut.comp.glsl",
                                              {def("TRANSMITTANCE_STEPS", q.transmittanceSteps)})),
      multiScatProg_(gl::Program::compute(
          loader, "sky/multiscat_lut.comp.glsl",
          {def("MS_DIRS_SQRT", q.multiScatDirsSqrt), def("MS_STEPS", q.multiScatSteps)})),
      skyViewProg_(gl::Program::compute(loader, "sky/sky_view_lut.comp.glsl",
                                        {"FROM_VIEW_BLOCK", def("SKY_VIEW_STEPS", q.skyViewSteps)})),
      skyViewBakeProg_(gl::Program::compute(loader, "sky/sky_view_lut.comp.glsl",
                                            {def("SKY_VIEW_STEPS", q.skyViewSteps)})),
      skyProg_(gl::Program::compute(loader, "sky/sky.comp.glsl",
                                    tiledSky ? std::vector<std::string>{"TILE_LIST"}
                                             : std::vector<std::string>{})),
      aerialProg_(gl::Program::compute(loader, "sky/aerial_perspective.comp.glsl",
                                       {def("AERIAL_STEPS", q.aerialSteps)})),
      tiledSky_(tiledSky), transmittance_(lut(kTransmittanceW, kTransmittanceH, "atmosphere.transmittance")),
      multiScat_(lut(kMultiScatSize, kMultiScatSize, "atmosphere.multiScattering")),
      skyView_(lut(kSkyViewW, kSkyViewH, "atmosphere.skyView")),
      ubo_({.size = sizeof(AtmosphereGpu), .flags = GL_DYNAMIC_STORAGE_BIT, .label = "atmosphere.ubo"}) {
  setSettings(settings_);
}

void Atmosphere::setPlanet(float radius, float atmosphereHeight, float earthKm) {
  AtmosphereSettings s = earthLikeAtmosphere(radius, atmosphereHeight, earthKm);
  // Keep the artistic knobs the caller may have set.
  s.groundAlbedo = settings_.groundAlbedo;
  s.sunIlluminance = settings_.sunIlluminance;
  s.multipleScatteringFactor = settings_.multipleScatteringFactor;
  s.sunAngularRadius = settings_.sunAngularRadius;
  s.sunDiskScale = settings_.sunDiskScale;
  s.starBrightness = settings_.starBrightness;
  s.starSkyCutoff = settings_.starSkyCutoff;
  setSettings(s);
}

void Atmosphere::setSettings(const AtmosphereSettings& s) {
  settings_ = s;
  const AtmosphereGpu gpu = packAtmosphere(s);
  ubo_.upload(&gpu, sizeof(gpu));
  dirty_ = true;
  skyViewDirty_ = true;
}

void Atmosphere::setSkyViewInputs(glm::vec3 cameraPos, glm::vec3 towardSun) {
  const float height = glm::length(cameraPos);
  const glm::vec3 up = height > 1e-6f ? cameraPos / height : glm::vec3(0.0f, 1.0f, 0.0f);
  const float zenith = std::acos(std::clamp(glm::dot(glm::normalize(towardSun), up), -1.0f, 1.0f));
  if (!skyViewGated_ || std::abs(height - skyViewHeight_) > kSkyViewGateHeight ||
      std::abs(zenith - skyViewSunZenith_) > kSkyViewGateAngle)
    skyViewDirty_ = true;
  if (skyViewDirty_) {
    skyViewHeight_ = height;
    skyViewSunZenith_ = zenith;
  }
  skyViewGated_ = true;
}

void Atmosphere::bindShared(GLuint skyView, GLuint multiScat) const {
  glBindBufferBase(GL_UNIFORM_BUFFER, slots::kAtmosphereBlock, ubo_.id());
  glBindTextureUnit(slots::kTransmittanceLut, transmittance_.id());
  glBindTextureUnit(slots::kMultiScatLut, multiScat);
  glBindTextureUnit(slots::kSkyViewLut, skyView);
}

// The LUT passes declare only the LUTs they read: the block, the transmittance LUT (0 while it is being
// written) and nothing at the multiple-scattering and sky-view units, whose textures are graph
// resources these passes do not read (the bind check, src/render_graph/bind_check.h, holds them to it).
void Atmosphere::bindLutInputs(GLuint transmittance) const {
  glBindBufferBase(GL_UNIFORM_BUFFER, slots::kAtmosphereBlock, ubo_.id());
  glBindTextureUnit(slots::kTransmittanceLut, transmittance);
  glBindTextureUnit(slots::kMultiScatLut, 0);
  glBindTextureUnit(slots::kSkyViewLut, 0);
}

// Immediate form (DynamicSky's bake, tests, benchmarks): the same two passes through a graph of
// their own, whose closing barrier makes the LUTs visible to whatever samples them next.
void Atmosphere::updateLutsIfDirty() {
  if (!dirty_)
    return;
  if (!immediate_)
    immediate_ = std::make_unique<rg::ImmediateGraph>();
  immediate_->run([this](rg::RenderGraph& g) {
    auto trans = g.importTexture("atmosphere.transmittance", transmittance_.desc(), transmittance_.id());
    auto ms = g.importTexture("atmosphere.multiScattering", multiScat_.desc(), multiScat_.id());
    addLutPasses(g, trans, ms, true);
  });
}

// Two passes so the graph derives the fetch barrier between them (the multiple-scattering LUT
// integrates the transmittance LUT). They check dirty_ when they run: DynamicSkyBake, earlier in
// the frame, may already have built the LUTs through updateLutsIfDirty().
void Atmosphere::addLutPasses(rg::RenderGraph& g, rg::TextureHandle& trans, rg::TextureHandle& ms,
                              bool sideEffect) {
  struct TransData {
    rg::TextureHandle transmittance;
  };
  const auto& t = g.addPass<TransData>(
      "AtmosphereLuts",
      [&](rg::PassBuilder& b, TransData& d) {
        d.transmittance = b.write(trans, rg::Usage::StorageWrite);
        if (sideEffect)
          b.sideEffect();
      },
      [this](const TransData&, rg::PassResources&) {
        if (!dirty_)
          return;
        bindLutInputs(0);
        transmittanceProg_.use();
        glBindImageTexture(slots::kOutImage, transmittance_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
        transmittanceProg_.dispatchCovering(kTransmittanceW, kTransmittanceH);
      });
  trans = t.transmittance;
  struct MsData {
    rg::TextureHandle multiScat;
  };
  const auto& m = g.addPass<MsData>(
      "AtmosphereLuts.multiScattering",
      [&](rg::PassBuilder& b, MsData& d) {
        b.read(trans, rg::Usage::Sampled);
        d.multiScat = b.write(ms, rg::Usage::StorageWrite);
        if (sideEffect)
          b.sideEffect();
      },
      [this](const MsData&, rg::PassResources&) {
        if (!dirty_)
          return;
        bindLutInputs(transmittance_.id());
        multiScatProg_.use();
        glBindImageTexture(slots::kOutImage, multiScat_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
        multiScatProg_.dispatchCovering(kMultiScatSize, kMultiScatSize);
        dirty_ = false;
        ++lutBuilds_;
      });
  ms = m.multiScat;
}

void Atmosphere::dispatchSkyViewFromViewBlock() const {
  bindShared(0, multiScat_.id());
  skyViewProg_.use();
  glBindImageTexture(slots::kOutImage, skyView_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  skyViewProg_.dispatchCovering(kSkyViewW, kSkyViewH);
}

void Atmosphere::dispatchSkyView(GLuint target, glm::vec3 origin, glm::vec3 towardSun) const {
  bindShared(0, multiScat_.id());
  skyViewBakeProg_.use();
  SkyBakeParams p;
  p.origin = origin;
  p.towardSun = towardSun;
  skyViewBakeParams_.update(p);
  gl::ScopedBindings bind;
  bind.uniformBuffer(slots::kPassBlock, skyViewBakeParams_.id());
  glBindImageTexture(slots::kOutImage, target, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  skyViewBakeProg_.dispatchCovering(kSkyViewW, kSkyViewH);
}

// The sky and the aerial perspective bind alike: shared LUTs, depth, HDR read-write.
void Atmosphere::dispatchOverHdr(const gl::Program& prog, GLuint hdr, GLuint depth, int width, int height,
                                 GLuint skyView) const {
  bindShared(skyView, multiScat_.id());
  glBindTextureUnit(slots::kDepth, depth);
  prog.use();
  glBindImageTexture(slots::kOutImage, hdr, 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA16F);
  prog.dispatchCovering(width, height);
}

void Atmosphere::dispatchSky(GLuint hdr, GLuint depth, int width, int height) const {
  if (tiledSky_)
    throw std::logic_error("Atmosphere::dispatchSky: built with tiledSky (the sky needs a tile list)");
  dispatchOverHdr(skyProg_, hdr, depth, width, height, skyView_.id());
}

void Atmosphere::dispatchAerial(GLuint hdr, GLuint depth, int width, int height) const {
  dispatchOverHdr(aerialProg_, hdr, depth, width, height, 0); // no sky-view read
}

AtmosphereLutData Atmosphere::addFrameLuts(rg::RenderGraph& g) {
  auto trans = g.importTexture("atmosphere.transmittance", transmittance_.desc(), transmittance_.id());
  auto ms = g.importTexture("atmosphere.multiScattering", multiScat_.desc(), multiScat_.id());
  if (dirty_)
    addLutPasses(g, trans, ms, false);

  struct ViewData {
    rg::TextureHandle skyView;
  };
  auto skyView = g.importTexture("atmosphere.skyView", skyView_.desc(), skyView_.id());
  if (!skyViewGated_ || skyViewDirty_) {
    const auto& view = g.addPass<ViewData>(
        "SkyViewLut",
        [&](rg::PassBuilder& b, ViewData& d) {
          b.read(trans, rg::Usage::Sampled);
          b.read(ms, rg::Usage::Sampled);
          d.skyView = b.write(skyView, rg::Usage::StorageWrite);
        },
        [this](const ViewData&, rg::PassResources&) {
          dispatchSkyViewFromViewBlock();
          ++skyViewBuilds_;
        });
    skyView = view.skyView;
    skyViewDirty_ = false;
  }
  return AtmosphereLutData{trans, ms, skyView};
}

rg::TextureHandle Atmosphere::addSkyPass(rg::RenderGraph& g, rg::TextureHandle hdr, rg::TextureHandle depth,
                                         AtmosphereLutData* lutsOut, rg::BufferHandle skyTiles) {
  if (tiledSky_ != skyTiles.valid())
    throw std::invalid_argument(tiledSky_
                                    ? "Atmosphere::addSkyPass: built with tiledSky but given no sky tiles"
                                    : "Atmosphere::addSkyPass: given sky tiles but not built with tiledSky");
  const AtmosphereLutData luts = addFrameLuts(g);
  struct SkyData {
    rg::TextureHandle hdr, depth, skyView;
    rg::BufferHandle tiles;
  };
  const auto& sky = g.addPass<SkyData>(
      "Sky",
      [&](rg::PassBuilder& b, SkyData& d) {
        b.read(luts.transmittance, rg::Usage::Sampled);
        b.read(luts.multiScat, rg::Usage::Sampled); // bound by bindShared
        d.skyView = b.read(luts.skyView, rg::Usage::Sampled);
        d.depth = b.read(depth, rg::Usage::Sampled);
        if (skyTiles.valid())
          d.tiles = readTileList(b, skyTiles);
        d.hdr = b.write(hdr, rg::Usage::StorageWrite);
      },
      [this](const SkyData& d, rg::PassResources& res) {
        const auto& desc = res.desc(d.hdr);
        if (!d.tiles.valid()) {
          dispatchSky(res.texture(d.hdr), res.texture(d.depth), desc.width, desc.height);
          return;
        }
        // The tiles holding a sky pixel only (tile_classify.h); bound as dispatchOverHdr binds.
        bindShared(res.texture(d.skyView), multiScat_.id());
        gl::ScopedBindings bind;
        bind.texture(slots::kDepth, res.texture(d.depth))
            .image(slots::kOutImage, res.texture(d.hdr), GL_READ_WRITE, GL_RGBA16F);
        dispatchOverTiles(bind, skyProg_, res.buffer(d.tiles));
      });
  if (lutsOut)
    *lutsOut = luts;
  return sky.hdr;
}

rg::TextureHandle Atmosphere::addAerialPerspectivePass(rg::RenderGraph& g, rg::TextureHandle hdr,
                                                       rg::TextureHandle depth) {
  struct AerialData {
    rg::TextureHandle hdr, depth;
  };
  auto trans = g.importTexture("atmosphere.transmittance", transmittance_.desc(), transmittance_.id());
  auto ms = g.importTexture("atmosphere.multiScattering", multiScat_.desc(), multiScat_.id());
  const auto& a = g.addPass<AerialData>(
      "AerialPerspective",
      [&](rg::PassBuilder& b, AerialData& d) {
        b.read(trans, rg::Usage::Sampled);
        b.read(ms, rg::Usage::Sampled);
        d.depth = b.read(depth, rg::Usage::Sampled);
        d.hdr = b.write(hdr, rg::Usage::StorageWrite);
      },
      [this](const AerialData& d, rg::PassResources& res) {
        const auto& desc = res.desc(d.hdr);
        dispatchAerial(res.texture(d.hdr), res.texture(d.depth), desc.width, desc.height);
      });
  return a.hdr;
}

} // namespace terranaut::passes
