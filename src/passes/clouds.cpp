// PlanetClouds implementation: noise generation at start-up, the parameter block, the march,
// composite and shadow-map programs and their graph passes.
#include "passes/clouds.h"

#include "gl/debug_output.h"
#include "passes/atmosphere.h"
#include "passes/render_data.h"
#include "passes/slots.h"
#include "render_graph/gl_backend.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace terranaut::passes {

namespace rg = render_graph;

namespace {
gl::Texture noiseCube(int size, const char* label) {
  gl::Texture t({GL_TEXTURE_3D, GL_RGBA8, size, size, size}, label);
  t.setFilter(GL_LINEAR, GL_LINEAR);
  t.setWrap(GL_REPEAT);
  return t;
}
// A pass of the start-up graph storing one noise cube.
void addNoisePass(rg::RenderGraph& g, const char* name, const gl::Program& prog, const gl::Texture& tex) {
  struct Data {
    rg::TextureHandle cube;
  };
  g.addPass<Data>(
      name,
      [&](rg::PassBuilder& b, Data& d) {
        d.cube = b.write(g.importTexture(name, tex.desc(), tex.id()), rg::Usage::StorageWrite);
      },
      [&prog](const Data& d, rg::PassResources& res) {
        prog.use();
        glBindImageTexture(slots::kOutImage, res.texture(d.cube), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA8);
        const rg::TextureDesc& desc = res.desc(d.cube);
        prog.dispatchCovering(desc.width, desc.height, desc.depth);
      });
}
} // namespace

PlanetClouds::PlanetClouds(const gl::ShaderLoader& loader, const Atmosphere& atmosphere,
                           CloudSettings settings, bool tiledComposite)
    : settings_(settings), atmosphere_(atmosphere),
      marchProg_(
          gl::Program::compute(loader, "clouds/march.comp.glsl",
                               {"LIGHT_TAPS " + std::to_string(std::max(1, settings.quality.lightTaps))})),
      compositeProg_(gl::Program::compute(loader, "clouds/composite.comp.glsl",
                                          tiledComposite ? std::vector<std::string>{"TILE_LIST"}
                                                         : std::vector<std::string>{})),
      shadowProg_(gl::Program::compute(loader, "clouds/shadow_map.comp.glsl")),
      baseNoise_(noiseCube(settings.quality.baseNoiseSize, "clouds.baseNoise")),
      detailNoise_(noiseCube(settings.quality.detailNoiseSize, "clouds.detailNoise")),
      ubo_(gl::BufferDesc{sizeof(CloudUniforms), GL_DYNAMIC_STORAGE_BIT, nullptr, "clouds.params"}) {
  if (tiledComposite)
    overlayTiles_.emplace(loader);
  if (settings.quality.temporal) {
    temporalMarchProg_ = gl::Program::compute(
        loader, "clouds/march.comp.glsl",
        {"LIGHT_TAPS " + std::to_string(std::max(1, settings.quality.lightTaps)), "TEMPORAL"});
    reprojectProg_ = gl::Program::compute(loader, "clouds/reproject.comp.glsl");
  }
  gl::ScopedDebugGroup group("Clouds.noise");
  const gl::Program base = gl::Program::compute(loader, "clouds/noise_gen.comp.glsl");
  const gl::Program detail = gl::Program::compute(loader, "clouds/noise_gen.comp.glsl", {"DETAIL"});
  // Start-up work outside any frame: a graph of its own, whose closing barrier makes the noise
  // visible to every later frame's fetches.
  rg::ImmediateGraph().run([&](rg::RenderGraph& g) {
    addNoisePass(g, "clouds.baseNoise", base, baseNoise_);
    addNoisePass(g, "clouds.detailNoise", detail, detailNoise_);
  });
}

void PlanetClouds::setSettings(const CloudSettings& s) {
  const CloudQuality built = settings_.quality;
  settings_ = s;
  settings_.quality.lightTaps = built.lightTaps;
  settings_.quality.baseNoiseSize = built.baseNoiseSize;
  settings_.quality.detailNoiseSize = built.detailNoiseSize;
  settings_.quality.temporal = built.temporal;
  historyValid_ = false;    // the history was marched with the old settings
  shadowGate_.invalidate(); // coverage, extinction, tiles... all shape the map
}

glm::ivec2 PlanetClouds::overlaySize(glm::ivec2 full) const {
  const int d = settings_.quality.downscale();
  return (full + d - 1) / d;
}

