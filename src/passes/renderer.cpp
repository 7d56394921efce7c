// Renderer: the feature passes, per-frame uniforms, the frame's graph life cycle and the persistent GL
// objects. The frame itself is Renderer::buildFrame in frame.cpp.
#include "passes/renderer.h"

#include "gl/caps.h"
#include "passes/atmosphere.h"
#include "passes/dynamic_sky.h"
#include "passes/slots.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <ostream>
#include <stdexcept>

namespace terranaut::passes {

namespace {
// The frame's runtime bounds the frames queued ahead of the GPU to one less than the timer ring, so
// every timestamp pair has landed when its slot is read (render_graph.h, RuntimeOptions).
rg::RuntimeOptions frameRuntimeOptions(rg::TimingMode timing) {
  rg::RuntimeOptions o{timing};
  o.framesInFlight = o.timerFrames - 1;
  return o;
}

glm::ivec2 scaledSize(glm::ivec2 size, float scale) {
  if (!(scale > 0.0f && scale <= 1.0f))
    throw std::invalid_argument("Renderer: renderScale must be in (0, 1]");
  return glm::max(glm::ivec2(glm::round(glm::vec2(size) * scale)), glm::ivec2(1));
}

float halton(int index, int base) {
  float f = 1.0f, r = 0.0f;
  for (int i = index; i > 0; i /= base) {
    f /= static_cast<float>(base);
    r += f * static_cast<float>(i % base);
  }
  return r;
}

// Sky and lighting over TileClassify's lists (tile_classify.h): needs the sky pass to fill the sky tiles.
bool tiledShading(const RendererOptions& o) {
  return o.tileClassify && o.features.sky && !o.mergedShading;
}

bool hasPolygonOffsetClamp() {
  return gl::queryCaps().polygonOffsetClamp && glPolygonOffsetClamp != nullptr;
}
} // namespace

Renderer::Renderer(const gl::ShaderLoader& loader, glm::ivec2 size, RendererOptions options)
    : options_(options), size_(size), renderSize_(scaledSize(size, options.renderScale)),
      backend_(options.timing == rg::TimingMode::GpuQueries),
      runtime_(backend_, frameRuntimeOptions(options.timing)),
      viewUbo_(gl::BufferDesc{sizeof(ViewUniforms), GL_DYNAMIC_STORAGE_BIT, nullptr, "renderer.viewUbo"}),
      shadowUbo_(
          gl::BufferDesc{sizeof(ShadowUniforms), GL_DYNAMIC_STORAGE_BIT, nullptr, "renderer.shadowUbo"}),
      output_({GL_TEXTURE_2D, GL_RGBA8, size.x, size.y, 1, 1}, "renderer.output"),
      whiteAo_(gl::onePixelTexture(GL_R8, {1.0f, 1.0f, 1.0f, 1.0f}, "renderer.whiteAo")),
      shadow_(options.shadowResolution, hasPolygonOffsetClamp()),
      lighting_(loader, options.shadowPcfSide, options.features.sky && options.atmosphereQuality.aerialLut,
                options.cascades.count, !options.features.gtao, tiledShading(options)),
      exposure_(loader), gizmo_(loader), composite_(loader) {
  options_.cascades.resolution = options.shadowResolution;
  auto progress = [&](float p, const char* label) {
    if (options.progress)
      options.progress(p, label);
  };
  const FrameFeatures& f = options.features;
  if (f.sky) {
    progress(0.55f, "Computing the atmosphere");
    atmosphere_ = std::make_unique<Atmosphere>(loader, options.atmosphereQuality, tiledShading(options));
    if (tiledShading(options))
      tiles_ = std::make_unique<TileClassifyPass>(loader);
    atmosphere_->setPlanet(options.planetRadius, options.atmosphereHeight, options.atmosphereEarthKm);
    sky_ = std::make_unique<DynamicSky>(loader, *atmosphere_, options.skyBakeExposure, options.skyQuality);
    if (options.atmosphereQuality.aerialLut)
      aerialLut_ = std::make_unique<AerialLut>(loader);
  }
  if (options.mergedShading) {
    if (!aerialLut_)
      throw std::invalid_argument("Renderer: mergedShading needs the sky feature with the aerial LUT");
    shading_ = std::make_unique<ShadingPass>(loader, lighting_, options.shadowPcfSide, options.cascades.count,
                                             !options.features.gtao);
  }
  if (f.clouds) {
    // The clouds are lit through the atmosphere's transmittance LUT and hazed by its sky view.
    if (!atmosphere_)
      throw std::invalid_argument("Renderer: the clouds feature needs the sky feature");
    progress(0.7f, "Growing clouds");
    clouds_ = std::make_unique<PlanetClouds>(loader, *atmosphere_, options.clouds);
  }
  if (f.gtao)
    gtao_ = std::make_unique<Gtao>(loader, options.gtao);
  if (f.taa)
    taa_ = std::make_unique<Taa>(loader, options.taa);
  if (f.bloom)
    bloom_ = std::make_unique<Bloom>(loader, options.bloom);
}

Renderer::~Renderer() = default;

void Renderer::resize(glm::ivec2 size) {
  if (size == size_)
    return;
  size_ = size;
  renderSize_ = scaledSize(size, options_.renderScale);
  output_ = gl::Texture({GL_TEXTURE_2D, GL_RGBA8, size.x, size.y, 1, 1}, "renderer.output");
}

void Renderer::addGeometry(GeometryDrawer* drawer) {
  drawers_.push_back(drawer);
}

void Renderer::removeGeometry(GeometryDrawer* drawer) {
  std::erase(drawers_, drawer);
}

GeometryBufferHandles Renderer::importGeometry(rg::RenderGraph& graph) const {
  GeometryBufferHandles geo;
  for (GeometryDrawer* d : drawers_) {
    DrawerBufferHandles h{d, {}, {}, {}};
    const GeometryBuffers b = d->buffers();
    const std::string n = d->name();
    if (b.vertices)
      h.vertices = graph.importBuffer(n + ".vertices", {b.vertexBytes}, b.vertices);
    if (b.indirect)
      h.indirect = graph.importBuffer(n + ".indirect", {b.indirectBytes}, b.indirect);
    geo.entries.push_back(h);
  }
  return geo;
}

void Renderer::updateUniforms(const FrameInputs& in) {
  const CameraInputs& cam = in.camera;
  const float aspect = static_cast<float>(size_.x) / static_cast<float>(std::max(1, size_.y)); // output's
  const glm::mat4 view = glm::lookAt(cam.position, cam.position + cam.forward, cam.up);
  const glm::mat4 proj = reverseZPerspective(cam.fovY, aspect, cam.nearPlane);
  glm::vec2 jitter(0.0f);
  if (options_.jitter && in.taa) {
    const int i = static_cast<int>(in.frame % 8) + 1; // Halton(2,3), 8-sample cycle
    jitter = glm::vec2(halton(i, 2) - 0.5f, halton(i, 3) - 0.5f) * 2.0f / glm::vec2(renderSize_);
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
  const glm::vec2 rs(renderSize_);
  u.viewport = glm::vec4(rs, 1.0f / rs);
  u.jitter = glm::vec4(jitter, glm::vec2(view_.jitter));
  u.timeFrame =
      glm::vec4(in.time, static_cast<float>(in.frame), cam.nearPlane, in.disableHorizonFade ? 1.0f : 0.0f);
  view_ = u;
  prevViewProj_ = unjitteredVp;
  hasPrev_ = true;
  viewUbo_.upload(&view_, sizeof(view_));

  CascadeCamera cc{cam.position, cam.forward, cam.up, cam.fovY, aspect, cam.nearPlane};
  cascades_ = computeCascades(cc, in.towardSun, options_.cascades);
  const ShadowUniforms su = packShadowUniforms(cascades_, in.towardSun, options_.shadowResolution,
                                               options_.shadows, options_.cascades.count);
  shadowUbo_.upload(&su, sizeof(su));
  drawViews_ = makeDrawViews(view_.viewProj, cam.position, in.towardSun, cascades_, options_.cascades.count);
}

void Renderer::render(const FrameInputs& in) {
  // Reverse-Z needs [0,1] clip depth; set every frame because other code shares the context.
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  updateUniforms(in);
  glBindBufferBase(GL_UNIFORM_BUFFER, slots::kViewBlock, viewUbo_.id());
  glBindBufferBase(GL_UNIFORM_BUFFER, slots::kShadowBlock, shadowUbo_.id());

  lastGraph_.reset(); // release last frame's graph before the pool hands its objects out again
  auto graph = std::make_unique<rg::RenderGraph>(runtime_);
  const FrameResources frame = buildFrame(*graph, in);
  if (readback_)
    readback_(*graph, frame);
  graph->execute();
  lastGraph_ = std::move(graph);
}

void Renderer::dumpGraph(std::ostream& out) const {
  if (lastGraph_)
    lastGraph_->dumpGraphviz(out);
}

std::vector<std::string> Renderer::lastExecutionOrder() const {
  return lastGraph_ ? lastGraph_->executionOrder() : std::vector<std::string>{};
}

std::uint64_t Renderer::triangleCount() const {
  std::uint64_t n = 0;
  for (const GeometryDrawer* d : drawers_)
    n += d->triangleCount();
  return n;
}

} // namespace terranaut::passes
