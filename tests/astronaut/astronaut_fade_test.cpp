// The astronaut's dithered fade (issue 16): the G-buffer draw at opacity 1, 0.5 and 0 covers all,
// half and none of the figure's pixels, and over 16 frames the per-frame dither offset lets every
// pixel through exactly as often as the opacity says (what TAA averages). Writes the three renders
// to <test output>/astronaut_fade.png for a person to look at.
#include "app/image_io.h"
#include "astronaut/gltf_model.h"
#include "astronaut/gpu/astronaut_renderer.h"
#include "common/gl_test_context.h"
#include "common/test_paths.h"
#include "gl/buffer.h"
#include "gl/debug_output.h"
#include "gl/objects.h"
#include "gl/texture.h"
#include "passes/frame_inputs.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <vector>

namespace terranaut::testing {
namespace {

using namespace astronaut;

constexpr int kW = 96, kH = 128;

// A G-buffer-shaped target (the four outputs of astronaut.frag.glsl) and the view block at binding 0.
struct FadeRig {
  gl::Texture albedo{{GL_TEXTURE_2D, GL_RGBA8, kW, kH}, "fade.albedo"};
  gl::Texture normal{{GL_TEXTURE_2D, GL_RG16F, kW, kH}, "fade.normal"};
  gl::Texture material{{GL_TEXTURE_2D, GL_RG16F, kW, kH}, "fade.material"};
  gl::Texture motion{{GL_TEXTURE_2D, GL_RG16F, kW, kH}, "fade.motion"};
  gl::Framebuffer fb{"fade.gbuffer"};
  gl::Buffer view{gl::BufferDesc{sizeof(passes::ViewUniforms), GL_DYNAMIC_STORAGE_BIT, nullptr, "fade.view"}};

  FadeRig() {
    fb.attachColor(0, albedo.id());
    fb.attachColor(1, normal.id());
    fb.attachColor(2, material.id());
    fb.attachColor(3, motion.id());
    fb.setDrawBuffers(
        {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2, GL_COLOR_ATTACHMENT3});
  }

  // Draws the figure (standing at the origin, 1.8 tall along +Y) seen from 3.2 in front; returns RGBA8.
  std::vector<std::uint8_t> draw(gpu::AstronautRenderer& r, float opacity, int frame) {
    passes::ViewUniforms u{};
    u.view = glm::lookAt(glm::vec3(0.0f, 1.0f, 3.2f), glm::vec3(0.0f, 0.9f, 0.0f), glm::vec3(0, 1, 0));
    u.proj = glm::perspective(glm::radians(45.0f), float(kW) / float(kH), 0.1f, 50.0f);
    u.viewProj = u.proj * u.view;
    u.invViewProj = glm::inverse(u.viewProj);
    u.prevViewProj = u.unjitteredViewProj = u.viewProj;
    u.viewport = {kW, kH, 1.0f / kW, 1.0f / kH};
    u.timeFrame = {0.0f, float(frame), 0.1f, 0.0f};
    view.upload(&u, sizeof(u));
    view.bindBase(GL_UNIFORM_BUFFER, 0);

    glBindFramebuffer(GL_FRAMEBUFFER, fb.id());
    glViewport(0, 0, kW, kH);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    const float zero[4] = {0, 0, 0, 0};
    for (int i = 0; i < 4; ++i)
      glClearNamedFramebufferfv(fb.id(), GL_COLOR, i, zero);
    r.setOpacity(opacity);
    r.drawGBuffer(view.id());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    std::vector<std::uint8_t> rgba(std::size_t(kW) * kH * 4);
    glGetTextureImage(albedo.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(rgba.size()), rgba.data());
    return rgba;
  }
};

bool covered(const std::vector<std::uint8_t>& rgba, std::size_t pixel) {
  return rgba[pixel * 4 + 3] > 127;
}

int coveredCount(const std::vector<std::uint8_t>& rgba) {
  int n = 0;
  for (std::size_t p = 0; p < rgba.size() / 4; ++p)
    n += covered(rgba, p);
  return n;
}

TEST(AstronautFade, OpacityDithersTheCoveredPixels) {
  REQUIRE_GL();
  const Model model = loadModel((sourceDir() / "assets/astronaut.glb").string());
  gpu::AstronautRenderer r(model, shaderLoader());
  r.setPose(restPose(model), glm::mat4(1.0f));
  r.skinNow();
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT); // a test outside the graph issues its own barrier
  FadeRig rig;

  const std::vector<std::uint8_t> full = rig.draw(r, 1.0f, 0), half = rig.draw(r, 0.5f, 0),
                                  none = rig.draw(r, 0.0f, 0);
  const int nFull = coveredCount(full), nHalf = coveredCount(half), nNone = coveredCount(none);
  EXPECT_GT(nFull, kW * kH / 20) << "the figure fills a good part of the frame";
  EXPECT_NEAR(double(nHalf) / nFull, 0.5, 0.06) << nHalf << " of " << nFull;
  EXPECT_EQ(nNone, 0);
  for (std::size_t p = 0; p < full.size() / 4; ++p)
    ASSERT_TRUE(!covered(half, p) || covered(full, p)) << "the dither only removes pixels, pixel " << p;
  EXPECT_EQ(r.opacity(), 0.0f);
  r.setOpacity(2.0f);
  EXPECT_EQ(r.opacity(), 1.0f); // clamped

  // TAA-friendly: the pattern moves every frame, and over 16 frames each covered pixel is drawn in
  // exactly half of them at opacity 0.5 (a fixed pattern would give 0 or 16).
  std::vector<int> hits(full.size() / 4, 0);
  int changed = 0;
  std::vector<std::uint8_t> prev = half;
  for (int f = 0; f < 16; ++f) {
    const std::vector<std::uint8_t> img = rig.draw(r, 0.5f, f);
    for (std::size_t p = 0; p < hits.size(); ++p) {
      hits[p] += covered(img, p);
      changed += f > 0 && covered(img, p) != covered(prev, p);
    }
    prev = img;
  }
  EXPECT_GT(changed, nFull * 15 / 4) << "the dither shifts between frames";
  int exact = 0;
  for (std::size_t p = 0; p < hits.size(); ++p) {
    if (covered(full, p))
      exact += hits[p] == 8;
    else
      ASSERT_EQ(hits[p], 0) << "pixel " << p;
  }
  EXPECT_EQ(exact, nFull);

  // Side by side for a person: opacity 1, 0.5, 0.
  std::vector<std::uint8_t> sheet(std::size_t(kW) * 3 * kH * 4, 0);
  const std::vector<std::uint8_t>* imgs[3] = {&full, &half, &none};
  for (int i = 0; i < 3; ++i)
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        for (int c = 0; c < 4; ++c) // flip: GL rows start at the bottom
          sheet[((std::size_t(y) * kW * 3) + std::size_t(i) * kW + x) * 4 + c] =
              c == 3 ? 255 : (*imgs[i])[((std::size_t(kH - 1 - y) * kW) + x) * 4 + c];
  EXPECT_TRUE(app::writePng(outputDir() / "astronaut_fade.png", kW * 3, kH, sheet));
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::testing
