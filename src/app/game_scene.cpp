// GameScene implementation: simulation step, GPU mirror sync, frame inputs, HUD.
#include "app/game_scene.h"
#include "terranaut_paths.h"

#include "app/atomic_file.h"
#include "app/bench_report.h"
#include "app/brush_gizmo.h"
#include "app/hud.h"
#include "app/hud_profiler.h"
#include "app/save_slots.h"
#include "astronaut/animation_state_machine.h"
#include "astronaut/fallback_figure.h"
#include "astronaut/gltf_model.h"
#include "astronaut/gpu/astronaut_renderer.h"
#include "game/save_file.h"
#include "game/state_hash.h"
#include "game/sun.h"
#include "planet/mesh_export.h"
#include "planet/planet_bench_report.h"
#include "planet/planet_gpu.h"
#include "planet/world_layout.h"

#include <GLFW/glfw3.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

namespace terranaut::app {
namespace {
passes::DebugView toPasses(DebugView v) {
  return static_cast<passes::DebugView>(static_cast<int>(v));
}
static_assert(static_cast<int>(QualityLevel::High) == static_cast<int>(passes::Quality::High));
passes::QualitySettings presetFor(const SceneContext& ctx) {
  std::optional<passes::Quality> q;
  if (ctx.options.quality)
    q = static_cast<passes::Quality>(static_cast<int>(*ctx.options.quality));
  return passes::qualitySettings(passes::defaultQuality(q, ctx.caps.software));
}
static_assert(static_cast<int>(DebugView::Motion) == static_cast<int>(passes::DebugView::Motion));
} // namespace

GameScene::GameScene(const SceneContext& ctx)
    : options_(ctx.options), sim_(game::SimOptions{planet::resolveGrid(ctx.options.grid, ctx.caps.software),
                                                   ctx.options.seed, ctx.options.noExposure, !ctx.windowed}),
      size_(ctx.size), windowed_(ctx.windowed), backend_(ctx.backend), rendererName_(ctx.caps.renderer),
      shaders_(ctx.shaders), software_(ctx.caps.software), quality_(presetFor(ctx)) {
  startSaves(ctx.windowed); // --load first: a bad file fails before any GL work
  passes::RendererOptions ro;
  // Shadow texels should roughly match the rendered (render-scaled) texels; llvmpipe pays for each.
  const float renderScale = ctx.options.renderScale.value_or(quality_.renderScale);
  int shadowRes = 512;
  while (shadowRes < 2.0f * renderScale * static_cast<float>(size_.y) && shadowRes < 2048)
    shadowRes *= 2;
  // A map fitted to the whole planet (radius ~33) spreads its texels over more than the view: twice the
  // side keeps the astronaut's shadow as sharp as the frustum-fitted near cascade it replaces
  // (tests/game/first_view_test.cpp).
  if (quality_.shadowWorldFit)
    shadowRes *= 2;
  ro.shadowResolution = std::min(software_ ? shadowRes : 2048, quality_.shadowResolutionCap);
  ro.cascades.count = quality_.shadowCascades;
  if (quality_.shadowWorldFit)
    ro.cascades.worldRadius = planet::kPlanetRadius + planet::kShadowBoundAltitude;
  ro.shadowPcfSide = quality_.shadowPcfSide;
  // llvmpipe's timer queries are garbage: time with glFinish there, and only when benchmarking.
  ro.timing = !software_ ? render_graph::TimingMode::GpuQueries
              : ctx.options.bench || !ctx.options.timedemo.empty() || ctx.options.hudProfiler
                  ? render_graph::TimingMode::FinishCpu
                  : render_graph::TimingMode::Off;
  ro.jitter = !ctx.options.noTaa; // TAA resolves the sub-pixel jitter
  ro.features = {.sky = true, .gtao = quality_.gtao, .clouds = true, .taa = true, .bloom = true};
  ro.planetRadius = planet::kPlanetRadius;
  ro.atmosphereHeight = planet::kAtmosphereHeight; // the world layout (src/planet/world_layout.h)
  ro.atmosphereEarthKm = planet::kAtmosphereEarthKm;
  ro.skyBakeExposure = 0.7f;
  ro.gtao = quality_.gtaoSettings; // off (quality_.gtao): the renderer feeds the lighting a white AO
  ro.clouds.coverage = 0.38f;
  ro.clouds.quality = quality_.clouds;
  ro.bloom = quality_.bloom;
  ro.taa = quality_.taa;
  ro.metering.stride = quality_.exposureStride;
  ro.atmosphereQuality = quality_.atmosphere;
  ro.skyQuality = quality_.sky;
  ro.renderScale = renderScale;
  ro.mergedShading = quality_.mergedShading;
  ro.progress = ctx.progress;
  auto progress = [&ctx](float p, const char* label) {
    if (ctx.progress)
      ctx.progress(p, label);
  };
  progress(0.3f, "Loading the astronaut");
  planet_ = std::make_unique<planet::PlanetGpu>(ctx.shaders, sim_.density().size());
  loadAstronaut(ctx.shaders);
  progress(0.45f, "Building the renderer");
  renderer_ = std::make_unique<passes::Renderer>(ctx.shaders, size_, ro);
  if (ctx.options.bench)
    renderer_->setStatsHistory(4096);
  if (!ctx.options.timedemo.empty())
    renderer_->setStatsHistory(16384); // medians over the whole replay
  profiler_ = ctx.options.hudProfiler;
  renderer_->addGeometry(planet_.get());
  renderer_->addGeometry(astronautGpu_.get());
  hud_ = std::make_unique<Hud>(ctx.windowed ? glfwGetCurrentContext() : nullptr);
  progress(0.9f, "Baking the sky"); // the first frame bakes the IBL
}

GameScene::~GameScene() = default;

// The player model: --astronaut FILE or the generated asset; on any load error one line names the
// file and the problem, and the built-in fallback figure plays instead.
void GameScene::loadAstronaut(const gl::ShaderLoader& shaders) {
  const std::string path = options_.astronaut.empty()
                               ? std::string(TERRANAUT_SOURCE_DIR "/assets/astronaut.glb")
                               : options_.astronaut;
  astronaut::LoadOptions lo;
  if (options_.astronautFix == AstronautFix::Fbx2Gltf)
    lo.armatureFix = astronaut::ArmatureFix::Fbx2Gltf;
  std::string err;
  auto m = astronaut::tryLoadModel(path, lo, &err);
  if (!m) {
    std::fprintf(stderr, "terranaut: astronaut: %s (drawing the fallback figure)\n", err.c_str());
    m = astronaut::makeFallbackFigure();
  }
  model_ = std::make_unique<astronaut::Model>(std::move(*m));
  animation_ = std::make_unique<astronaut::AnimationStateMachine>(*model_);
  astronautGpu_ = std::make_unique<astronaut::gpu::AstronautRenderer>(*model_, shaders);
}

// Quick slot, autosave and --load (app/save_slots.h). Throws on a bad --load file (exit 3).
void GameScene::startSaves(bool windowed) {
  const std::filesystem::path dir =
      options_.dataDir.empty() ? defaultDataDirectory() : std::filesystem::path(options_.dataDir);
  saves_ = std::make_unique<SaveSlots>(dir, options_.autosave.value_or(windowed), sim_.changeCount());
  if (options_.load.empty())
    return;
  const SaveOutcome o = loadGameFile(sim_, options_.load);
  if (!o.ok)
    throw std::runtime_error(o.message);
  saves_->noteLoad(o, options_.load, sim_.changeCount());
}

void GameScene::step(const platform::InputState& input, double dt) {
  if (input.pressed(GLFW_KEY_F1))
    showHelp_ = !showHelp_;
  if (windowed_ && input.pressed(GLFW_KEY_F3))
    setProfiler(!profiler_); // headless: --hud-profiler only
  sim_.step(input, static_cast<float>(dt));
  saves_->step(sim_, input, dt);
  const game::Gait& g = sim_.controller().gait();
  animation_->update(astronaut::GaitInput{g.grounded, g.jumping, g.groundSpeed, g.running},
                     static_cast<float>(dt));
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
  in.brush = brushGizmoInputs(sim_.brushHit(), cam.forward()); // aim ray = camera forward (game_state.cpp)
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
  in.bakePosition = sim_.controller().state().position;
  return in;
}

void GameScene::render(glm::ivec2 size) {
  if (size != size_ && size.x > 0 && size.y > 0)
    onFramebufferResize(size);
  if (sim_.regenerations() != regenerationsSeen_) { // R: a new planet is a camera cut for TAA
    regenerationsSeen_ = sim_.regenerations();
    renderer_->taa()->reset();
  }
  planet_->sync(sim_.density());
  const auto& st = sim_.controller().state();
  const glm::mat4 model =
      glm::translate(glm::mat4(1.0f), st.position) * glm::mat4_cast(sim_.controller().orientation());
  astronautGpu_->setPose(animation_->pose(), model);
  astronautGpu_->setOpacity(1.0f -
                            sim_.camera().astronautFade()); // dithered out when the camera is forced close
  renderer_->render(frameInputs());
  bakePending_ = false;
  dtSinceRender_ = 0.0;
  ++frames_;
}

void GameScene::drawHud(double frameMs) {
  if (options_.noHud)
    return;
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
  d.brushKind = std::string(game::brushKindName(sim_.brush().kind()));
  if (sim_.brush().kind() == game::BrushKind::Stamp)
    d.brushKind += " " + std::string(game::stampShapeName(sim_.brush().shape()));
  d.undoDepth = sim_.undoHistory().undoDepth();
  d.redoDepth = sim_.undoHistory().redoDepth();
  d.notice = saves_->notice();
  d.noticeError = saves_->noticeIsError();
  d.recording = windowed_ && status_.recording; // headless images stay free of app state
  if (windowed_)
    d.message = status_.message;
  using Ms = std::chrono::duration<double, std::milli>;
  const double now = Ms(std::chrono::steady_clock::now().time_since_epoch()).count();
  if (profiler_) {
    const double cpuFrame = windowed_ ? frameMs : (lastHudWall_ > 0.0 ? now - lastHudWall_ : 0.0);
    d.profiler =
        buildProfiler(renderer_->stats(), software_ ? "finish-cpu" : "gpu-queries", cpuFrame, hudMs_);
  }
  lastHudWall_ = now;
  const auto t0 = std::chrono::steady_clock::now();
  hud_->render(d, renderer_->outputTexture(), size_);
  if (profiler_) {
    if (software_)
      glFinish(); // finish-cpu, like the passes it sits beside
    hudMs_ = Ms(std::chrono::steady_clock::now() - t0).count();
  }
}

void GameScene::setProfiler(bool on) {
  profiler_ = on;
  // llvmpipe times passes only while something shows them: glFinish per pass serialises the frame.
  if (software_ && !options_.bench && options_.timedemo.empty())
    renderer_->setTimingMode(on ? render_graph::TimingMode::FinishCpu : render_graph::TimingMode::Off);
}

std::string GameScene::stateHash() const {
  return game::hashHex(game::stateHash(sim_));
}

const render_graph::PassStatsTable* GameScene::passStats() const {
  return &renderer_->stats();
}

unsigned GameScene::outputTexture() const {
  return renderer_->outputTexture();
}

void GameScene::onFramebufferResize(glm::ivec2 size) {
  size_ = size;
  renderer_->resize(size);
}

void GameScene::dumpState(nlohmann::json& j) const {
  game::writeDumpState(sim_, j);
  saves_->dumpState(j);
  j["march_count"] = planet_->marchCount();
  j["triangle_count"] = renderer_->triangleCount();
  j["quality"] = passes::qualityName(quality_.quality);
  j["sky_view_lut_builds"] = renderer_->atmosphere()->skyViewBuilds();
  if (const passes::PlanetClouds* c = renderer_->clouds())
    j["cloud_shadow_builds"] = c->shadowMapBuilds();
  j["terrain_triangles"] = planet_->triangleCount();
  j["terrain_mesh_bytes"] = planet_->meshBytes();
  j["terrain_chunks"] = {{"non_empty", planet_->nonEmptyChunks()},
                         {"drawn_per_view", planet_->chunksDrawnPerView()}};
  if (!planet_->poolError().empty())
    j["terrain_pool_error"] = planet_->poolError();
  const glm::vec3 o = sim_.density().origin();
  j["density"] = {{"sample0_world", {o.x, o.y, o.z}},
                  {"cell_size", sim_.density().cellSize()},
                  {"n", sim_.density().size()},
                  {"xxh64", game::checksumHex(game::densityChecksum(sim_.density().data()))}};
  j["state_hash"] = stateHash(); // what a recording's '# end:' line holds
  j["animation"] = {{"state", astronaut::gaitStateName(animation_->state())},
                    {"playback_rate", animation_->playbackRate()},
                    {"fade_weight", animation_->fadeWeight()}};
}

bool GameScene::writeExports(std::string& error) {
  if (!saves_->onExit(sim_, options_.save, error))
    return false;
  if (!options_.exportMesh.empty() && !planet::writePly(options_.exportMesh, planet_->readMesh(), &error))
    return false;
  if (!options_.exportDensity.empty() && !planet::writeNpy(options_.exportDensity, sim_.density(), &error))
    return false;
  if (!options_.dumpGraph.empty()) {
    std::ostringstream dot;
    renderer_->dumpGraph(dot);
    if (!writeFileAtomic(options_.dumpGraph, dot.str(), &error))
      return false;
  }
  return true;
}

std::string GameScene::benchReport(long frames) {
  std::string out;
  // Planet march, edit-to-remesh and mesh memory per grid size (timer query on GPUs, glFinish on llvmpipe).
  out += planet::planetBenchLines(shaders_, options_.seed, software_);
  BenchInfo info{backend_,
                 rendererName_,
                 software_ ? "finish-cpu" : "gpu-queries",
                 size_.x,
                 size_.y,
                 frames,
                 renderer_->triangleCount(),
                 planet_->marchCount()};
  out += app::benchReport(renderer_->stats(), info).dump() + "\n";
  return out;
}

} // namespace terranaut::app
