// Renderer: per-frame uniforms, the frame graph's pass order, and the persistent GL objects.
#include "passes/renderer.h"

#include "gl/caps.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <ostream>

namespace terranaut::passes {

namespace {
float halton(int index, int base) {
  float f = 1.0f, r = 0.0f;
  for (int i = index; i > 0; i /= base) {
    f /= static_cast<float>(base);
    r += f * static_cast<float>(i % base);
  }
  return r;
}

gl::Texture makeWhite(const char* label) {
  gl::Texture t({GL_TEXTURE_2D, GL_R8, 1, 1, 1, 1}, label);
  const std::uint8_t one = 255;
  t.upload(0, GL_RED, GL_UNSIGNED_BYTE, &one);
  return t;
}

bool hasPolygonOffsetClamp() {
  return gl::queryCaps().polygonOffsetClamp && glPolygonOffsetClamp != nullptr;
}
} // namespace

Renderer::Renderer(const gl::ShaderLoader& loader, glm::ivec2 size, RendererOptions options)
    : options_(options), size_(size), backend_(options.timing == rg::TimingMode::GpuQueries),
      runtime_(backend_, rg::RuntimeOptions{options.timing}),
      viewUbo_(gl::BufferDesc{sizeof(ViewUniforms), GL_DYNAMIC_STORAGE_BIT, nullptr, "renderer.viewUbo"}),
      shadowUbo_(gl::BufferDesc{sizeof(ShadowUniforms), GL_DYNAMIC_STORAGE_BIT, nullptr, "renderer.shadowUbo"}),
      output_({GL_TEXTURE_2D, GL_RGBA8, size.x, size.y, 1, 1}, "renderer.output"), whiteAo_(makeWhite("renderer.whiteAo")),
      shadow_(options.shadowResolution, hasPolygonOffsetClamp()), lighting_(loader, options.shadowPcfSide), exposure_(loader),
      gizmo_(loader), composite_(loader) {
  options_.cascades.resolution = options.shadowResolution;
}

Renderer::~Renderer() = default;

void Renderer::resize(glm::ivec2 size) {
  if (size == size_) return;
  size_ = size;
  output_ = gl::Texture({GL_TEXTURE_2D, GL_RGBA8, size.x, size.y, 1, 1}, "renderer.output");
}

void Renderer::addGeometry(GeometryDrawer* drawer, GeometryBuffersFn buffers) {
  drawers_.push_back({drawer, std::move(buffers)});
}

void Renderer::removeGeometry(GeometryDrawer* drawer) {
  std::erase_if(drawers_, [drawer](const DrawerEntry& e) { return e.drawer == drawer; });
}

void Renderer::addHook(HookStage stage, GraphHook hook) { hooks_.emplace_back(stage, std::move(hook)); }

void Renderer::runHooks(HookStage stage, rg::RenderGraph& graph, const FrameInputs& in) {
  for (auto& [s, hook] : hooks_)
    if (s == stage) hook(graph, in);
}

void Renderer::updateUniforms(const FrameInputs& in) {
  const CameraInputs& cam = in.camera;
  const float aspect = static_cast<float>(size_.x) / static_cast<float>(std::max(1, size_.y));
  const glm::mat4 view = glm::lookAt(cam.position, cam.position + cam.forward, cam.up);
  const glm::mat4 proj = reverseZPerspective(cam.fovY, aspect, cam.nearPlane);
  glm::vec2 jitter(0.0f);
  if (options_.jitter && in.taa) {
    const int i = static_cast<int>(in.frame % 8) + 1; // Halton(2,3), 8-sample cycle
    jitter = glm::vec2(halton(i, 2) - 0.5f, halton(i, 3) - 0.5f) * 2.0f / glm::vec2(size_);
  }
  glm::mat4 jittered = proj;
  jittered[2][0] += jitter.x; // shifts clip x by jitter * w, i.e. NDC by jitter
  jittered[2][1] += jitter.y;
  const glm::mat4 unjitteredVp = proj * view;
  ViewUniforms u{};
  u.view = view;
  u.proj = jittered;
  u.viewProj = jittered * view;
  u.invViewProj = glm::inverse(u.viewProj);
  u.prevViewProj = hasPrev_ ? prevViewProj_ : unjitteredVp;
  u.unjitteredViewProj = unjitteredVp;
  u.cameraPos = glm::vec4(cam.position, in.planetRadius);
  u.towardSun = glm::vec4(glm::normalize(in.towardSun), in.sunIntensity);
  u.sunColor = glm::vec4(in.sunColor, 0.0f);
  u.viewport = glm::vec4(size_.x, size_.y, 1.0f / static_cast<float>(size_.x), 1.0f / static_cast<float>(size_.y));
  u.jitter = glm::vec4(jitter, glm::vec2(view_.jitter));
  u.timeFrame = glm::vec4(in.time, static_cast<float>(in.frame), cam.nearPlane, in.disableHorizonFade ? 1.0f : 0.0f);
  view_ = u;
  prevViewProj_ = unjitteredVp;
  hasPrev_ = true;
  viewUbo_.upload(&view_, sizeof(view_));

  CascadeCamera cc{cam.position, cam.forward, cam.up, cam.fovY, aspect, cam.nearPlane};
  cascades_ = computeCascades(cc, in.towardSun, options_.cascades);
  const ShadowUniforms su =
      packShadowUniforms(cascades_, in.towardSun, options_.shadowResolution, options_.shadows, options_.cascades.count);
  shadowUbo_.upload(&su, sizeof(su));
}

void Renderer::render(const FrameInputs& in) {
  // Reverse-Z needs [0,1] clip depth; set every frame because other code shares the context.
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  updateUniforms(in);
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, viewUbo_.id());
  glBindBufferBase(GL_UNIFORM_BUFFER, 1, shadowUbo_.id());