CloudShadowFrame PlanetClouds::shadowFrame(glm::vec3 towardSun, float planetRadius) const {
  // The square covers everything below the cloud base (the whole planet seen from the sun).
  const float base = planetRadius + settings_.baseAltitude, top = planetRadius + settings_.topAltitude;
  return cloudShadowFrame(towardSun, base, top + 1.0f);
}

void PlanetClouds::updateUniforms(float time, float planetRadius, glm::vec3 towardSun, glm::vec3 shadowSun) {
  const CloudSettings& s = settings_;
  const CloudQuality& q = s.quality;
  const float rIn = planetRadius + s.baseAltitude, rOut = planetRadius + s.topAltitude;
  CloudUniforms u{};
  u.noiseFrame = glm::mat4(cloudNoiseFrame(time, s.windSpeed, 0.5f * (rIn + rOut)));
  u.shell = {rIn, rOut, s.coverage, s.extinction};
  u.noise = {1.0f / s.baseTile, 1.0f / s.detailTile, s.detailErosion, s.lightMarchLength};
  u.fade = {s.cameraFadeStart, s.cameraFadeEnd, s.shadowExtinctionScale, 0.0f};
  u.ambient = glm::vec4(s.ambient, 0.0f);
  u.steps = {q.minSteps, std::max(q.minSteps, q.maxSteps), q.downscale(), std::max(1, q.shadowSteps)};
  if (q.shadowMapSize > 0) {
    (void)towardSun; // the march reads the sun from the view block
    const CloudShadowFrame f = shadowFrame(shadowSun, planetRadius);
    u.shadowU = glm::vec4(f.u, 0.5f / f.extent);
    u.shadowV = glm::vec4(f.v, 0.0f);
    u.shadowS = glm::vec4(f.s, f.planeDistance);
  }
  uniforms_ = u;
  ubo_.upload(&uniforms_, sizeof(uniforms_));
}

void PlanetClouds::bindCommon() const {
  glBindBufferBase(GL_UNIFORM_BUFFER, slots::kCloudBlock, ubo_.id());
  glBindTextureUnit(slots::kCloudBaseNoise, baseNoise_.id());
  glBindTextureUnit(slots::kCloudDetailNoise, detailNoise_.id());
}

