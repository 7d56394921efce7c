// Per-view chunk culling (src/planet/chunk_cull.h, glsl/planet/cull.comp.glsl): the solid core ball
// against a brute-force scan, culled boxes really hidden (ray casts), the GPU's command lists against
// the CPU reference at several camera/sun poses, a cull that culls at the bench pose, and rendering
// with culling byte-equal to rendering without.
#include "gl/debug_output.h"
#include "gl/readback.h"
#include "passes/cascades.h"
#include "passes/draw_views.h"
#include "passes/renderer.h"
#include "planet/chunk_cull.h"
#include "planet/planet_density.h"
#include "planet/planet_gpu.h"
#include "render_graph/gl_backend.h"

#include "common/gl_test_context.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace terranaut::planet {
namespace {

namespace rg = render_graph;

constexpr float kFovY = 1.0471976f; // 60 degrees, the game's
constexpr float kAspect = 16.0f / 9.0f;
constexpr float kNear = 0.1f;

struct Pose {
  const char* name;
  glm::vec3 eye, forward, towardSun;
  int cascades;       // 1 = the low preset's planet-fitted map, 4 = frustum cascades
  bool expectHorizon; // the eye is in air, so the G-buffer view may use the core ball
};

// The bench scene's last frame (--dump-state of assets/scripts/bench.txt at --quality low), the
// horizon seen from low over the ground, a high orbit, a far side-on orbit, and an eye inside the rock.
const Pose kPoses[] = {
    {"bench",
     {13.5727f, 1.93905f, -24.6442f},
     {-0.119532f, -0.672593f, 0.730295f},
     {0.975445f, -0.0327474f, -0.217796f},
     1,
     true},
    {"horizon", {0.0f, 0.0f, 30.5f}, {1.0f, 0.0f, -0.02f}, {0.3f, 0.8f, 0.5f}, 1, true},
    {"orbit_high", {0.0f, 8.0f, 52.0f}, {0.0f, -0.15f, -1.0f}, {-0.6f, 0.2f, 0.77f}, 1, true},
    {"orbit_side", {46.0f, 6.0f, -12.0f}, {-1.0f, -0.1f, 0.3f}, {0.0f, 1.0f, 0.1f}, 4, true},
    {"bench_cascades",
     {13.5727f, 1.93905f, -24.6442f},
     {-0.119532f, -0.672593f, 0.730295f},
     {0.975445f, -0.0327474f, -0.217796f},
     4,
     true},
    {"in_rock", {0.0f, 12.0f, 0.0f}, {0.0f, 0.2f, 1.0f}, {0.0f, 0.0f, 1.0f}, 1, false},
};

glm::vec3 upFor(glm::vec3 eye, glm::vec3 forward) {
  const glm::vec3 radial = glm::length(eye) > 0.0f ? glm::normalize(eye) : glm::vec3(0.0f, 1.0f, 0.0f);
  const glm::vec3 f = glm::normalize(forward);
  const glm::vec3 up = radial - f * glm::dot(radial, f);
  return glm::length(up) > 1e-3f ? glm::normalize(up) : glm::vec3(0.0f, 1.0f, 0.0f);
}

passes::CascadeParams cascadeParams(int count) {
  passes::CascadeParams p;
  p.count = count;
  p.resolution = 512;
  if (count == 1)
    p.worldRadius = kPlanetRadius + 13.0f; // the low preset's planet-fitted map (game_scene.cpp)
  return p;
}

passes::DrawViews viewsFor(const Pose& pose) {
  const glm::vec3 f = glm::normalize(pose.forward), up = upFor(pose.eye, pose.forward);
  const glm::mat4 vp =
      passes::reverseZPerspective(kFovY, kAspect, kNear) * glm::lookAt(pose.eye, pose.eye + f, up);
  const passes::CascadeCamera cam{pose.eye, f, up, kFovY, kAspect, kNear};
  const glm::vec3 sun = glm::normalize(pose.towardSun);
  const auto cascades = passes::computeCascades(cam, sun, cascadeParams(pose.cascades));
  return passes::makeDrawViews(vp, pose.eye, sun, cascades, pose.cascades);
}

int drawn(const std::vector<gpu::DrawArraysIndirectCommand>& all, std::size_t view, std::size_t chunks) {
  int n = 0;
  for (std::size_t c = 0; c < chunks; ++c)
    n += all[view * chunks + c].count > 0 && all[view * chunks + c].instanceCount > 0;
  return n;
}

struct CullEnv {
  PlanetDensity density{64};
  std::unique_ptr<PlanetGpu> gpu;
  rg::GlBackend backend{false};
  rg::GraphRuntime runtime{backend, rg::RuntimeOptions{rg::TimingMode::Off}};