  lastGraph_.reset(); // release last frame's graph before the pool hands its objects out again
  auto graph = std::make_unique<rg::RenderGraph>(runtime_);
  rg::Blackboard& bb = graph->blackboard();

  std::vector<GeometryDrawer*> drawers;
  GeometryBufferHandles& geo = bb.add<GeometryBufferHandles>();
  for (const DrawerEntry& e : drawers_) {
    drawers.push_back(e.drawer);
    GeometryBufferHandles::Entry h{e.drawer, {}, {}};
    if (e.buffers) {
      const GeometryBuffers b = e.buffers();
      const std::string n = e.drawer->name();
      if (b.vertices) h.vertices = graph->importBuffer(n + ".vertices", {b.vertexBytes}, b.vertices);
      if (b.indirect) h.indirect = graph->importBuffer(n + ".indirect", {b.indirectBytes}, b.indirect);
    }
    geo.entries.push_back(h);
  }

  runHooks(HookStage::PreGeometry, *graph, in);
  shadow_.addToGraph(*graph, cascades_, drawers, options_.cascades.count);
  gbuffer_.addToGraph(*graph, size_, drawers, viewUbo_.id());
  runHooks(HookStage::PostGBuffer, *graph, in);
  if (!bb.has<AoData>())
    bb.add<AoData>(AoData{graph->importTexture("ao.white", whiteAo_.desc(), whiteAo_.id())});
  runHooks(HookStage::PreLighting, *graph, in);
  lighting_.addToGraph(*graph, size_, options_.skyColor);

  ExposureSettings es;
  es.autoExposure = in.autoExposure;
  es.fixedExposure = in.fixedExposure;
  es.dt = in.dt;
  es.metering = options_.metering;
  exposure_.addToGraph(*graph, es);

  gizmo_.addToGraph(*graph, in.brush, viewUbo_.id());
  runHooks(HookStage::PostLighting, *graph, in);
  runHooks(HookStage::PostProcess, *graph, in);

  const rg::TextureHandle out = graph->importTexture("output", output_.desc(), output_.id());
  composite_.addToGraph(*graph, in.view, out, options_.skyColor, options_.litViewExposure);

  graph->compile();
  graph->execute();
  // The app samples, blits or reads the output next, and tests read the exposure SSBO.
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT |
                  GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  lastGraph_ = std::move(graph);
}

void Renderer::dumpGraph(std::ostream& out) const {
  if (lastGraph_) lastGraph_->dumpGraphviz(out);
}

std::vector<std::string> Renderer::lastExecutionOrder() const {
  return lastGraph_ ? lastGraph_->executionOrder() : std::vector<std::string>{};
}

std::uint64_t Renderer::triangleCount() const {
  std::uint64_t n = 0;
  for (const DrawerEntry& e : drawers_) n += e.drawer->triangleCount();
  return n;
}

} // namespace terranaut::passes
