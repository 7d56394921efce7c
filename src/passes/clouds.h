// PlanetClouds: volumetric clouds in a spherical shell around the planet (spec §7), ray-marched by
// compute into a (half-resolution) premultiplied overlay and blended over the HDR after lighting and
// aerial perspective, before TAA; lit through the atmosphere's LUTs. Also the sun-view cloud shadow
// map the deferred lighting samples (CloudShadowData). Owns the tiling noise textures (generated once
// at construction) and the cloud parameter block (glsl/clouds/cloud_layout.glsl).
// GL objects: create and use on the thread that owns the context.
#pragma once

#include "gl/bindings.h"
#include "gl/buffer.h"
#include "gl/program.h"
#include "gl/texture.h"
#include "passes/cloud_layout.h"
#include "passes/cloud_shadow_gate.h"
#include "passes/cloud_temporal.h"
#include "passes/clouds_shell.h"
#include "passes/frame_inputs.h"
#include "passes/render_data.h"
#include "passes/tile_classify.h"
#include "planet/world_layout.h"
#include "render_graph/render_graph.h"

#include <glm/glm.hpp>

#include <optional>

namespace terranaut::passes {

class Atmosphere;

// Cost knobs (quality presets set these). lightTaps and the noise sizes are fixed at construction
// (shader define, texture sizes); the step counts and the shadow map size may change any frame.
// llvmpipe: halfResolution, maxSteps <= 16, shadowMapSize 64..128.
struct CloudQuality {
  bool halfResolution = true;     // march at ceil(w/2) x ceil(h/2), depth-aware upsample
  bool quarterResolution = false; // overrides halfResolution: ceil(w/4) x ceil(h/4) (quality low)
  int downscale() const { return quarterResolution ? 4 : halfResolution ? 2 : 1; }
  // March one texel of each 2x2 block of the overlay per frame (a rotating order by frame index) and
  // reproject the other three from last frame's overlay (Clouds.reproject, src/passes/cloud_temporal.h);
  // fixed at construction (quality low).
  bool temporal = false;
  int minSteps = 16; // step count = clamp(span / (thickness * 0.4), minSteps, maxSteps)
  int maxSteps = 64;
  int lightTaps = 2;        // taps of the march toward the sun
  int baseNoiseSize = 64;   // RGBA8 Perlin-Worley cube
  int detailNoiseSize = 32; // RGBA8 Worley cube
  int shadowMapSize = 128;  // texels per side of the cloud shadow map; 0 = no cloud shadows
  int shadowSteps = 16;     // density taps per shadow-map ray through the shell
};

// Altitudes above the planet radius; the defaults are the world layout (src/planet/world_layout.h).
struct CloudSettings {
  float baseAltitude = planet::kCloudBaseAltitude;
  float topAltitude = planet::kCloudTopAltitude;
  float coverage = 0.45f;  // 0 = a few wisps, ~0.5 = broken, 1 = overcast
  float extinction = 5.0f; // per world unit at density 1
  float windSpeed = 0.35f; // units/s along the mid-shell great circle (rotation about kCloudWindAxis)
  float baseTile = 16.0f;  // world units per repeat of the base noise
  float detailTile = 3.5f; // world units per repeat of the detail noise
  float detailErosion = 0.35f;
  float lightMarchLength = 0.5f;                         // toward the sun, in shell thicknesses
  float cameraFadeStart = planet::kCloudCameraFadeStart; // clouds closer than this to the camera vanish
  float cameraFadeEnd = planet::kCloudCameraFadeEnd;     // and are whole from here on
  // Cloud shadows use the optical depth x this: forward scattering lets more light through a cloud
  // than its extinction says (and the ground under a cloud is never black).
  float shadowExtinctionScale = 0.35f;
  glm::vec3 ambient{0.11f, 0.13f, 0.17f}; // sky light on the clouds, x the sun light at the sample
  CloudQuality quality;
};

// This frame's cloud overlay (Clouds.march, premultiplied RGBA16F at overlaySize) and the cloud
// block whose cSteps.z is its stride, for the composite (clouds/overlay_sample.glsl).
struct CloudOverlayData {
  render_graph::TextureHandle overlay;
  render_graph::BufferHandle params;
};

class PlanetClouds {
public:
  // The atmosphere lights the clouds (transmittance LUT) and hazes them (sky-view LUT); it must
  // outlive this object.
  // tiledComposite: addComposite classifies the overlay's tiles (Clouds.tiles, src/passes/tile_classify.h)
  // and Clouds.composite dispatches over the tiles with cloud only; dispatchComposite is then refused.
  PlanetClouds(const gl::ShaderLoader& loader, const Atmosphere& atmosphere, CloudSettings settings = {},
               bool tiledComposite = false);