void PlanetClouds::dispatchMarch(GLuint overlay, GLuint depth, glm::ivec2 size, GLuint skyView) const {
  atmosphere_.bindShared(skyView, 0); // the march reads no multiple scattering
  bindCommon();
  glBindTextureUnit(slots::kDepth, depth);
  marchProg_.use();
  glBindImageTexture(slots::kOutImage, overlay, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  marchProg_.dispatchCovering(size.x, size.y);
}

void PlanetClouds::dispatchMarch(GLuint overlay, GLuint depth, glm::ivec2 size) const {
  dispatchMarch(overlay, depth, size, atmosphere_.skyViewLut());
}

void PlanetClouds::dispatchTemporalMarch(GLuint overlay, GLuint aux, GLuint depth, glm::ivec2 size,
                                         GLuint skyView, const CloudTemporalParams& lattice) {
  atmosphere_.bindShared(skyView, 0);
  bindCommon();
  glBindTextureUnit(slots::kDepth, depth);
  temporalParams_.update(lattice);
  glBindBufferBase(GL_UNIFORM_BUFFER, slots::kPassBlock, temporalParams_.id());
  temporalMarchProg_.use();
  glBindImageTexture(slots::kOutImage, overlay, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  glBindImageTexture(slots::kCloudAuxImage, aux, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG32F);
  // Only the lattice's texels: llvmpipe pays for masked lanes, so the other three are not dispatched.
  const int stride = lattice.lattice.z;
  temporalMarchProg_.dispatchCovering(stride == 1 ? size.x : cloudLatticeCount(size.x, lattice.lattice.x),
                                      stride == 1 ? size.y : cloudLatticeCount(size.y, lattice.lattice.y));
}

void PlanetClouds::dispatchReproject(GLuint overlay, GLuint aux, GLuint history, GLuint historyAux,
                                     GLuint depth, glm::ivec2 size, const CloudTemporalParams& lattice) {
  glBindBufferBase(GL_UNIFORM_BUFFER, slots::kCloudBlock, ubo_.id());
  glBindTextureUnit(slots::kDepth, depth);
  glBindTextureUnit(slots::kCloudHistory, history);
  glBindTextureUnit(slots::kCloudHistoryAux, historyAux);
  temporalParams_.update(lattice);
  glBindBufferBase(GL_UNIFORM_BUFFER, slots::kPassBlock, temporalParams_.id());
  reprojectProg_.use();
  glBindImageTexture(slots::kOutImage, overlay, 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA16F);
  glBindImageTexture(slots::kCloudAuxImage, aux, 0, GL_FALSE, 0, GL_READ_WRITE, GL_RG32F);
  // One invocation per 2x2 block and unmarched texel (z = 0..2).
  reprojectProg_.dispatchCovering((size.x + 1) / 2, (size.y + 1) / 2, 3);
}

void PlanetClouds::dispatchComposite(GLuint hdr, GLuint depth, GLuint overlay, glm::ivec2 size) const {
  if (overlayTiles_)
    throw std::logic_error("PlanetClouds::dispatchComposite: built with tiledComposite (needs a tile list)");
  glBindBufferBase(GL_UNIFORM_BUFFER, slots::kCloudBlock, ubo_.id());
  glBindTextureUnit(slots::kDepth, depth);
  glBindTextureUnit(slots::kCloudOverlay, overlay);
  compositeProg_.use();
  glBindImageTexture(slots::kOutImage, hdr, 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA16F);
  compositeProg_.dispatchCovering(size.x, size.y);
}

void PlanetClouds::dispatchShadowMap(GLuint map, int size) const {
  bindCommon();
  shadowProg_.use();
  glBindImageTexture(slots::kOutImage, map, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  shadowProg_.dispatchCovering(size, size);
}

// This frame's block: the current wind frame for the march, the shadow map's build frame for the lookup.
void PlanetClouds::frameUniforms(const FrameInputs& in) {
  updateUniforms(in.time, in.planetRadius, in.towardSun,
                 shadowGate_.builds() > 0 ? shadowGate_.built().towardSun : in.towardSun);
}

rg::BufferHandle PlanetClouds::importParams(rg::RenderGraph& g) const {
  return g.importBuffer("clouds.params", {sizeof(CloudUniforms)}, ubo_.id());
}

std::optional<CloudShadowData> PlanetClouds::addShadowPass(rg::RenderGraph& g, const FrameInputs& in) {
  const int n = settings_.quality.shadowMapSize;
  if (!in.clouds || n <= 0)
    return std::nullopt;
  if (shadowMap_.desc().width != n) {
    shadowMap_ = gl::Texture({GL_TEXTURE_2D, GL_RGBA16F, n, n, 1, 1}, "clouds.shadowMap");
    shadowGate_.invalidate();
  }
  const float planetRadius = in.planetRadius;
  const float rIn = planetRadius + settings_.baseAltitude, rOut = planetRadius + settings_.topAltitude;
  shadowGate_.setGeometry(planetRadius, rOut, settings_.windSpeed, 0.5f * (rIn + rOut));
  const float texel = 2.0f * shadowFrame(in.towardSun, planetRadius).extent / static_cast<float>(n);
  const bool rebuild = shadowGate_.update({in.towardSun, in.time}, 0.5f * texel);
  frameUniforms(in);
  struct ShadowData {
    rg::TextureHandle map;
    rg::BufferHandle params;
  };
  const auto params = importParams(g);
  const auto map = g.importTexture("clouds.shadowMap", shadowMap_.desc(), shadowMap_.id());
  if (!rebuild) // last build's map: the gate bounds how far its shadows are off
    return CloudShadowData{map, params};
  const auto base = g.importTexture("clouds.baseNoise", baseNoise_.desc(), baseNoise_.id());
  const auto detail = g.importTexture("clouds.detailNoise", detailNoise_.desc(), detailNoise_.id());
  const auto& d = g.addPass<ShadowData>(
      "Clouds.shadowMap",
      [&](rg::PassBuilder& b, ShadowData& data) {
        b.read(base, rg::Usage::Sampled);
        b.read(detail, rg::Usage::Sampled);
        data.params = b.read(params, rg::Usage::Uniform);
        data.map = b.write(map, rg::Usage::StorageWrite); // every texel is written: no clear
      },
      [this](const ShadowData& data, rg::PassResources& res) {
        dispatchShadowMap(res.texture(data.map), res.desc(data.map).width);
      });
  return CloudShadowData{d.map, d.params};
}

rg::TextureHandle PlanetClouds::add(rg::RenderGraph& g, rg::TextureHandle hdr, rg::TextureHandle depth,
                                    const AtmosphereLutData* skyLuts, const FrameInputs& in,
                                    glm::ivec2 renderSize) {
  const std::optional<CloudOverlayData> overlay = addMarch(g, depth, skyLuts, in, renderSize);
  return overlay ? addComposite(g, hdr, depth, *overlay) : hdr;
}

PlanetClouds::MarchReads PlanetClouds::readMarchInputs(rg::PassBuilder& b, const MarchInputs& inputs) {
  b.read(inputs.base, rg::Usage::Sampled);
  b.read(inputs.detail, rg::Usage::Sampled);
  b.read(inputs.params, rg::Usage::Uniform);
  b.read(inputs.luts.transmittance, rg::Usage::Sampled);
  MarchReads r;
  r.skyView = b.read(inputs.luts.skyView, rg::Usage::Sampled);
  r.depth = b.read(inputs.depth, rg::Usage::Sampled);
  return r;
}

std::optional<CloudOverlayData> PlanetClouds::addMarch(rg::RenderGraph& g, rg::TextureHandle depthIn,
                                                       const AtmosphereLutData* skyLuts,
                                                       const FrameInputs& in, glm::ivec2 renderSize) {
  if (!in.clouds) {
    historyValid_ = false; // re-enabling must not reproject a stale overlay
    return std::nullopt;
  }
  frameUniforms(in);
  AtmosphereLutData luts;
  if (skyLuts) {
    luts = *skyLuts;
  } else { // no sky pass this frame (tests): the atmosphere's own, last-built LUTs
    luts.transmittance = g.importTexture("atmosphere.transmittance", {GL_TEXTURE_2D, GL_RGBA16F},
                                         atmosphere_.transmittanceLut());
    luts.skyView =
        g.importTexture("atmosphere.skyView", {GL_TEXTURE_2D, GL_RGBA16F}, atmosphere_.skyViewLut());
  }
  const auto base = g.importTexture("clouds.baseNoise", baseNoise_.desc(), baseNoise_.id());
  const auto detail = g.importTexture("clouds.detailNoise", detailNoise_.desc(), detailNoise_.id());
  const auto params = importParams(g);
  const glm::ivec2 os = overlaySize(renderSize);

  const MarchInputs inputs{depthIn, base, detail, params, luts};
  if (settings_.quality.temporal)
    return addTemporalMarch(g, inputs, in, os);

  struct MarchData {
    rg::TextureHandle overlay;
    MarchReads in;
  };
  const auto& m = g.addPass<MarchData>(
      "Clouds.march",
      [&](rg::PassBuilder& b, MarchData& d) {
        d.in = readMarchInputs(b, inputs);
        // Every texel is written (clear sky stores zero), so the overlay needs no clear.
        const auto created = b.create("clouds.overlay", {GL_TEXTURE_2D, GL_RGBA16F, os.x, os.y, 1, 1});
        d.overlay = b.write(created, rg::Usage::StorageWrite);
      },
      [this](const MarchData& d, rg::PassResources& res) {
        const auto& od = res.desc(d.overlay);
        dispatchMarch(res.texture(d.overlay), res.texture(d.in.depth), {od.width, od.height},
                      res.texture(d.in.skyView));
      });
  return CloudOverlayData{m.overlay, params};
}

// The temporal march: this frame's lattice texels marched into the persistent overlay (and their
// distances), the rest reprojected from last frame's pair; a frame without usable history (the first,
// after a resize or --noclouds) marches every texel.
std::optional<CloudOverlayData> PlanetClouds::addTemporalMarch(rg::RenderGraph& g, const MarchInputs& inputs,
                                                               const FrameInputs& in, glm::ivec2 os) {
  if (overlays_[0].desc().width != os.x || overlays_[0].desc().height != os.y) {
    for (int i = 0; i < 2; ++i) {
      overlays_[i] = gl::Texture({GL_TEXTURE_2D, GL_RGBA16F, os.x, os.y, 1, 1}, "clouds.overlay");
      aux_[i] = gl::Texture({GL_TEXTURE_2D, GL_RG32F, os.x, os.y, 1, 1}, "clouds.overlayDistance");
    }
    historyValid_ = false;
  }
  const bool reproject = historyValid_;
  CloudTemporalParams lattice;
  if (reproject)
    lattice.lattice = glm::ivec4(cloudMarchPhase(in.frame), 2, 0);
  const int read = 1 - write_;
  const auto overlay = g.importTexture("clouds.overlay", overlays_[write_].desc(), overlays_[write_].id());
  const auto aux = g.importTexture("clouds.overlayDistance", aux_[write_].desc(), aux_[write_].id());

  struct MarchData {
    rg::TextureHandle overlay, aux;
    MarchReads in;
  };
  const auto& m = g.addPass<MarchData>(
      "Clouds.march",
      [&](rg::PassBuilder& b, MarchData& d) {
        d.in = readMarchInputs(b, inputs);
        d.overlay = b.write(overlay, rg::Usage::StorageWrite);
        d.aux = b.write(aux, rg::Usage::StorageWrite);
      },
      [this, os, lattice](const MarchData& d, rg::PassResources& res) {
        dispatchTemporalMarch(res.texture(d.overlay), res.texture(d.aux), res.texture(d.in.depth), os,
                              res.texture(d.in.skyView), lattice);
      });
  rg::TextureHandle out = m.overlay;
  if (reproject) {
    const auto history =
        g.importTexture("clouds.overlayHistory", overlays_[read].desc(), overlays_[read].id());
    const auto historyAux =
        g.importTexture("clouds.overlayDistanceHistory", aux_[read].desc(), aux_[read].id());
    struct ReprojectData {
      rg::TextureHandle overlay, aux, history, historyAux, depth;
    };
    const auto& r = g.addPass<ReprojectData>(
        "Clouds.reproject",
        [&](rg::PassBuilder& b, ReprojectData& d) {
          b.read(inputs.params, rg::Usage::Uniform);
          d.history = b.read(history, rg::Usage::Sampled);
          d.historyAux = b.read(historyAux, rg::Usage::Sampled);
          d.depth = b.read(inputs.depth, rg::Usage::Sampled);
          d.overlay = b.write(m.overlay, rg::Usage::StorageWrite); // read-modify-write: fresh texels in
          d.aux = b.write(m.aux, rg::Usage::StorageWrite);
        },
        [this, os, lattice](const ReprojectData& d, rg::PassResources& res) {
          dispatchReproject(res.texture(d.overlay), res.texture(d.aux), res.texture(d.history),
                            res.texture(d.historyAux), res.texture(d.depth), os, lattice);
        });
    out = r.overlay;
    ++reprojectedFrames_;
  }
  write_ = read;
  historyValid_ = true;
  return CloudOverlayData{out, inputs.params};
}

rg::TextureHandle PlanetClouds::addComposite(rg::RenderGraph& g, rg::TextureHandle hdr,
                                             rg::TextureHandle depthIn, const CloudOverlayData& overlay) {
  const rg::BufferHandle params = overlay.params;

  const rg::TextureDesc& hdrDesc = g.desc(hdr);
  const rg::BufferHandle tiles =
      overlayTiles_ ? overlayTiles_->add(g, overlay.overlay, params, {hdrDesc.width, hdrDesc.height})
                    : rg::BufferHandle{};
  struct CompositeData {
    rg::TextureHandle hdr, depth, overlay;
    rg::BufferHandle params, tiles;
  };
  const auto& c = g.addPass<CompositeData>(
      "Clouds.composite",
      [&](rg::PassBuilder& b, CompositeData& d) {
        d.params = b.read(params, rg::Usage::Uniform);
        d.overlay = b.read(overlay.overlay, rg::Usage::Sampled);
        d.depth = b.read(depthIn, rg::Usage::Sampled);
        if (tiles.valid())
          d.tiles = readTileList(b, tiles);
        d.hdr = b.write(hdr, rg::Usage::StorageWrite); // read-modify-write of the same image
      },
      [this](const CompositeData& d, rg::PassResources& res) {
        if (d.tiles.valid()) { // only the tiles Clouds.tiles found cloud in; bound as dispatchComposite binds
          gl::ScopedBindings bind;
          bind.uniformBuffer(slots::kCloudBlock, res.buffer(d.params))
              .texture(slots::kDepth, res.texture(d.depth))
              .texture(slots::kCloudOverlay, res.texture(d.overlay))
              .image(slots::kOutImage, res.texture(d.hdr), GL_READ_WRITE, GL_RGBA16F);
          dispatchOverTiles(bind, compositeProg_, res.buffer(d.tiles));
          return;
        }
        const auto& hd = res.desc(d.hdr);
        dispatchComposite(res.texture(d.hdr), res.texture(d.depth), res.texture(d.overlay),
                          {hd.width, hd.height});
      });
  return c.hdr;
}

} // namespace terranaut::passes
