// runApp: the top-level flow shared by window and headless runs.
#include "app/app.h"
#include "terranaut_paths.h"

#include "app/atomic_file.h"
#include "app/fixed_timestep.h"
#include "app/flag_rules.h"
#include "app/glfw_input.h"
#include "app/image_io.h"
#include "app/options.h"
#include "app/output_check.h"
#include "app/progress_line.h"
#include "app/scene_factory.h"
#include "app/session_tools.h"
#include "app/splash_screen.h"
#include "app/startup_profile.h"
#include "gl/caps.h"
#include "gl/debug_output.h"
#include "gl/object_label.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "gl/program_cache.h"
#include "gl/readback.h"
#include "io/atomic_write.h"
#include "passes/quality.h"
#include "planet/planet_density.h"
#include "platform/gl_context.h"
#include "platform/input_script.h"

#include <GLFW/glfw3.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <optional>
#include <unistd.h>

namespace terranaut::app {
namespace {

double g_msPerFrame = 0.0;
constexpr int kExitOk = 0, kExitUsage = 2, kExitAsset = 3, kExitGl = 4;

platform::Backend toPlatform(Backend b) {
  switch (b) {
  case Backend::Glfw:
    return platform::Backend::Glfw;
  case Backend::Egl:
    return platform::Backend::Egl;
  case Backend::OSMesa:
    return platform::Backend::OSMesa;
  case Backend::Auto:
    break;
  }
  return platform::Backend::Auto;
}

struct RunContext {
  const Options& opt;
  platform::GlContext& ctx;
  gl::GlCaps caps;
  std::string backend;
  StartupProfile& startup;
};

long residentKb() {
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2)
      resident = 0;
    std::fclose(f);
  }
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

void baseState(const RunContext& rc, long frames, nlohmann::json& j) {
  j["frames"] = frames;
  j["backend"] = rc.backend;
  j["renderer"] = rc.caps.renderer;
  j["gl_version"] = rc.caps.version;
  j["context_version"] = std::to_string(rc.caps.major) + "." + std::to_string(rc.caps.minor);
  j["gl_debug_errors"] = gl::debugErrorCount();
  // Soak figures (issue 17): live GL objects per kind in the RAII layer and resident memory.
  nlohmann::json live = {{"total", gl::liveObjectCount()}};
  for (std::size_t k = 0; k < gl::kObjectKinds; ++k)
    live[std::string(gl::objectKindName(gl::ObjectKind(k)))] = gl::liveObjectCount(gl::ObjectKind(k));
  j["gl_live_objects"] = live;
  j["rss_kb"] = residentKb();
  j["wall_ms_per_frame"] = g_msPerFrame;
}

// One --trace line: the frame index and the scene's state fields.
void appendTrace(std::string& trace, long frame, const Scene& scene) {
  nlohmann::json j;
  j["frame"] = frame;
  scene.traceFrame(j);
  trace += j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n"; // paths need not be UTF-8
}

// Screenshot, trace and state dump, written only after the last frame (atomically: no partial files).
int writeOutputs(const RunContext& rc, Scene& scene, long frames, glm::ivec2 size, const std::string& trace) {
  glFinish();
  std::string err;
  io::OutputBatch batch; // every file below is staged, and renamed into place only if all succeed
  if (!rc.opt.screenshot.empty()) {
    auto pixels = gl::readTextureRgba8TopFirst(scene.outputTexture(), size.x, size.y);
    if (!writePng(rc.opt.screenshot, size.x, size.y, pixels, &err)) {
      std::fprintf(stderr, "terranaut: %s\n", err.c_str());
      return kExitAsset;
    }
  }
  if (!rc.opt.trace.empty() && !writeFileAtomic(rc.opt.trace, trace, &err)) {
    std::fprintf(stderr, "terranaut: %s\n", err.c_str());
    return kExitAsset;
  }
  if (!scene.writeExports(err)) {
    std::fprintf(stderr, "terranaut: %s\n", err.c_str());
    return kExitAsset;
  }
  if (rc.opt.bench)
    std::cout << rc.startup.json().dump() << "\n" << scene.benchReport(frames) << std::flush;
  if (!rc.opt.dumpState.empty()) {
    nlohmann::json j;
    baseState(rc, frames, j);
    scene.dumpState(j);
    if (!writeFileAtomic(rc.opt.dumpState,
                         j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n", &err)) {
      std::fprintf(stderr, "terranaut: %s\n", err.c_str());
      return kExitAsset;
    }
  }
  if (!batch.commit(&err)) {
    std::fprintf(stderr, "terranaut: %s\n", err.c_str());
    return kExitAsset;
  }
  if (gl::debugErrorCount() > 0)
    std::fprintf(stderr, "terranaut: %d GL debug error(s), last: %s\n", gl::debugErrorCount(),
                 gl::lastDebugError().c_str());
  return kExitOk;
}

int runHeadless(const RunContext& rc, Scene& scene, std::optional<platform::ScriptPlayer>& script,
                glm::ivec2 size, SessionTools& tools) {
  const long frames =
      static_cast<long>(rc.opt.frames.value_or(tools.defaultFrames().value_or(rc.opt.bench ? 120 : 1)));
  platform::InputState input;
  input.cursorCaptured = true; // scripted mouse deltas always steer the camera
  std::string trace;
  std::string err;
  const auto t0 = std::chrono::steady_clock::now();
  ProgressLine progress(frames, frames > 1 && ProgressLine::stderrIsTerminal());
  rc.startup.mark("first frame");
  tools.startClock();
  for (long f = 0; f < frames; ++f) {
    if (script)
      script->apply(static_cast<std::uint64_t>(f), input);
    tools.beforeStep(static_cast<std::uint64_t>(f), input, true, scene);
    scene.step(input, FixedTimestep::kDt);
    input.endFrame();
    scene.render(size);
    scene.drawHud(0.0);
    if (f == 0)
      rc.startup.finish();
    if (!tools.afterFrame(static_cast<std::uint64_t>(f + 1), scene, size, err)) {
      std::fprintf(stderr, "terranaut: %s\n", err.c_str());
      return kExitAsset;
    }
    if (!rc.opt.trace.empty())
      appendTrace(trace, static_cast<long>(f), scene);
    progress.update(f + 1);
  }
  glFinish();
  // Wall time is reported (smoke tables), never fed to the simulation.
  g_msPerFrame = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() /
                 static_cast<double>(std::max(1L, frames));
  if (!tools.finish(static_cast<std::uint64_t>(frames), scene, err)) {
    std::fprintf(stderr, "terranaut: %s\n", err.c_str());
    return kExitAsset;
  }
  return writeOutputs(rc, scene, frames, size, trace);
}

int runWindowed(const RunContext& rc, Scene& scene, std::optional<platform::ScriptPlayer>& script,
                SessionTools& tools) {
  GLFWwindow* win = rc.ctx.window();
  platform::InputState input;
  const std::optional<std::uint64_t> frameLimit = rc.opt.frames ? rc.opt.frames : tools.defaultFrames();
  std::string err;
  GlfwInput glfwInput(win, input);
  // A replayed script steers the camera and sculpts from its first event, as in headless runs,
  // instead of its first click only capturing the cursor.
  if (script)
    glfwInput.capture();
  gl::Framebuffer readFbo("present.read");
  FixedTimestep clock;
  double last = glfwGetTime();
  std::uint64_t frame = 0;
  glm::ivec2 size = rc.ctx.framebufferSize();
  std::string trace;
  const auto start = std::chrono::steady_clock::now();
  long rendered = 0;
  double lastMs = 0.0;
  rc.startup.mark("first frame");
  while (!rc.ctx.shouldClose()) {
    glfwPollEvents();
    glm::ivec2 resized;
    if (glfwInput.consumeResize(resized) && resized.x > 0 && resized.y > 0) {
      size = resized;
      scene.onFramebufferResize(size);
    }
    double now = glfwGetTime();
    auto t0 = std::chrono::steady_clock::now();
    // A scripted window is a replay: one step per rendered frame, so it renders exactly what the
    // same script renders headless (TAA, exposure and the frame count see the same steps).
    int steps = script ? 1 : clock.advance(now - last);
    last = now;
    for (int i = 0; i < steps; ++i) {
      if (script)
        script->apply(frame, input);
      tools.beforeStep(frame, input, input.cursorCaptured, scene);
      scene.step(input, FixedTimestep::kDt);
      input.endFrame();
      ++frame;
    }
    if (size.x <= 0 || size.y <= 0)
      continue; // minimised
    scene.render(size);
    scene.drawHud(lastMs);
    readFbo.attachColor(0, scene.outputTexture());
    glBlitNamedFramebuffer(readFbo.id(), 0, 0, 0, size.x, size.y, 0, 0, size.x, size.y, GL_COLOR_BUFFER_BIT,
                           GL_NEAREST);
    lastMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    rc.ctx.swapBuffers();
    if (rendered == 0)
      rc.startup.finish();
    ++rendered;
    if (!tools.afterFrame(frame, scene, size, err)) {
      std::fprintf(stderr, "terranaut: %s\n", err.c_str());
      return kExitAsset;
    }
    if (!rc.opt.trace.empty())
      appendTrace(trace, static_cast<long>(frame), scene);
    if (frameLimit && frame >= *frameLimit)
      break;
  }
  if (!tools.finish(frame, scene, err)) {
    std::fprintf(stderr, "terranaut: %s\n", err.c_str());
    return kExitAsset;
  }
  glFinish();
  g_msPerFrame = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
                 static_cast<double>(std::max(1L, rendered));
  return writeOutputs(rc, scene, static_cast<long>(frame), size, trace);
}

} // namespace

static int runAppUnchecked(int argc, const char* const* argv) {
  StartupProfile startup;
  startup.mark("options and script");
  OptionsResult parsed = parseOptions(argc, argv);
  if (!parsed.ok()) {
    std::fprintf(stderr, "terranaut: %s (see --help)\n", parsed.error.c_str());
    return kExitUsage;
  }
  const Options& opt = parsed.options;
  if (opt.help) {
    std::cout << helpText();
    return kExitOk;
  }
  if (const std::string why = checkFlagCombinations(opt); !why.empty()) {
    std::fprintf(stderr, "terranaut: %s (see --help)\n", why.c_str());
    return kExitUsage;
  }
  if (const std::string why = checkOutputPaths(outputPaths(opt), inputPaths(opt)); !why.empty()) {
    std::fprintf(stderr, "terranaut: %s\n", why.c_str());
    return kExitUsage;
  }
  std::string why;
  if (!SessionTools::checkOutputs(opt, why)) {
    std::fprintf(stderr, "terranaut: %s\n", why.c_str());
    return kExitUsage;
  }
  std::optional<platform::ScriptPlayer> script;
  std::optional<ReplayScript> replay;
  const std::string scriptPath = !opt.script.empty()     ? opt.script
                                 : !opt.timedemo.empty() ? opt.timedemo
                                 : opt.bench ? std::string(TERRANAUT_SOURCE_DIR "/assets/scripts/bench.txt")
                                             : "";
  if (!scriptPath.empty()) {
    replay = loadReplayScript(scriptPath, why);
    if (!replay) {
      std::fprintf(stderr, "terranaut: %s\n", why.c_str());
      return kExitAsset;
    }
    script.emplace(replay->script);
  }
  std::unique_ptr<gl::ShaderLoader> shaders;
  try {
    shaders = std::make_unique<gl::ShaderLoader>(opt.shaderDir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "terranaut: %s\n", e.what());
    return kExitAsset;
  }

  platform::ContextRequest req;
  req.backend = toPlatform(opt.backend);
  req.headless = opt.headless || opt.bench || opt.glInfo || !opt.timedemo.empty();
  req.size = opt.size ? glm::ivec2(opt.size->width, opt.size->height) : glm::ivec2(1280, 720);
  req.debug = !opt.noDebug;
  platform::ContextError cerr;
  startup.mark("GL context");
  auto ctx = platform::createContext(req, cerr);
  if (!ctx) {
    std::fprintf(stderr, "terranaut: no usable GL context\n");
    return cerr.exitCode ? cerr.exitCode : kExitGl;
  }
  RunContext rc{opt, *ctx, gl::queryCaps(), platform::backendName(ctx->backend()), startup};
  if (opt.glInfo) {
    std::cout << gl::capsToJson(rc.caps, rc.backend) << "\n";
    return kExitOk;
  }
  if (!opt.noDebug)
    gl::installDebugOutput();
  std::fprintf(stderr, "terranaut: %s backend (%s), GL %d.%d core, %s\n", rc.backend.c_str(),
               ctx->detail().c_str(), rc.caps.major, rc.caps.minor, rc.caps.renderer.c_str());

  const bool windowed = ctx->hasWindow() && !opt.headless;
  glm::ivec2 size = windowed ? ctx->framebufferSize() : req.size;
  if (opt.bench && !opt.size)
    size = {640, 360};
  startup.setExact(opt.bench);
  // Program binaries from the last start (gl/program_cache.h); the directory is made on first store.
  gl::ProgramCache programCache(gl::ProgramCache::defaultDirectory());
  gl::ScopedActiveProgramCache activeCache(programCache);
  std::unique_ptr<Scene> scene;
  try {
    SceneContext sc{opt, *shaders, rc.caps, rc.backend, size, windowed};
    std::unique_ptr<SplashScreen> splash;
    if (windowed)
      splash = std::make_unique<SplashScreen>(*ctx, size);
    sc.progress = [&splash, &startup](float p, const char* label) {
      startup.mark(label);
      if (splash)
        splash->show(p, label);
    };
    sc.progress(0.05f, "Generating the planet");
    gl::ProgramBatch batch; // statuses checked together: the driver may compile them in parallel
    scene = makeScene(sc);
    startup.mark("shader status checks");
    batch.finish();
    startup.setCacheInfo({{"directory", programCache.directory().string()},
                          {"enabled", programCache.enabled()},
                          {"hits", programCache.stats().hits},
                          {"misses", programCache.stats().misses},
                          {"rejected", programCache.stats().rejected},
                          {"stored", programCache.stats().stored},
                          {"parallel_compile", batch.parallel()}});
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "terranaut: out of memory creating the scene at %dx%d\n", size.x, size.y);
    return kExitGl;
  } catch (const UsageError& e) { // a flag value the loaded file contradicts (--clip NAME it lacks)
    std::fprintf(stderr, "terranaut: %s\n", e.what());
    return kExitUsage;
  } catch (const gl::ShaderError& e) {
    std::fprintf(stderr, "terranaut: %s\n", e.what());
    return kExitAsset;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "terranaut: %s\n", e.what());
    return kExitAsset;
  }
  if (!windowed && !opt.headless && opt.screenshot.empty() && !opt.bench && opt.timedemo.empty()) {
    std::fprintf(stderr,
                 "terranaut: no display; rendering headless (use --screenshot FILE to choose the image)\n");
  }
  std::optional<passes::Quality> quality;
  if (opt.quality)
    quality = static_cast<passes::Quality>(static_cast<int>(*opt.quality)); // static_assert: game_scene.cpp
  SessionTools tools(opt, size, planet::resolveGrid(opt.grid, rc.caps.software),
                     std::string(passes::qualityName(passes::defaultQuality(quality, rc.caps.software))),
                     rc.backend, rc.caps.renderer, rc.caps.software ? "finish-cpu" : "gpu-queries");
  tools.setReplay(replay ? &*replay : nullptr);
  int rcode = kExitOk;
  try {
    rcode = windowed ? runWindowed(rc, *scene, script, tools) : runHeadless(rc, *scene, script, size, tools);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "terranaut: out of memory running at %dx%d\n", size.x, size.y);
    rcode = kExitGl;
  } catch (const std::exception& e) { // e.g. a render-graph error in a frame: one line, not terminate()
    std::fprintf(stderr, "terranaut: frame failed: %s\n", e.what());
    rcode = kExitGl;
  }
  scene.reset();
  return rcode;
}

// stdout carries --gl-info, --help and --bench: a write error there (--gl-info > /dev/full) must not
// exit 0, so the stream is flushed and checked before the exit code is final.
int runApp(int argc, const char* const* argv) {
  int code = runAppUnchecked(argc, argv);
  errno = 0;
  std::cout.flush(); // the first failing write sets errno (ENOSPC for /dev/full)
  const int coutErrno = errno;
  if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout) {
    if (coutErrno)
      errno = coutErrno;
    std::fprintf(stderr, "terranaut: cannot write to standard output: %s\n",
                 errno ? std::strerror(errno) : "write error");
    if (code == kExitOk)
      code = kExitAsset;
  }
  return code;
}

} // namespace terranaut::app
