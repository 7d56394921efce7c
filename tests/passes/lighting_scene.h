// The fixed lighting test scene: a small test sphere resting on a radius-20 "planet" sphere, a
// fixed camera and sun, rendered by a Renderer at a small size. Shared by the tests/passes tests.
#pragma once
#include "app/image_io.h"
#include "common/gl_test_context.h"
#include "gl/debug_output.h"
#include "gl/readback.h"
#include "passes/renderer.h"
#include "passes/test_sphere_drawer.h"

#include <memory>

namespace terranaut::testing {

inline constexpr glm::ivec2 kSceneSize{256, 144};

struct LightingScene {
  explicit LightingScene(glm::ivec2 size = kSceneSize, passes::RendererOptions options = makeOptions())
      : renderer(shaderLoader(), size, options),
        spheres(shaderLoader(),
                {{glm::vec3(0.0f), 20.0f, glm::vec3(0.45f, 0.55f, 0.35f), 0.85f, 0.0f, {64, 128}},
                 {glm::vec3(0.0f, 21.7f, 0.0f), 1.8f, glm::vec3(0.8f, 0.35f, 0.25f), 0.35f, 0.0f, {24, 48}},
                 {glm::vec3(3.2f, 20.8f, 1.5f), 1.0f, glm::vec3(0.9f, 0.9f, 0.92f), 0.2f, 1.0f, {16, 32}}}) {
    renderer.addGeometry(&spheres);
    inputs.camera.position = glm::vec3(1.5f, 25.0f, 9.0f);
    inputs.camera.forward = glm::normalize(glm::vec3(0.0f, 21.0f, 0.0f) - inputs.camera.position);
    inputs.camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    inputs.camera.fovY = glm::radians(55.0f);
    inputs.towardSun = glm::normalize(glm::vec3(0.55f, 0.8f, 0.35f));
    inputs.autoExposure = false; // goldens must not depend on adaptation history
    inputs.disableHorizonFade = true;
  }
  static passes::RendererOptions makeOptions() {
    passes::RendererOptions o;
    o.shadowResolution = 1024;
    o.timing = render_graph::TimingMode::Off;
    return o;
  }
  app::Image render(passes::DebugView view = passes::DebugView::Final) {
    inputs.view = view;
    renderer.render(inputs);
    ++inputs.frame;
    const glm::ivec2 s = renderer.size();
    app::Image img(s.x, s.y);
    img.rgba = gl::readTextureRgba8TopFirst(renderer.outputTexture(), s.x, s.y);
    return img;
  }

  passes::Renderer renderer;
  passes::TestSphereDrawer spheres;
  passes::FrameInputs inputs;
};

} // namespace terranaut::testing