  CullEnv() {
    density.generate(kDefaultSeed);
    gpu = std::make_unique<PlanetGpu>(testing::shaderLoader(), density.size());
  }
  // One frame as Renderer::buildFrame runs it (update, then cull), and a read-back of the lists.
  std::vector<gpu::DrawArraysIndirectCommand> cull(const passes::DrawViews& views) {
    gpu->sync(density);
    rg::RenderGraph graph(runtime);
    const passes::GeometryBuffers b = gpu->buffers();
    passes::DrawerBufferHandles entry{gpu.get(),
                                      graph.importBuffer("Planet.vertices", {b.vertexBytes}, b.vertices),
                                      graph.importBuffer("Planet.indirect", {b.indirectBytes}, b.indirect),
                                      {}};
    gpu->addGpuUpdate(graph, entry);
    gpu->addCullPass(graph, entry, views);
    struct Empty {};
    graph.addPass<Empty>(
        "ReadCulled",
        [&](rg::PassBuilder& pb, Empty&) {
          pb.read(entry.culled, rg::Usage::HostRead);
          pb.sideEffect();
        },
        [](const Empty&, rg::PassResources&) {});
    graph.execute();
    return gpu->readCulled();
  }
};

TEST(ChunkCull, NearestAirSampleIsTheBruteForceMinimum) {
  PlanetDensity d(48);
  d.generate(kDefaultSeed);
  ASSERT_TRUE(d.edit(glm::vec3(0.0f, 17.0f, 0.0f), 4.0f, -30.0f)); // carve a pit toward the core
  for (const DirtyBox& box : {DirtyBox{glm::ivec3(0), glm::ivec3(48)}, DirtyBox{{5, 20, 30}, {40, 44, 47}}}) {
    float brute = std::numeric_limits<float>::infinity();
    for (int z = box.min.z; z < box.max.z; ++z)
      for (int y = box.min.y; y < box.max.y; ++y)
        for (int x = box.min.x; x < box.max.x; ++x)
          if (d.at(x, y, z) >= 0.0f)
            brute = std::min(brute, glm::length(d.worldOf({x, y, z})));
    EXPECT_FLOAT_EQ(nearestAirSample(d, box), brute);
  }
  EXPECT_TRUE(std::isinf(nearestAirSample(d, DirtyBox{{24, 24, 24}, {25, 25, 25}}))) << "the centre is rock";
}

// Every sample within reach of a cell that touches the ball is solid, so the march puts no triangle in it.
TEST(ChunkCull, OccluderBallTouchesOnlySolidCells) {
  PlanetDensity d(64);
  d.generate(kDefaultSeed);
  const float r = occluderRadius(nearestAirSample(d, {glm::ivec3(0), glm::ivec3(64)}), d.cellSize());
  EXPECT_GT(r, 12.0f) << "the generated ground lies well above the occluder";
  EXPECT_LT(r, kPlanetRadius);
  const float reach = r + std::sqrt(3.0f) * d.cellSize();
  for (int z = 0; z < 64; ++z)
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x)
        if (glm::length(d.worldOf({x, y, z})) < reach) {
          ASSERT_LT(d.at(x, y, z), 0.0f) << x << "," << y << "," << z;
        }
}

