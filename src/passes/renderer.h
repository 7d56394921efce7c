// Renderer: owns every pass object and the persistent GL state of the frame, and builds the whole
// frame graph in one function, buildFrame() (frame.cpp), from a FrameInputs. Optional stages (sky,
// GTAO, clouds, TAA, bloom) are features chosen at construction; the data flow is described in
// docs/architecture.md.
#pragma once
#include "gl/buffer.h"
#include "gl/shader_loader.h"
#include "gl/texture.h"
#include "passes/aerial_lut.h"
#include "passes/atmosphere.h"
#include "passes/bloom.h"
#include "passes/cascades.h"
#include "passes/clouds.h"
#include "passes/composite_pass.h"
#include "passes/draw_views.h"
#include "passes/dynamic_sky.h"
#include "passes/exposure_pass.h"
#include "passes/geometry_passes.h"
#include "passes/gizmo_pass.h"
#include "passes/gtao.h"
#include "passes/lighting_pass.h"
#include "passes/shading_pass.h"
#include "passes/taa.h"
#include "passes/tile_classify.h"
#include "render_graph/gl_backend.h"
#include "render_graph/render_graph.h"

#include <functional>
#include <iosfwd>
#include <memory>
#include <vector>

namespace terranaut::passes {

class Atmosphere;
class DynamicSky;

// Optional stages of the frame; a stage that is off has no pass object at all.
struct FrameFeatures {
  bool sky = false;    // atmosphere sky + aerial perspective + DynamicSky IBL (planet mode)
  bool gtao = false;   // else AO is a 1x1 white texture
  bool clouds = false; // FrameInputs::clouds still turns it off per frame (--noclouds)
  bool taa = false;    // FrameInputs::taa still turns it off per frame (--notaa)
  bool bloom = false;
};

struct RendererOptions {
  int shadowResolution = 1024; // 2048 on the NVIDIA target
  CascadeParams cascades;      // resolution is overwritten by shadowResolution
  bool shadows = true;
  glm::vec3 skyColor{0.30f, 0.36f, 0.46f}; // HDR sky when no sky pass ran (matches the fallback IBL)
  float litViewExposure = 1.0f;            // --view lit: HDR x this, no tonemap
  MeteringParams metering;
  rg::TimingMode timing = rg::TimingMode::GpuQueries;
  bool jitter = false;   // TAA sub-pixel jitter in the projection (only with features.taa)
  int shadowPcfSide = 4; // PCF kernel side (quality presets: 1 on low)
  // Internal resolution / output resolution: every pass runs at renderSize(), the composite upsamples
  // to size() (bilinear) and the HUD draws at size(). Below 1 on llvmpipe's low preset (quality.cpp).
  float renderScale = 1.0f;
  // Sky, lighting, gizmo and cloud composite in one pass (ShadingPass; the low preset). Needs the sky
  // feature with atmosphereQuality.aerialLut (the aerial perspective folded into the lighting).
  bool mergedShading = false;
  // The Sky and DeferredLighting passes dispatch only over the 8x8 tiles TileClassify found sky or
  // geometry in (src/passes/tile_classify.h; with the sky feature, not with mergedShading). The image is
  // byte-equal either way (tests/passes/tile_classify_test.cpp); off only to compare.
  bool tileClassify = true;
  FrameFeatures features;
  // Drawers cull their draws per view (GeometryDrawer::addCullPass: the planet's chunks). The image is
  // the same either way (tests/planet/chunk_cull_test.cpp); off only to compare.
  bool cullGeometry = true;
  // Per-feature settings, used when the feature is on.
  float planetRadius = 20.0f; // the sky's planet (Atmosphere::setPlanet)
  float atmosphereHeight = 12.0f;
  float atmosphereEarthKm = kEarthAtmosphereKm; // the Earth altitude mapped onto atmosphereHeight
  float skyBakeExposure = 0.7f;                 // DynamicSky panorama exposure
  AtmosphereQuality atmosphereQuality;
  DynamicSkyQuality skyQuality;
  GtaoSettings gtao;
  CloudSettings clouds;
  TaaSettings taa;
  BloomSettings bloom;
  std::function<void(float, const char*)> progress; // start-up steps for the splash (optional)
};

// Tests and tools: adds passes that read the frame's results (readbacks) before the graph runs.
using FrameReadback = std::function<void(rg::RenderGraph&, const FrameResources&)>;

class Renderer {
public:
  Renderer(const gl::ShaderLoader& loader, glm::ivec2 size, RendererOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  void resize(glm::ivec2 size);
  glm::ivec2 size() const { return size_; }             // the output (and HUD) size
  glm::ivec2 renderSize() const { return renderSize_; } // the G-buffer / HDR size (renderScale)
  // Drawers must outlive the renderer or be removed first. Each draws in the G-buffer and shadow
  // passes and may add its own GPU update (march, skinning) at the start of the frame.
  void addGeometry(GeometryDrawer* drawer);
  void removeGeometry(GeometryDrawer* drawer);
  void setIbl(const IblTextures& ibl) { lighting_.setIbl(ibl); }

  void render(const FrameInputs& in);
  // Tests: read-only passes added to every later frame after buildFrame (nothing = none).
  void setReadback(FrameReadback readback) { readback_ = std::move(readback); }
  // The whole frame, march to present, in order (frame.cpp). render() calls it on a fresh graph.
  FrameResources buildFrame(rg::RenderGraph& graph, const FrameInputs& in);
  GLuint outputTexture() const { return output_.id(); } // RGBA8, sRGB-encoded, last render size

  const rg::PassStatsTable& stats() const { return runtime_.stats(); }
  void setTimingMode(rg::TimingMode mode) { runtime_.setTimingMode(mode); }
  void setStatsHistory(std::size_t frames) { runtime_.stats().setHistoryCapacity(frames); }
  void dumpGraph(std::ostream& out) const; // the last compiled frame, Graphviz
  std::vector<std::string> lastExecutionOrder() const;
  std::uint64_t triangleCount() const;

  // Synchronous read-backs (stall; tests and on-demand HUD only).
  ExposureState readExposure() const { return exposure_.readState(); }
  std::vector<std::uint32_t> readHistogram() const { return exposure_.readHistogram(); }
  void resetExposure(float exposure) { exposure_.reset(exposure); }
  const std::array<Cascade, kCascadeCount>& cascades() const { return cascades_; }
  const ViewUniforms& viewUniforms() const { return view_; }
  const DrawViews& drawViews() const { return drawViews_; } // what the last frame culled against
  RendererOptions& options() { return options_; }
  // Feature passes (nullptr when the feature is off), for their settings and state.
  Taa* taa() { return taa_.get(); }
  Gtao* gtao() { return gtao_.get(); }
  Bloom* bloom() { return bloom_.get(); }
  PlanetClouds* clouds() { return clouds_.get(); }
  const PlanetClouds* clouds() const { return clouds_.get(); }
  Atmosphere* atmosphere() { return atmosphere_.get(); }
  DynamicSky* dynamicSky() { return sky_.get(); }

private:
  void updateUniforms(const FrameInputs& in);
  GeometryBufferHandles importGeometry(rg::RenderGraph& graph) const;
  IblData skyIbl(rg::RenderGraph& graph, const FrameInputs& in);
  rg::TextureHandle addMergedShading(rg::RenderGraph& graph, const FrameInputs& in, FrameResources& f);

  RendererOptions options_;
  glm::ivec2 size_, renderSize_;
  rg::GlBackend backend_;
  rg::GraphRuntime runtime_;
  gl::Buffer viewUbo_, shadowUbo_;
  gl::Texture output_, whiteAo_;
  GBufferPass gbuffer_;
  ShadowPass shadow_;
  DeferredLightingPass lighting_;
  AutoExposurePass exposure_;
  BrushGizmoPass gizmo_;
  CompositePass composite_;
  std::unique_ptr<Atmosphere> atmosphere_;
  std::unique_ptr<DynamicSky> sky_;
  std::unique_ptr<AerialLut> aerialLut_; // low preset: aerial perspective folded into the lighting
  std::unique_ptr<ShadingPass>
      shading_; // with mergedShading (on in no preset): sky + lighting + gizmo + cloud composite, one pass
  std::unique_ptr<TileClassifyPass> tiles_; // tileClassify with the sky feature, without mergedShading
  std::unique_ptr<Gtao> gtao_;
  std::unique_ptr<PlanetClouds> clouds_;
  std::unique_ptr<Taa> taa_;
  std::unique_ptr<Bloom> bloom_;
  std::vector<GeometryDrawer*> drawers_;
  FrameReadback readback_;
  std::unique_ptr<rg::RenderGraph> lastGraph_;
  ViewUniforms view_{};
  std::array<Cascade, kCascadeCount> cascades_{};
  DrawViews drawViews_;
  glm::mat4 prevViewProj_{1.0f};
  bool hasPrev_ = false;
};

} // namespace terranaut::passes
