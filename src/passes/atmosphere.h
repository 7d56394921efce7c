// Atmosphere: Hillaire 2020 sky in planet mode (zenith = normalize(cameraPos) in the shaders).
// Owns the transmittance (256x64) and multiple-scattering (32x32) LUTs, rebuilt when the settings
// change, and the sky-view LUT (192x108); adds the sky and aerial-perspective passes. The sky-view
// LUT depends only on the camera's height and the sun's zenith angle (it is built in the local frame,
// glsl/sky/sky_view_lut.comp.glsl), so once the game reports both (setSkyViewInputs) it is rebuilt only
// when either moved past the gate: the IBL bake's 0.02 rad for the sun, kSkyViewGateHeight for the camera.
// GL objects: create and use on the thread that owns the context.
#pragma once

#include "gl/bindings.h"
#include "gl/buffer.h"
#include "gl/program.h"
#include "gl/texture.h"
#include "passes/pass_params.h"
#include "passes/render_data.h"
#include "passes/sky_model.h"
#include "render_graph/gl_backend.h"
#include "render_graph/render_graph.h"

#include <glm/glm.hpp>

#include <memory>

namespace terranaut::passes {

// Quality knob: ray-march sample counts (llvmpipe wants the defaults or lower).
struct AtmosphereQuality {
  int transmittanceSteps = 40;
  int multiScatDirsSqrt = 8; // 64 directions per texel
  int multiScatSteps = 20;
  int skyViewSteps = 24;
  int aerialSteps = 12;
  // true: the aerial perspective is a 32^3 froxel LUT applied in the lighting (AerialLut) instead of
  // the per-pixel AerialPerspective march (aerialSteps then unused).
  bool aerialLut = false;
};

class Atmosphere {
public:
  static constexpr int kTransmittanceW = 256, kTransmittanceH = 64;
  static constexpr int kMultiScatSize = 32;
  static constexpr int kSkyViewW = 192, kSkyViewH = 108;
  static constexpr float kSkyViewGateAngle = 0.02f;  // rad of sun zenith angle (game::kIblBakeAngle)
  static constexpr float kSkyViewGateHeight = 0.05f; // world units of camera height (0.4% of the atmosphere)

  // tiledSky: the Sky pass dispatches over TileClassify's sky list (addSkyPass's skyTiles, then
  // required; src/passes/tile_classify.h) instead of the whole target; dispatchSky is then refused.
  explicit Atmosphere(const gl::ShaderLoader& loader, AtmosphereQuality quality = {}, bool tiledSky = false);

  // Planet mode (the only mode): Earth-like atmosphere rescaled to the planet, see earthLikeAtmosphere.
  // earthKm: the Earth altitude mapped onto atmosphereHeight (keep 40 * height / 12 to keep the air
  // of the 12-unit default and only raise the top).
  void setPlanet(float radius, float atmosphereHeight = 12.0f, float earthKm = kEarthAtmosphereKm);
  void setSettings(const AtmosphereSettings& settings); // LUTs rebuild on next use
  const AtmosphereSettings& settings() const { return settings_; }

  // CPU: sun illuminance reaching `position` (top-of-atmosphere * transmittance), for the sun colour.
  glm::vec3 sunIlluminance(glm::vec3 towardSun, glm::vec3 position) const {
    return sunIlluminanceAt(settings_, towardSun, position);
  }