// What the G-buffer view culls by the core ball is really behind rock: a ray from the eye to points of
// the culled box meets the ground first.
TEST(ChunkCull, HorizonCulledBoxesAreBehindTheGround) {
  PlanetDensity d(64);
  d.generate(kDefaultSeed);
  ChunkGrid grid(64, 8);
  gpu::CullParams p{};
  p.counts = glm::uvec4(static_cast<unsigned>(grid.count()), 1u, 64u, 0u);
  p.originCell = glm::vec4(d.origin(), d.cellSize());
  p.occluder.x = occluderRadius(nearestAirSample(d, {glm::ivec3(0), glm::ivec3(64)}), d.cellSize());
  const glm::vec3 eye(0.0f, 8.0f, 52.0f);
  p.views[0] =
      clipRectView(glm::mat4(1.0f), glm::vec4(-1e9f, -1e9f, 1e9f, 1e9f), false, eye, gpu::kCullEyePoint);
  int culled = 0;
  for (int c = 0; c < grid.count(); ++c) {
    const CellBox cells = grid.cells(c);
    const gpu::ChunkDraw draw{{3, 1, 0, 0}, glm::ivec4(cells.min, 0), glm::ivec4(cells.max, 0)};
    if (cullKeeps(p, 0, draw, gridOf(d)))
      continue;
    ++culled;
    for (int k = 0; k < 27; ++k) {
      const glm::vec3 t(static_cast<float>(k % 3) * 0.5f, static_cast<float>((k / 3) % 3) * 0.5f,
                        static_cast<float>(k / 9) * 0.5f);
      const glm::vec3 point = d.worldOf(cells.min) + t * (d.worldOf(cells.max) - d.worldOf(cells.min));
      const float dist = glm::length(point - eye);
      const auto hit = d.raycast(eye, point - eye, dist);
      ASSERT_TRUE(hit && hit->distance < dist - 1.0f) << "chunk " << c << " point visible from the eye";
    }
  }
  EXPECT_GT(culled, 40) << "the far side of the planet is culled"; // of 512 boxes, most in rock or sky
}

class ChunkCullPose : public ::testing::TestWithParam<Pose> {};

// The GPU's lists equal the CPU reference; the reference with +-1e-3 slack brackets float rounding.
TEST_P(ChunkCullPose, GpuListsMatchTheCpuReference) {
  REQUIRE_GL();
  const Pose& pose = GetParam();
  CullEnv env;
  const std::vector<gpu::DrawArraysIndirectCommand> got = env.cull(viewsFor(pose));
  const gpu::CullParams& params = env.gpu->lastCullParams();
  const std::vector<gpu::ChunkDraw> draws = env.gpu->readDraws();
  const DensityGrid grid = gridOf(env.density);
  const auto loose = cullReference(params, draws, grid, 1e-3f),
             tight = cullReference(params, draws, grid, -1e-3f);
  const std::size_t chunks = params.counts.x;
  ASSERT_EQ(params.counts.y, 1u + static_cast<unsigned>(pose.cascades));
  EXPECT_GT(params.occluder.x, 10.0f);
  EXPECT_EQ(eyeInAir(grid, pose.eye), pose.expectHorizon);
  int borderline = 0;
  for (std::size_t i = 0; i < chunks * params.counts.y; ++i) {
    const gpu::DrawArraysIndirectCommand& c = got[i];
    const gpu::DrawArraysIndirectCommand& full = draws[i % chunks].command;
    ASSERT_EQ(c.count, full.count) << i;
    ASSERT_EQ(c.first, full.first) << i;
    ASSERT_EQ(c.baseInstance, full.baseInstance) << i;
    EXPECT_TRUE(loose[i].instanceCount >= c.instanceCount && c.instanceCount >= tight[i].instanceCount)
        << pose.name << ": view " << i / chunks << " chunk " << i % chunks << " gpu " << c.instanceCount
        << ", cpu " << tight[i].instanceCount << ".." << loose[i].instanceCount;
    borderline += loose[i].instanceCount != tight[i].instanceCount;
  }
  EXPECT_LE(borderline, 1) << "poses should not sit on a cull boundary";
  const auto exact = cullReference(params, draws, grid);
  for (std::size_t v = 0; v < params.counts.y; ++v)
    EXPECT_NEAR(drawn(got, v, chunks), drawn(exact, v, chunks), borderline) << pose.name << " view " << v;
  EXPECT_NO_GL_ERRORS();
}

