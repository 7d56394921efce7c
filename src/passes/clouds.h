// PlanetClouds: volumetric clouds in a spherical shell around the planet (spec §7), ray-marched by
// compute into a (half-resolution) premultiplied overlay and blended over the HDR after lighting and
// aerial perspective, before TAA. Owns the tiling noise textures, generated once at construction.
// GL objects: create and use on the thread that owns the context.
#pragma once

#include "gl/program.h"
#include "gl/texture.h"
#include "passes/frame_inputs.h"
#include "render_graph/render_graph.h"

#include <glm/glm.hpp>

namespace terranaut::passes {

// Fixed at construction (shader defines, texture sizes). llvmpipe: halfResolution, maxSteps <= 32.
struct CloudQuality {
  bool halfResolution = true; // march at ceil(w/2) x ceil(h/2), depth-aware upsample
  bool quarterResolution = false; // overrides halfResolution: ceil(w/4) x ceil(h/4) (quality low)
  int downscale() const { return quarterResolution ? 4 : halfResolution ? 2 : 1; }
  int minSteps = 16;          // step count = clamp(span / (thickness * 0.4), minSteps, maxSteps)
  int maxSteps = 64;
  int lightTaps = 2;          // taps of the march toward the sun
  int baseNoiseSize = 64;     // RGBA8 Perlin-Worley cube
  int detailNoiseSize = 32;   // RGBA8 Worley cube
};

// Altitudes above planetRadius. The default shell sits above the floating islands (R+7..R+9) and
// inside the 12-unit atmosphere band, so clouds never intersect island tops and always have sky
// behind them (spec §7: a shell above the atmosphere reads as a grey wall).
struct CloudSettings {
  float baseAltitude = 9.5f;
  float topAltitude = 11.5f;
  float coverage = 0.45f;     // 0 = a few wisps, ~0.5 = broken, 1 = overcast
  float extinction = 5.0f;    // per world unit at density 1
  float windSpeed = 0.35f;    // units/s along the mid-shell great circle (rotation about kCloudWindAxis)
  float baseTile = 16.0f;     // world units per repeat of the base noise
  float detailTile = 3.5f;    // world units per repeat of the detail noise
  float detailErosion = 0.35f;
  float lightMarchLength = 0.5f;          // toward the sun, in shell thicknesses
  glm::vec3 ambient{0.11f, 0.13f, 0.17f}; // sky light on the clouds, x sun colour * strength
  CloudQuality quality;
};

class PlanetClouds {
public:
  explicit PlanetClouds(const gl::ShaderLoader& loader, CloudSettings settings = {});

  // Finds HdrData and GBufferData on the blackboard, adds Clouds.march + Clouds.composite and
  // stores the renamed HDR handle back. Does nothing when in.clouds is false (--noclouds).
  // renderSize: the G-buffer / HDR size (Renderer::size()); the graph has no desc lookup at setup.
  void addToGraph(render_graph::RenderGraph& g, const FrameInputs& in, glm::ivec2 renderSize);
  // The two passes on their own: the overlay is a transient RGBA16F of overlaySize(renderSize).
  render_graph::TextureHandle addMarchPass(render_graph::RenderGraph& g, render_graph::TextureHandle depth,
                                           glm::ivec2 renderSize, float time, float planetRadius);
  render_graph::TextureHandle addCompositePass(render_graph::RenderGraph& g, render_graph::TextureHandle hdr,
                                               render_graph::TextureHandle depth,
                                               render_graph::TextureHandle overlay);

  // Immediate GL (tests). The view block (binding 0) must be bound; callers issue their own barriers.
  // planetRadius must equal the view block's cameraPos.w (it sets the wind's angular rate).
  void dispatchMarch(GLuint overlay, GLuint depth, glm::ivec2 overlaySize, float time, float planetRadius) const;
  void dispatchComposite(GLuint hdr, GLuint depth, GLuint overlay, glm::ivec2 size) const;

  glm::ivec2 overlaySize(glm::ivec2 full) const;
  // Quality is fixed at construction; the rest may change any frame.
  const CloudSettings& settings() const { return settings_; }
  void setSettings(const CloudSettings& s);
  GLuint baseNoise() const { return baseNoise_.id(); }
  GLuint detailNoise() const { return detailNoise_.id(); }

private:
  CloudSettings settings_;
  gl::Program marchProg_, compositeProg_;
  gl::Texture baseNoise_, detailNoise_;
};

} // namespace terranaut::passes