  // Graph passes. The view block (binding 0) must be bound by the renderer; the sky uses its
  // cameraPos and towardSun (towardSun.w is ignored: settings().sunIlluminance is the sun's
  // strength). addSkyPass writes only pixels with depth == 0, so it may run before or after lighting.
  // lutsOut (optional): this frame's LUT handles, for the passes lit through the atmosphere later
  // (the clouds).
  // The LUT passes this frame needs (transmittance + multiple scattering when the settings changed,
  // the sky-view LUT when its gate fired) and the LUTs' handles; addSkyPass starts with it, the merged
  // shading pass (shading_pass.h) calls it instead.
  AtmosphereLutData addFrameLuts(render_graph::RenderGraph& g);
  render_graph::TextureHandle addSkyPass(render_graph::RenderGraph& g, render_graph::TextureHandle hdr,
                                         render_graph::TextureHandle depth,
                                         AtmosphereLutData* lutsOut = nullptr,
                                         render_graph::BufferHandle skyTiles = {});
  // Attenuates lit geometry (depth > 0) by the view-ray transmittance and adds the in-scatter up to
  // the surface: run after lighting. Reads and writes hdr in place.
  render_graph::TextureHandle addAerialPerspectivePass(render_graph::RenderGraph& g,
                                                       render_graph::TextureHandle hdr,
                                                       render_graph::TextureHandle depth);

  // Immediate GL (no graph), for DynamicSky and tests. Callers issue their own barriers except where noted.
  void updateLutsIfDirty();                  // through a graph of its own, which ends with the barrier
  void dispatchSkyViewFromViewBlock() const; // into skyViewLut(), view block at binding 0
  void dispatchSkyView(GLuint target, glm::vec3 origin, glm::vec3 towardSun) const; // 192x108 RGBA16F
  void dispatchSky(GLuint hdr, GLuint depth, int width, int height) const;
  void dispatchAerial(GLuint hdr, GLuint depth, int width, int height) const;
  // Binds the atmosphere block, the transmittance LUT and the given multiple-scattering and sky-view
  // LUTs (0 for one the caller's pass does not declare: the bind check, src/render_graph/bind_check.h).
  void bindShared(GLuint skyView, GLuint multiScat) const;
  void bindLutInputs(GLuint transmittance) const; // the LUT passes: block + transmittance only

  GLuint transmittanceLut() const { return transmittance_.id(); }
  GLuint multiScatLut() const { return multiScat_.id(); }
  GLuint skyViewLut() const { return skyView_.id(); }
  GLuint uniformBuffer() const { return ubo_.id(); } // the AtmosphereBlock (slots::kAtmosphereBlock)
  int lutBuilds() const { return lutBuilds_; }
  // This frame's camera position and toward-sun (before addSkyPass); enables the sky-view gate.
  void setSkyViewInputs(glm::vec3 cameraPos, glm::vec3 towardSun);
  int skyViewBuilds() const { return skyViewBuilds_; }

private:
  void dispatchOverHdr(const gl::Program& prog, GLuint hdr, GLuint depth, int width, int height,
                       GLuint skyView) const;
  // "AtmosphereLuts" (transmittance) + "AtmosphereLuts.multiScattering"; renames trans and ms.
  void addLutPasses(render_graph::RenderGraph& g, render_graph::TextureHandle& trans,
                    render_graph::TextureHandle& ms, bool sideEffect);
  mutable gl::UniformBlock<SkyBakeParams> skyViewBakeParams_{
      "atmosphere.skyViewBakeParams"};                      // dispatchSkyView
  std::unique_ptr<render_graph::ImmediateGraph> immediate_; // updateLutsIfDirty's graph, made on first use
  AtmosphereSettings settings_;
  AtmosphereQuality quality_;
  gl::Program transmittanceProg_, multiScatProg_, skyViewProg_, skyViewBakeProg_, skyProg_, aerialProg_;
  bool tiledSky_; // skyProg_ has TILE_LIST
  gl::Texture transmittance_, multiScat_, skyView_;
  gl::Buffer ubo_;
  bool dirty_ = true;
  int lutBuilds_ = 0;
  bool skyViewGated_ = false; // setSkyViewInputs was called: build only when skyViewDirty_
  bool skyViewDirty_ = true;
  float skyViewHeight_ = 0.0f, skyViewSunZenith_ = 0.0f; // at the last build
  int skyViewBuilds_ = 0;
};

} // namespace terranaut::passes