INSTANTIATE_TEST_SUITE_P(Poses, ChunkCullPose, ::testing::ValuesIn(kPoses),
                         [](const ::testing::TestParamInfo<Pose>& i) { return std::string(i.param.name); });

// The bench pose: the G-buffer draws well under half of the non-empty chunks.
TEST(ChunkCullGpu, CullsMostChunksAtTheBenchPose) {
  REQUIRE_GL();
  CullEnv env;
  const std::vector<gpu::DrawArraysIndirectCommand> got = env.cull(viewsFor(kPoses[0]));
  const std::size_t chunks = env.gpu->chunks().count();
  const int nonEmpty = env.gpu->nonEmptyChunks();
  const int gbuffer = drawn(got, 0, chunks), shadow = drawn(got, 1, chunks);
  std::printf("bench pose: %d non-empty chunks, G-buffer draws %d, shadow %d\n", nonEmpty, gbuffer, shadow);
  EXPECT_LT(gbuffer * 2, nonEmpty);
  EXPECT_LE(shadow, nonEmpty);
  EXPECT_GT(gbuffer, 0);
  EXPECT_EQ(env.gpu->chunksDrawnPerView(), (std::vector<int>{gbuffer, shadow}));
  EXPECT_NO_GL_ERRORS();
}

// The lit frame (G-buffer + shadow map + lighting) with culling equals the frame without, byte for
// byte, at every pose, and the cull really removed chunks there.
TEST(ChunkCullGpu, RenderingWithCullingIsByteEqual) {
  REQUIRE_GL();
  PlanetDensity d(64);
  d.generate(kDefaultSeed);
  PlanetGpu gpu(testing::shaderLoader(), d.size());
  for (const Pose& pose : kPoses) {
    std::vector<std::uint8_t> images[2];
    for (const bool cull : {false, true}) {
      passes::RendererOptions opts;
      opts.shadowResolution = 512;
      opts.timing = rg::TimingMode::Off;
      opts.cascades = cascadeParams(pose.cascades);
      opts.cullGeometry = cull;
      passes::Renderer renderer(testing::shaderLoader(), {192, 108}, opts);
      renderer.addGeometry(&gpu);
      passes::FrameInputs in;
      in.camera.position = pose.eye;
      in.camera.forward = glm::normalize(pose.forward);
      in.camera.up = upFor(pose.eye, pose.forward);
      in.camera.fovY = kFovY;
      in.camera.nearPlane = kNear;
      in.towardSun = glm::normalize(pose.towardSun);
      in.disableHorizonFade = true;
      in.autoExposure = false;
      gpu.sync(d);
      renderer.render(in);
      images[cull] = gl::readTextureRgba8TopFirst(renderer.outputTexture(), 192, 108);
      if (cull) {
        const std::vector<int> perView = gpu.chunksDrawnPerView();
        EXPECT_LT(perView[0], gpu.nonEmptyChunks()) << pose.name << ": the G-buffer view culled nothing";
      }
      renderer.removeGeometry(&gpu);
    }
    std::size_t differ = 0;
    for (std::size_t i = 0; i < images[0].size(); ++i)
      differ += images[0][i] != images[1][i];
    EXPECT_EQ(differ, 0u) << pose.name << ": culling changed the image";
  }
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::planet
