// PlanetGpu per frame: march only on dirty frames, dirty-row upload equal to the CPU field, graph
// barriers between march, write_commands and the draws, the host's triangle count, G-buffer/shadow draws and
// the full renderer with the planet plugged in.
#include "gl/debug_output.h"
#include "gl/readback.h"
#include "passes/renderer.h"
#include "planet/planet_density.h"
#include "planet/planet_gpu.h"
#include "render_graph/barriers.h"
#include "render_graph/gl_backend.h"

#include "common/gl_test_context.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <set>

namespace terranaut::planet {
namespace {

namespace rg = render_graph;

struct GraphEnv {
  rg::GlBackend backend{false};
  rg::GraphRuntime runtime{backend, rg::RuntimeOptions{rg::TimingMode::Off}};
  std::vector<std::string> frame(PlanetGpu& gpu, PlanetDensity& d) {
    gpu.sync(d);
    rg::RenderGraph graph(runtime);
    gpu.addMarchPass(graph);
    graph.compile();
    graph.execute();
    return graph.executionOrder();
  }
};

bool sameBytes(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(PlanetGpuFrame, CleanFramesDoNotMarch) {
  REQUIRE_GL();
  PlanetDensity d(48);
  d.generate(kDefaultSeed);
  PlanetGpu gpu(testing::shaderLoader(), d.size());
  GraphEnv env;
  EXPECT_EQ(gpu.marchCount(), 0u);
  const std::vector<std::string> first = env.frame(gpu, d);
  EXPECT_EQ(gpu.marchCount(), 1u);
  EXPECT_EQ(first, (std::vector<std::string>{"PlanetMC.march", "PlanetMC.writeCommands"}));
  for (int i = 0; i < 5; ++i)
    EXPECT_TRUE(env.frame(gpu, d).empty()) << "clean frame " << i << " marched";
  EXPECT_EQ(gpu.marchCount(), 1u);
  EXPECT_EQ(gpu.lastUpload().bytes, 0u);

  ASSERT_TRUE(d.edit(glm::vec3(0.0f, 20.0f, 0.0f), 3.0f, 5.0f));
  env.frame(gpu, d);
  EXPECT_EQ(gpu.marchCount(), 2u);
  for (int i = 0; i < 3; ++i)
    env.frame(gpu, d);
  EXPECT_EQ(gpu.marchCount(), 2u);
  EXPECT_NO_GL_ERRORS();
}

TEST(PlanetGpuFrame, DirtyRowUploadMirrorsTheFieldByteForByte) {
  REQUIRE_GL();
  PlanetDensity d(64);
  d.generate(kDefaultSeed);
  PlanetGpu gpu(testing::shaderLoader(), d.size());
  GraphEnv env;
  env.frame(gpu, d);
  EXPECT_EQ(gpu.lastUpload().bytes, d.data().size() * sizeof(float)) << "the first sync uploads everything";
  EXPECT_TRUE(sameBytes(gpu.readDensityMirror(), d.data()));

  ASSERT_TRUE(d.edit(glm::vec3(5.0f, 19.0f, -3.0f), 3.0f, 6.0f));
  const DirtyBox box = d.dirty();
  ASSERT_FALSE(box.empty());
  // Before the sync the mirror must differ, or the byte comparison below proves nothing.
  EXPECT_FALSE(sameBytes(gpu.readDensityMirror(), d.data()));
  env.frame(gpu, d);
  EXPECT_FALSE(d.isDirty());
  EXPECT_TRUE(sameBytes(gpu.readDensityMirror(), d.data()));
  const glm::ivec3 ext = box.max - box.min;
  EXPECT_EQ(gpu.lastUpload().ranges, static_cast<std::size_t>(ext.z)) << "one range per z-slab";
  EXPECT_EQ(gpu.lastUpload().bytes, static_cast<std::size_t>(ext.z * ext.y * d.size()) * sizeof(float));

  // Edits at the volume corners and a regenerate (everything dirty) still mirror exactly.
  ASSERT_TRUE(d.edit(glm::vec3(-kVolumeHalfExtent), 6.0f, 9.0f));
  ASSERT_TRUE(d.edit(glm::vec3(kVolumeHalfExtent), 6.0f, -9.0f));
  env.frame(gpu, d);
  EXPECT_TRUE(sameBytes(gpu.readDensityMirror(), d.data()));
  d.generate(7);
  env.frame(gpu, d);
  EXPECT_TRUE(sameBytes(gpu.readDensityMirror(), d.data()));
  EXPECT_EQ(gpu.marchCount(), 4u);
  EXPECT_NO_GL_ERRORS();
}

TEST(PlanetGpuFrame, GraphOrdersDrawsAfterTheMarchWithBarriers) {
  REQUIRE_GL();
  PlanetDensity d(32);
  d.generate(kDefaultSeed);
  PlanetGpu gpu(testing::shaderLoader(), d.size());
  GraphEnv env;
  gpu.sync(d);
  rg::RenderGraph graph(env.runtime);
  // What Renderer::buildFrame does: import the drawer's buffers and pass its handles to the update,
  // which stores the written versions back.
  const passes::GeometryBuffers b = gpu.buffers();
  passes::DrawerBufferHandles entry{&gpu,
                                    graph.importBuffer("Planet.vertices", {b.vertexBytes}, b.vertices),
                                    graph.importBuffer("Planet.indirect", {b.indirectBytes}, b.indirect),
                                    {}};
  gpu.addGpuUpdate(graph, entry);
  struct Empty {};
  graph.addPass<Empty>(
      "Draw",
      [&](rg::PassBuilder& pb, Empty&) {
        pb.read(entry.vertices, rg::Usage::VertexPull);
        pb.read(entry.indirect, rg::Usage::IndirectArgs);
        pb.sideEffect();
      },
      [](const Empty&, rg::PassResources&) {});
  graph.compile();
  EXPECT_EQ(graph.executionOrder(),
            (std::vector<std::string>{"PlanetMC.march", "PlanetMC.writeCommands", "Draw"}));
  EXPECT_TRUE(graph.barriersBefore("PlanetMC.writeCommands") & GL_SHADER_STORAGE_BARRIER_BIT);
  const GLbitfield draw = graph.barriersBefore("Draw");
  EXPECT_TRUE(draw & GL_COMMAND_BARRIER_BIT) << rg::barrierBitsToString(draw);
  // glMemoryBarrier is global: the one before writeCommands already makes the march's vertex stores
  // visible to the vertex pull, and the graph does not repeat it.
  EXPECT_TRUE((graph.barriersBefore("PlanetMC.writeCommands") | draw) & GL_SHADER_STORAGE_BARRIER_BIT);
  graph.execute();
  EXPECT_NO_GL_ERRORS();
}

// The host's table count is the drawn count, with no read-back: right after the first march it equals
// what the GPU wrote.
TEST(PlanetGpuFrame, TriangleCountIsTheHostsExactCount) {
  REQUIRE_GL();
  PlanetDensity d(48);
  d.generate(kDefaultSeed);
  PlanetGpu gpu(testing::shaderLoader(), d.size());
  EXPECT_EQ(gpu.triangleCount(), 0u);
  GraphEnv env;
  env.frame(gpu, d);
  EXPECT_EQ(gpu.triangleCount(), gpu.readMesh().size() / 3);
  EXPECT_EQ(gpu.triangleCount(), countTriangles(gridOf(d)));
  EXPECT_GT(gpu.triangleCount(), 0u);
  EXPECT_NO_GL_ERRORS();
}

// Octahedral decode (glsl/lib/octahedral.glsl) for reading the G-buffer normal back.
glm::vec3 octDecode(glm::vec2 e) {
  glm::vec3 n(e, 1.0f - std::abs(e.x) - std::abs(e.y));
  const float t = std::clamp(-n.z, 0.0f, 1.0f);
  n.x += n.x >= 0.0f ? -t : t;
  n.y += n.y >= 0.0f ? -t : t;
  return glm::normalize(n);
}

TEST(PlanetGpuFrame, DrawsTheGBufferAndShadowDepth) {
  REQUIRE_GL();
  PlanetDensity d(48);
  d.generate(kDefaultSeed);
  PlanetGpu gpu(testing::shaderLoader(), d.size());
  GraphEnv env;
  env.frame(gpu, d);

  constexpr int kW = 96, kH = 64;
  const glm::vec3 eye(0.0f, 0.0f, 48.0f);
  passes::ViewUniforms u{};
  u.view = glm::lookAt(eye, glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  u.proj = passes::reverseZPerspective(glm::radians(60.0f), float(kW) / kH, 0.1f);
  u.viewProj = u.unjitteredViewProj = u.prevViewProj = u.proj * u.view;
  u.invViewProj = glm::inverse(u.viewProj);
  u.cameraPos = glm::vec4(eye, kPlanetRadius);
  gl::Buffer ubo(gl::BufferDesc{sizeof(u), GL_DYNAMIC_STORAGE_BIT, &u, "test.view"});

  auto tex = [](GLenum fmt, int w, int h) {
    GLuint t = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &t);
    glTextureStorage2D(t, 1, fmt, w, h);
    return t;
  };
  const GLuint albedo = tex(GL_RGBA8, kW, kH), normal = tex(GL_RG16F, kW, kH), material = tex(GL_RG8, kW, kH),
               motion = tex(GL_RG16F, kW, kH), depth = tex(GL_DEPTH_COMPONENT32F, kW, kH);
  gl::Framebuffer fbo("test.gbuffer");
  fbo.attachColor(0, albedo);
  fbo.attachColor(1, normal);
  fbo.attachColor(2, material);
  fbo.attachColor(3, motion);
  fbo.attachDepth(depth);
  fbo.setDrawBuffers(
      {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2, GL_COLOR_ATTACHMENT3});
  ASSERT_TRUE(fbo.complete());
  const float zero[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4; ++i)
    glClearNamedFramebufferfv(fbo.id(), GL_COLOR, i, zero);
  glClearNamedFramebufferfv(fbo.id(), GL_DEPTH, 0, zero);
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
  glViewport(0, 0, kW, kH);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  gpu.drawGBuffer(ubo.id());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);

  std::vector<std::uint8_t> rgba(kW * kH * 4);
  std::vector<float> nrm(kW * kH * 2), mot(kW * kH * 2);
  glGetTextureImage(albedo, 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(rgba.size()), rgba.data());
  glGetTextureImage(normal, 0, GL_RG, GL_FLOAT, static_cast<GLsizei>(nrm.size() * 4), nrm.data());
  glGetTextureImage(motion, 0, GL_RG, GL_FLOAT, static_cast<GLsizei>(mot.size() * 4), mot.data());
  const int centre = (kH / 2) * kW + kW / 2;
  EXPECT_EQ(rgba[centre * 4 + 3], 255) << "the planet covers the centre";
  EXPECT_EQ(rgba[3], 0) << "the corner is empty space";
  EXPECT_GT(glm::dot(octDecode({nrm[centre * 2], nrm[centre * 2 + 1]}), glm::vec3(0, 0, 1)), 0.2f);
  std::set<std::uint32_t> colours;
  int greenish = 0, covered = 0;
  for (int i = 0; i < kW * kH; ++i) {
    if (rgba[i * 4 + 3] == 0)
      continue;
    ++covered;
    colours.insert(rgba[i * 4] | rgba[i * 4 + 1] << 8 | rgba[i * 4 + 2] << 16);
    greenish += rgba[i * 4 + 1] > rgba[i * 4] + 20;
    ASSERT_EQ(mot[i * 2], 0.0f) << "static terrain, static camera";
    ASSERT_EQ(mot[i * 2 + 1], 0.0f);
  }
  EXPECT_GT(covered, kW * kH / 4);
  EXPECT_GT(colours.size(), 50u) << "slope, altitude and block tint should vary the albedo";
  EXPECT_GT(greenish, covered / 10) << "grass on the flats";

  // Depth-only cascade draw: conventional depth, light looking down -z.
  const GLuint shadow = tex(GL_DEPTH_COMPONENT32F, 64, 64);
  gl::Framebuffer sfbo("test.shadow");
  sfbo.attachDepth(shadow);
  glNamedFramebufferDrawBuffer(sfbo.id(), GL_NONE);
  const float one = 1.0f;
  glClearNamedFramebufferfv(sfbo.id(), GL_DEPTH, 0, &one);
  glBindFramebuffer(GL_FRAMEBUFFER, sfbo.id());
  glViewport(0, 0, 64, 64);
  glDepthFunc(GL_LESS);
  const glm::mat4 light = glm::ortho(-34.0f, 34.0f, -34.0f, 34.0f, 1.0f, 100.0f) *
                          glm::lookAt(glm::vec3(0, 0, 50), glm::vec3(0.0f), glm::vec3(0, 1, 0));
  gpu.drawShadow(light, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  std::vector<float> sd(64 * 64);
  glGetTextureImage(shadow, 0, GL_DEPTH_COMPONENT, GL_FLOAT, static_cast<GLsizei>(sd.size() * 4), sd.data());
  EXPECT_LT(sd[32 * 64 + 32], 0.4f) << "the planet's near side is ~25 units from the light";
  EXPECT_GT(sd[32 * 64 + 32], 0.1f);
  EXPECT_EQ(sd[0], 1.0f) << "the corner of the light's view is empty";
  GLuint texs[] = {albedo, normal, material, motion, depth, shadow};
  glDeleteTextures(6, texs);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  EXPECT_NO_GL_ERRORS();
}

TEST(PlanetGpuFrame, RendererMarchesAsTheDrawersGpuUpdateAndDraws) {
  REQUIRE_GL();
  PlanetDensity d(48);
  d.generate(kDefaultSeed);
  PlanetGpu gpu(testing::shaderLoader(), d.size());
  passes::RendererOptions opts;
  opts.shadowResolution = 256;
  opts.timing = rg::TimingMode::Off;
  passes::Renderer renderer(testing::shaderLoader(), {96, 64}, opts);
  renderer.addGeometry(&gpu);
  passes::FrameInputs in;
  in.camera.position = glm::vec3(0.0f, 0.0f, 48.0f);
  in.camera.forward = glm::vec3(0.0f, 0.0f, -1.0f);
  in.view = passes::DebugView::Albedo;

  gpu.sync(d);
  renderer.render(in);
  const std::vector<std::string> order = renderer.lastExecutionOrder();
  ASSERT_GE(order.size(), 4u);
  EXPECT_EQ(order[0], "PlanetMC.march");
  EXPECT_EQ(order[1], "PlanetMC.writeCommands");
  EXPECT_EQ(order[2], "PlanetCull");
  EXPECT_EQ(order[3], "Shadow.cascade0");
  const std::vector<std::uint8_t> img = gl::readTextureRgba8TopFirst(renderer.outputTexture(), 96, 64);
  const int centre = (32 * 96 + 48) * 4;
  EXPECT_GT(img[centre] + img[centre + 1] + img[centre + 2], 0) << "terrain albedo at the centre";

  gpu.sync(d); // clean frame: no march passes, the cached mesh is drawn again
  renderer.render(in);
  const std::vector<std::string> clean = renderer.lastExecutionOrder();
  EXPECT_EQ(std::count(clean.begin(), clean.end(), "PlanetMC.march"), 0);
  EXPECT_EQ(gpu.marchCount(), 1u);
  const std::vector<std::uint8_t> again = gl::readTextureRgba8TopFirst(renderer.outputTexture(), 96, 64);
  EXPECT_EQ(again, img) << "a clean frame draws the same terrain";
  EXPECT_EQ(renderer.triangleCount(), gpu.readMesh().size() / 3);
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::planet
