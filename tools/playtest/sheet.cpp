// Contact sheet: one GameScene per session (a fresh planet each), stepped at 60 Hz and rendered only at
// keyframes (TAA off: keyframes are seconds apart), tiles copied into one RGBA image.
#include "sheet.h"

#include "app/game_scene.h"
#include "app/image_io.h"
#include "app/options.h"
#include "gl/caps.h"
#include "gl/debug_output.h"
#include "gl/readback.h"
#include "gl/shader_loader.h"
#include "platform/gl_context.h"
#include "terranaut_paths.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <vector>

namespace terranaut::playtest {

namespace {

struct Canvas {
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgba;
  void put(const std::vector<std::uint8_t>& tile, int tw, int th, int x0, int y0) {
    for (int y = 0; y < th; ++y)
      std::memcpy(&rgba[(static_cast<std::size_t>(y0 + y) * w + x0) * 4],
                  &tile[static_cast<std::size_t>(y) * tw * 4], static_cast<std::size_t>(tw) * 4);
  }
};

std::vector<std::uint8_t> grab(app::GameScene& scene, glm::ivec2 size) {
  scene.render(size);
  glFinish();
  return gl::readTextureRgba8TopFirst(scene.outputTexture(), size.x, size.y);
}

} // namespace

bool renderSheet(const SheetOptions& o, nlohmann::json& layout, std::string& error) {
  platform::ContextRequest req;
  req.headless = true;
  req.size = {o.tileW, o.tileH};
  platform::ContextError cerr;
  auto ctx = platform::createContext(req, cerr);
  if (!ctx) {
    error = "no usable GL context";
    return false;
  }
  gl::installDebugOutput();
  const gl::GlCaps caps = gl::queryCaps();
  gl::ShaderLoader shaders(TERRANAUT_SOURCE_DIR "/glsl");
  const glm::ivec2 size{o.tileW, o.tileH};
  const std::vector<Session> all = o.sessions ? sessions(o.quick) : std::vector<Session>{};
  const int seeds = static_cast<int>(o.lastSeed - o.firstSeed + 1);
  constexpr int kCols = 4;
  const int spawnRows = (seeds + kCols - 1) / kCols;
  Canvas c;
  c.w = kCols * o.tileW;
  c.h = (spawnRows + static_cast<int>(all.size()) * ((o.keyframes + kCols - 1) / kCols)) * o.tileH;
  c.rgba.assign(static_cast<std::size_t>(c.w) * c.h * 4, 0);
  layout = nlohmann::json::array();

  auto makeScene = [&](std::uint64_t seed, app::Options& opt) {
    opt.seed = seed;
    opt.grid = o.grid;
    opt.noTaa = true;
    opt.noHud = true;
    app::SceneContext sc{opt, shaders, caps, platform::backendName(ctx->backend()), size, false};
    return std::make_unique<app::GameScene>(sc);
  };

  // Spawn views: one scene, R regenerates the next seed and respawns.
  {
    app::Options opt;
    auto scene = makeScene(o.firstSeed, opt);
    for (int i = 0; i < seeds; ++i) {
      platform::InputState in;
      in.cursorCaptured = true;
      if (i > 0)
        in.keysPressed[GLFW_KEY_R] = in.keysDown[GLFW_KEY_R] = true;
      scene->step(in, game::kFixedDt);
      for (int f = 0; f < 30; ++f)
        scene->step(platform::InputState{}, game::kFixedDt);
      c.put(grab(*scene, size), o.tileW, o.tileH, (i % kCols) * o.tileW, (i / kCols) * o.tileH);
      layout.push_back(
          {{"tile", i}, {"seed", scene->simulation().seed()}, {"session", "spawn_view"}, {"frame", 31}});
    }
  }
  int row = spawnRows;
  for (const Session& s : all) {
    app::Options opt;
    auto scene = makeScene(o.sessionSeed, opt);
    int done = 0;
    for (int k = 0; k < o.keyframes; ++k) {
      const int until = s.frames * (k + 1) / o.keyframes;
      for (int f = done; f < until; ++f, ++done) {
        platform::InputState in = s.input(f, scene->simulation());
        scene->step(in, game::kFixedDt);
      }
      c.put(grab(*scene, size), o.tileW, o.tileH, (k % kCols) * o.tileW, (row + k / kCols) * o.tileH);
      layout.push_back({{"tile", static_cast<int>(layout.size())},
                        {"seed", o.sessionSeed},
                        {"session", s.name},
                        {"frame", until}});
    }
    row += (o.keyframes + kCols - 1) / kCols;
  }
  if (gl::debugErrorCount() > 0) {
    error = std::to_string(gl::debugErrorCount()) + " GL debug error(s)";
    return false;
  }
  return app::writePng(o.path, c.w, c.h, c.rgba, &error);
}

} // namespace terranaut::playtest