  // Before the lighting: Clouds.shadowMap, returning the map and parameter block the deferred
  // lighting samples. Nothing (nullopt) when in.clouds is false or quality.shadowMapSize is 0.
  // The map persists across frames and the pass runs only when CloudShadowGate says the shadows
  // moved by more than half a map texel since the last build (or the settings or size changed);
  // otherwise the lighting samples the last map through the frame it was built with.
  std::optional<CloudShadowData> addShadowPass(render_graph::RenderGraph& g, const FrameInputs& in);
  // After the lighting: Clouds.march (reads depth and the sky pass's LUTs; null skyLuts: no sky pass
  // this frame, the atmosphere's last-built LUTs) + Clouds.composite over hdr; returns the renamed
  // hdr, or hdr itself when in.clouds is false (--noclouds). renderSize: the G-buffer / HDR size.
  render_graph::TextureHandle add(render_graph::RenderGraph& g, render_graph::TextureHandle hdr,
                                  render_graph::TextureHandle depth, const AtmosphereLutData* skyLuts,
                                  const FrameInputs& in, glm::ivec2 renderSize);
  // add() in two halves: Clouds.march alone (nullopt when in.clouds is false; it reads depth, the
  // LUTs, the noise and the cloud block, never hdr, so it may run before the lighting), and
  // Clouds.composite of that overlay over hdr.
  std::optional<CloudOverlayData> addMarch(render_graph::RenderGraph& g, render_graph::TextureHandle depth,
                                           const AtmosphereLutData* skyLuts, const FrameInputs& in,
                                           glm::ivec2 renderSize);
  render_graph::TextureHandle addComposite(render_graph::RenderGraph& g, render_graph::TextureHandle hdr,
                                           render_graph::TextureHandle depth,
                                           const CloudOverlayData& overlay);

  // Immediate GL (tests, benchmarks). updateUniforms fills and uploads the parameter block for a
  // frame; the dispatches bind it, the view block (binding 0) must be bound by the caller, and
  // callers issue their own barriers.
  void updateUniforms(float time, float planetRadius, glm::vec3 towardSun) {
    updateUniforms(time, planetRadius, towardSun, towardSun);
  }
  // shadowSun: the sun the shadow map was (or is being) built for, which sets its frame.
  void updateUniforms(float time, float planetRadius, glm::vec3 towardSun, glm::vec3 shadowSun);
  void dispatchMarch(GLuint overlay, GLuint depth, glm::ivec2 overlaySize, GLuint skyView) const;
  void dispatchMarch(GLuint overlay, GLuint depth, glm::ivec2 overlaySize) const; // atmosphere's sky view
  // The temporal march (settings().quality.temporal): the lattice texels of `lattice` into overlay
  // and aux (RG32F cloud and scene distances), then the rest reprojected from the history pair.
  void dispatchTemporalMarch(GLuint overlay, GLuint aux, GLuint depth, glm::ivec2 overlaySize, GLuint skyView,
                             const CloudTemporalParams& lattice);
  void dispatchReproject(GLuint overlay, GLuint aux, GLuint history, GLuint historyAux, GLuint depth,
                         glm::ivec2 overlaySize, const CloudTemporalParams& lattice);
  void dispatchComposite(GLuint hdr, GLuint depth, GLuint overlay, glm::ivec2 size) const;
  void dispatchShadowMap(GLuint map, int size) const;

  glm::ivec2 overlaySize(glm::ivec2 full) const;
  CloudShadowFrame shadowFrame(glm::vec3 towardSun, float planetRadius) const;
  const CloudUniforms& uniforms() const { return uniforms_; }
  GLuint uniformBuffer() const { return ubo_.id(); }
  // lightTaps and the noise sizes stay as constructed; the rest may change any frame.
  const CloudSettings& settings() const { return settings_; }
  void setSettings(const CloudSettings& s);
  GLuint baseNoise() const { return baseNoise_.id(); }
  GLuint detailNoise() const { return detailNoise_.id(); }
  int shadowMapBuilds() const { return shadowGate_.builds(); }
  // Frames the temporal march reprojected from history (the first frame, a resize and a frame after
  // --noclouds march every texel).
  int reprojectedFrames() const { return reprojectedFrames_; }

private:
  void bindCommon() const;
  void frameUniforms(const FrameInputs& in);
  render_graph::BufferHandle importParams(render_graph::RenderGraph& g) const;
  // What every Clouds.march variant reads (the whole and the temporal march declare it alike).
  struct MarchInputs {
    render_graph::TextureHandle depth, base, detail;
    render_graph::BufferHandle params;
    AtmosphereLutData luts;
  };
  // The handles a Clouds.march callback looks up, declared with every read the march makes.
  struct MarchReads {
    render_graph::TextureHandle depth, skyView;
  };
  static MarchReads readMarchInputs(render_graph::PassBuilder& b, const MarchInputs& inputs);
  std::optional<CloudOverlayData> addTemporalMarch(render_graph::RenderGraph& g, const MarchInputs& inputs,
                                                   const FrameInputs& in, glm::ivec2 overlaySize);

  CloudSettings settings_;
  const Atmosphere& atmosphere_;
  gl::Program marchProg_, compositeProg_, shadowProg_;  // compositeProg_ has TILE_LIST with overlayTiles_
  std::optional<OverlayTileClassifyPass> overlayTiles_; // with tiledComposite
  gl::Texture baseNoise_, detailNoise_;
  gl::Buffer ubo_;
  CloudUniforms uniforms_{};
  gl::Texture shadowMap_; // persistent: rebuilt only when shadowGate_ says so
  CloudShadowGate shadowGate_;
  // The temporal march: its programs, and the overlay + distances ping-pong (this frame's, last frame's).
  gl::Program temporalMarchProg_, reprojectProg_;
  gl::UniformBlock<CloudTemporalParams> temporalParams_{"clouds.temporalParams"};
  gl::Texture overlays_[2], aux_[2];
  int write_ = 0;
  bool historyValid_ = false;
  int reprojectedFrames_ = 0;
};

} // namespace terranaut::passes
