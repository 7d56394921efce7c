// Renderer: builds, compiles and executes the whole frame graph from a FrameInputs each frame:
// [hooks: PreGeometry] -> Shadow.cascade0..3 -> GBuffer -> [PostGBuffer: GTAO] -> [PreLighting: sky]
// -> DeferredLighting -> Exposure.histogram/adapt -> BrushGizmo -> [PostLighting: clouds]
// -> [PostProcess: TAA, bloom] -> Composite | DebugView. Later passes plug in through hooks.
#pragma once
#include "gl/buffer.h"
#include "gl/shader_loader.h"
#include "gl/texture.h"
#include "passes/cascades.h"
#include "passes/composite_pass.h"
#include "passes/exposure_pass.h"
#include "passes/geometry_passes.h"
#include "passes/gizmo_pass.h"
#include "passes/lighting_pass.h"
#include "render_graph/gl_backend.h"
#include "render_graph/render_graph.h"

#include <functional>
#include <iosfwd>
#include <memory>
#include <vector>

namespace terranaut::passes {

// GL buffers a drawer pulls from; imported each frame so passes can declare them (0 = none).
struct GeometryBuffers {
  GLuint vertices = 0;
  std::size_t vertexBytes = 0;
  GLuint indirect = 0;
  std::size_t indirectBytes = 0;
};
using GeometryBuffersFn = std::function<GeometryBuffers()>; // asked every frame (buffers may grow)

enum class HookStage { PreGeometry, PostGBuffer, PreLighting, PostLighting, PostProcess };
// A hook adds passes; it finds inputs and publishes results on graph.blackboard() (render_data.h).
using GraphHook = std::function<void(rg::RenderGraph&, const FrameInputs&)>;

struct RendererOptions {
  int shadowResolution = 1024;   // 2048 on the NVIDIA target
  CascadeParams cascades;        // resolution is overwritten by shadowResolution
  bool shadows = true;
  glm::vec3 skyColor{0.30f, 0.36f, 0.46f}; // HDR sky when no sky pass ran (matches the fallback IBL)
  float litViewExposure = 1.0f;  // --view lit: HDR x this, no tonemap
  MeteringParams metering;
  rg::TimingMode timing = rg::TimingMode::GpuQueries;
  bool jitter = false;           // TAA sub-pixel jitter in the projection (off until TAA lands)
  int shadowPcfSide = 4;         // PCF kernel side (quality presets: 2 on low)
};

class Renderer {
public:
  Renderer(const gl::ShaderLoader& loader, glm::ivec2 size, RendererOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  void resize(glm::ivec2 size);
  glm::ivec2 size() const { return size_; }
  // Drawers must outlive the renderer or be removed first.
  void addGeometry(GeometryDrawer* drawer, GeometryBuffersFn buffers = {});
  void removeGeometry(GeometryDrawer* drawer);
  void addHook(HookStage stage, GraphHook hook);
  void setIbl(const IblTextures& ibl) { lighting_.setIbl(ibl); }

  void render(const FrameInputs& in);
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
  RendererOptions& options() { return options_; }

private:
  struct DrawerEntry {
    GeometryDrawer* drawer;
    GeometryBuffersFn buffers;
  };
  void updateUniforms(const FrameInputs& in);
  void runHooks(HookStage stage, rg::RenderGraph& graph, const FrameInputs& in);

  RendererOptions options_;
  glm::ivec2 size_;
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
  std::vector<DrawerEntry> drawers_;
  std::vector<std::pair<HookStage, GraphHook>> hooks_;
  std::unique_ptr<rg::RenderGraph> lastGraph_;
  ViewUniforms view_{};
  std::array<Cascade, kCascadeCount> cascades_{};
  glm::mat4 prevViewProj_{1.0f};
  bool hasPrev_ = false;
};

} // namespace terranaut::passes
