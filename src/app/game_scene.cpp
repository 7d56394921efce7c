// GameScene implementation: simulation step, GPU mirror sync, frame inputs, HUD.
#include "app/game_scene.h"
#include "terranaut_paths.h"

#include "app/atomic_file.h"
#include "app/bench_report.h"
#include "app/hud.h"
#include "astronaut/animation_state_machine.h"
#include "astronaut/fallback_figure.h"
#include "astronaut/gltf_model.h"
#include "astronaut/gpu/astronaut_renderer.h"
#include "game/sun.h"
#include "passes/atmosphere.h"
#include "passes/bloom.h"
#include "passes/clouds.h"
#include "passes/gtao.h"
#include "passes/taa.h"
#include "passes/dynamic_sky.h"
#include "passes/render_data.h"
#include "planet/mesh_export.h"
#include "planet/planet_bench_report.h"
#include "planet/planet_gpu.h"

#include <GLFW/glfw3.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

namespace terranaut::app {
namespace {
passes::DebugView toPasses(DebugView v) { return static_cast<passes::DebugView>(static_cast<int>(v)); }
static_assert(static_cast<int>(QualityLevel::High) == static_cast<int>(passes::Quality::High));
passes::QualitySettings presetFor(const SceneContext& ctx) {
  std::optional<passes::Quality> q;
  if (ctx.options.quality) q = static_cast<passes::Quality>(static_cast<int>(*ctx.options.quality));
  return passes::qualitySettings(passes::defaultQuality(q, ctx.caps.software));
}
static_assert(static_cast<int>(DebugView::Motion) == static_cast<int>(passes::DebugView::Motion));
} // namespace

GameScene::GameScene(const SceneContext& ctx)
    : options_(ctx.options),
      sim_(game::SimOptions{planet::resolveGrid(ctx.options.grid, ctx.caps.software), ctx.options.seed, ctx.options.noExposure, !ctx.windowed}),
      size_(ctx.size), windowed_(ctx.windowed), backend_(ctx.backend), rendererName_(ctx.caps.renderer),
      shaders_(ctx.shaders), software_(ctx.caps.software), quality_(presetFor(ctx)) {
  passes::RendererOptions ro;
  // Shadow texels should roughly match screen texels; llvmpipe pays for every one of them.
  int shadowRes = 512;
  while (shadowRes < 2 * size_.y && shadowRes < 2048) shadowRes *= 2;
  ro.shadowResolution = std::min(software_ ? shadowRes : 2048, quality_.shadowResolutionCap);
  ro.cascades.count = quality_.shadowCascades;
  ro.shadowPcfSide = quality_.shadowPcfSide;
  // llvmpipe's timer queries are garbage: time with glFinish there, and only when benchmarking.
  ro.timing = !software_            ? render_graph::TimingMode::GpuQueries
              : ctx.options.bench ? render_graph::TimingMode::FinishCpu
                                  : render_graph::TimingMode::Off;
  ro.jitter = !ctx.options.noTaa; // TAA resolves the sub-pixel jitter
  auto progress = [&ctx](float p, const char* label) {
    if (ctx.progress) ctx.progress(p, label);
  };
  progress(0.3f, "Building the renderer");
  renderer_ = std::make_unique<passes::Renderer>(ctx.shaders, size_, ro);
  if (ctx.options.bench) renderer_->setStatsHistory(4096);
  planet_ = std::make_unique<planet::PlanetGpu>(ctx.shaders, sim_.density().size());
  renderer_->addGeometry(planet_.get(), [this] { return planet_->buffers(); });
  renderer_->addHook(passes::HookStage::PreGeometry,
                     [this](render_graph::RenderGraph& g, const passes::FrameInputs&) { planet_->addMarchPass(g); });
  progress(0.45f, "Loading the astronaut");
  loadAstronaut(ctx.shaders);
  progress(0.55f, "Computing the atmosphere");
  atmosphere_ = std::make_unique<passes::Atmosphere>(ctx.shaders, quality_.atmosphere);
  atmosphere_->setPlanet(planet::kPlanetRadius, 12.0f);
  sky_ = std::make_unique<passes::DynamicSky>(ctx.shaders, *atmosphere_, 0.7f, quality_.sky);
  passes::CloudSettings cs;
  cs.coverage = 0.38f;
  cs.quality = quality_.clouds;
  progress(0.7f, "Growing clouds");
  clouds_ = std::make_unique<passes::PlanetClouds>(ctx.shaders, cs);
  addSkyHooks();
  taa_ = std::make_unique<passes::Taa>(ctx.shaders);
  bloom_ = std::make_unique<passes::Bloom>(ctx.shaders, quality_.bloom);
  namespace rg = render_graph;
  if (quality_.gtao) { // off: the renderer feeds the lighting a white AO
    gtao_ = std::make_unique<passes::Gtao>(ctx.shaders, quality_.gtaoSettings);
    renderer_->addHook(passes::HookStage::PostGBuffer, [this](rg::RenderGraph& g, const passes::FrameInputs& in) {
      gtao_->addToGraph(g, in, renderer_->size());
    });
  }
  renderer_->addHook(passes::HookStage::PostProcess, [this](rg::RenderGraph& g, const passes::FrameInputs& in) {
    taa_->addToGraph(g, in, renderer_->size()); // TAA first, then bloom on the resolved image
    bloom_->addToGraph(g, in, renderer_->size());
  });
  hud_ = std::make_unique<Hud>(ctx.windowed ? glfwGetCurrentContext() : nullptr);
  progress(0.9f, "Baking the sky"); // the first frame bakes the IBL
}

GameScene::~GameScene() {
  renderer_.reset(); // its hooks and drawer list point into the members below
}

// The player model: --astronaut FILE or the generated asset; on any load error one line names the
// file and the problem, and the built-in fallback figure plays instead.
void GameScene::loadAstronaut(const gl::ShaderLoader& shaders) {
  const std::string path =
      options_.astronaut.empty() ? std::string(TERRANAUT_SOURCE_DIR "/assets/astronaut.glb") : options_.astronaut;
  astronaut::LoadOptions lo;
  if (options_.astronautFix == AstronautFix::Fbx2Gltf) lo.armatureFix = astronaut::ArmatureFix::Fbx2Gltf;
  std::string err;
  auto m = astronaut::tryLoadModel(path, lo, &err);
  if (!m) {
    std::fprintf(stderr, "terranaut: astronaut: %s (drawing the fallback figure)\n", err.c_str());
    m = astronaut::makeFallbackFigure();
  }
  model_ = std::make_unique<astronaut::Model>(std::move(*m));
  animation_ = std::make_unique<astronaut::AnimationStateMachine>(*model_);
  astronautGpu_ = std::make_unique<astronaut::gpu::AstronautRenderer>(*model_, shaders);
  astronautGpu_->attach(*renderer_);
}

// Sky before lighting (the exposure histogram meters the sky too), IBL re-baked through the sun gate,
// aerial perspective over the lit geometry afterwards.
void GameScene::addSkyHooks() {
  namespace rg = render_graph;
  renderer_->addHook(passes::HookStage::PreLighting, [this](rg::RenderGraph& g, const passes::FrameInputs& in) {
    auto& bb = g.blackboard();
    atmosphere_->setSkyViewInputs(in.camera.position, in.towardSun);
    // The first frame bakes the whole IBL; later gate firings re-bake one step per frame into the back
    // set (DynamicSky::requestBake), so walking never costs a whole-bake frame.
    const glm::vec3 bakeAt = sim_.controller().state().position;
    passes::DynamicSky::Handles ibl;
    if (sky_->bakeCount() == 0) {
      ibl = sky_->addBakePass(g, in.towardSun, bakeAt);
    } else {
      if (in.sunMovedPastGate) sky_->requestBake(in.towardSun, bakeAt);
      ibl = sky_->bakeInProgress() ? sky_->addBakeStepPass(g) : sky_->import(g);
    }
    bb.add<passes::IblData>(passes::IblData{ibl.irradiance, ibl.prefiltered, ibl.brdfLut, sky_->prefilteredMips()});
    struct Target {
      rg::TextureHandle hdr;
    };
    const glm::ivec2 size = renderer_->size();
    // Sky and lighting together write every pixel, so the target needs no clear.
    const auto& t = g.addPass<Target>(
        "HdrTarget",
        [&](rg::PassBuilder& b, Target& d) { d.hdr = b.create("hdr", {GL_TEXTURE_2D, GL_RGBA16F, size.x, size.y, 1, 1}); },
        [](const Target&, rg::PassResources&) {});
    const rg::TextureHandle hdr = atmosphere_->addSkyPass(g, t.hdr, bb.get<passes::GBufferData>().depth);
    bb.add<passes::HdrData>(passes::HdrData{hdr, true});
  });
  renderer_->addHook(passes::HookStage::PostLighting, [this](rg::RenderGraph& g, const passes::FrameInputs&) {
    auto& bb = g.blackboard();
    auto& hdr = bb.get<passes::HdrData>();
    hdr.hdr = atmosphere_->addAerialPerspectivePass(g, hdr.hdr, bb.get<passes::GBufferData>().depth);
  });
  renderer_->addHook(passes::HookStage::PostLighting, [this](rg::RenderGraph& g, const passes::FrameInputs& in) {
    clouds_->addToGraph(g, in, renderer_->size());
  });
}

void GameScene::step(const platform::InputState& input, double dt) {
  if (input.pressed(GLFW_KEY_F1)) showHelp_ = !showHelp_;
  sim_.step(input, static_cast<float>(dt));
  const game::Gait& g = sim_.controller().gait();
  animation_->update(astronaut::GaitInput{g.grounded, g.jumping, g.groundSpeed, g.running}, static_cast<float>(dt));
  bakePending_ = bakePending_ || sim_.bakeThisFrame();
  simTime_ += dt;
  dtSinceRender_ += dt;
}

passes::FrameInputs GameScene::frameInputs() const {
  passes::FrameInputs in;
  const auto& cam = sim_.camera();
  in.camera.position = cam.position();
  in.camera.forward = cam.forward();
  in.camera.up = cam.up();
  in.camera.fovY = game::kCamFovY;
  in.camera.nearPlane = game::kCamNear;
  in.towardSun = sim_.towardSunDir();
  in.sunMovedPastGate = bakePending_;
  const auto& hit = sim_.brushHit();
  in.brush.visible = hit.valid;
  in.brush.center = hit.position;
  in.brush.radius = hit.radius;
  in.brush.carve = hit.mode == game::BrushMode::Carve;
  in.autoExposure = sim_.exposureMode() == game::ExposureMode::Auto;
  in.fixedExposure = game::kFixedExposure;
  in.clouds = !options_.noClouds;
  in.taa = !options_.noTaa;
  in.view = toPasses(options_.view);
  in.time = static_cast<float>(simTime_);
  in.frame = frames_;
  in.dt = static_cast<float>(dtSinceRender_ > 0.0 ? dtSinceRender_ : 1.0 / 60.0);
  in.planetRadius = planet::kPlanetRadius;
  in.disableHorizonFade = true; // the player-pinned sun goes below world y=0 on the south (spec §8)
  return in;
}

void GameScene::render(glm::ivec2 size) {
  if (size != size_ && size.x > 0 && size.y > 0) onFramebufferResize(size);
  if (sim_.regenerations() != regenerationsSeen_) { // R: a new planet is a camera cut for TAA
    regenerationsSeen_ = sim_.regenerations();
    taa_->reset();
  }
  planet_->sync(sim_.density());
  const auto& st = sim_.controller().state();
  const glm::mat4 model = glm::translate(glm::mat4(1.0f), st.position) * glm::mat4_cast(sim_.controller().orientation());
  astronautGpu_->setPose(animation_->pose(), model);
  renderer_->render(frameInputs());
  bakePending_ = false;
  dtSinceRender_ = 0.0;
  ++frames_;
}

void GameScene::drawHud(double frameMs) {
  if (options_.noHud) return;
  HudData d;
  d.fps = windowed_ && frameMs > 0.0 ? static_cast<float>(1000.0 / frameMs) : NAN;
  d.frameMs = windowed_ ? static_cast<float>(frameMs) : NAN;
  d.brushRadius = sim_.brush().radius();
  d.brushCarve = sim_.brushHit().mode == game::BrushMode::Carve;
  d.exposureAuto = sim_.exposureMode() == game::ExposureMode::Auto;
  d.exposureValue = game::kFixedExposure;
  const glm::vec2 ll = game::latitudeLongitudeDegrees(sim_.controller().state().up);
  d.latitudeDeg = ll.x;
  d.longitudeDeg = ll.y;
  d.triangleCount = renderer_->triangleCount();
  d.grid = sim_.density().size();
  d.warning = planet_->poolError();
  d.renderer = backend_ + " | " + rendererName_;
  d.quality = std::string(passes::qualityName(quality_.quality));
  d.qualityLines = passes::describeQuality(quality_);
  d.showHelp = showHelp_;
  hud_->render(d, renderer_->outputTexture(), size_);
}

unsigned GameScene::outputTexture() const { return renderer_->outputTexture(); }

void GameScene::onFramebufferResize(glm::ivec2 size) {
  size_ = size;
  renderer_->resize(size);
}

void GameScene::dumpState(nlohmann::json& j) const {
  game::writeDumpState(sim_, j);
  j["march_count"] = planet_->marchCount();
  j["triangle_count"] = renderer_->triangleCount();
  j["quality"] = passes::qualityName(quality_.quality);
  j["sky_view_lut_builds"] = atmosphere_->skyViewBuilds();
  j["terrain_triangles"] = planet_->triangleCount();
  j["terrain_mesh_bytes"] = planet_->meshBytes();
  if (!planet_->poolError().empty()) j["terrain_pool_error"] = planet_->poolError();
  const glm::vec3 o = sim_.density().origin();
  j["density"] = {{"sample0_world", {o.x, o.y, o.z}}, {"cell_size", sim_.density().cellSize()}, {"n", sim_.density().size()}};
  j["animation"] = {{"state", astronaut::gaitStateName(animation_->state())},
                    {"playback_rate", animation_->playbackRate()},
                    {"fade_weight", animation_->fadeWeight()}};
}

bool GameScene::writeExports(std::string& error) {
  if (!options_.exportMesh.empty() && !planet::writePly(options_.exportMesh, planet_->readMesh(), &error)) return false;
  if (!options_.exportDensity.empty() && !planet::writeNpy(options_.exportDensity, sim_.density(), &error)) return false;
  if (!options_.dumpGraph.empty()) {
    std::ostringstream dot;
    renderer_->dumpGraph(dot);
    if (!writeFileAtomic(options_.dumpGraph, dot.str(), &error)) return false;
  }
  return true;
}

std::string GameScene::benchReport(long frames) {
  std::string out;
  // Planet march, edit-to-remesh and mesh memory per grid size (timer query on GPUs, glFinish on llvmpipe).
  out += planet::planetBenchLines(shaders_, options_.seed, software_);
  BenchInfo info{backend_, rendererName_, software_ ? "finish-cpu" : "gpu-queries", size_.x, size_.y, frames,
                 renderer_->triangleCount(), planet_->marchCount()};
  out += app::benchReport(renderer_->stats(), info).dump() + "\n";
  return out;
}

} // namespace terranaut::app
