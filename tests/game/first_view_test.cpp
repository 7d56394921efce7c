// Issue 16 "a first view worth a screenshot", end to end: the game's spawn view rendered headless
// (--view ao / --view shadow, no TAA, no clouds) and read at ground points placed round the astronaut's
// feet by the same deterministic Simulation in-process (so the test knows where they project). The AO
// must darken the ground at the feet while the spawn view's ground as a whole stays open, and the
// astronaut's shadow must lie on the ground on the sun-away side, longer than the feet.
#include "app/image_io.h"
#include "common/test_paths.h"
#include "game/framing.h"
#include "game/game_state.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <vector>

namespace fs = std::filesystem;
namespace tt = terranaut::testing;
using terranaut::app::Image;
using namespace terranaut::game;

namespace {

constexpr int kW = 320, kH = 180, kFrames = 3;

Image render(std::uint64_t seed, const std::string& view, const std::string& quality) {
  const fs::path dir = tt::outputDir() / "first_view";
  fs::create_directories(dir);
  const fs::path png = dir / ("seed" + std::to_string(seed) + "_" + view + "_" + quality + ".png");
  std::string log;
  const int rc =
      tt::runCommand(tt::terranautBinary() + " --headless --backend egl --size " + std::to_string(kW) + "x" +
                         std::to_string(kH) + " --nohud --notaa --noclouds --frames " +
                         std::to_string(kFrames) + " --seed " + std::to_string(seed) + " --quality " +
                         quality + " --view " + view + " --screenshot " + png.string(),
                     &log);
  EXPECT_EQ(rc, 0) << log;
  auto img = terranaut::app::readPng(png);
  EXPECT_TRUE(img) << png;
  return img ? *img : Image{};
}

// The state the binary reaches after kFrames idle steps (the simulation is deterministic).
struct SpawnView {
  Simulation sim;
  explicit SpawnView(std::uint64_t seed) : sim(options(seed)) {
    for (int f = 0; f < kFrames; ++f)
      sim.step(terranaut::platform::InputState{});
  }
  static SimOptions options(std::uint64_t seed) {
    SimOptions o;
    o.seed = seed;
    return o;
  }

  // The ground under foot + offset (offset in the tangent plane), if the camera sees it unblocked by
  // the astronaut; returns its pixel.
  std::optional<glm::ivec2> groundPixel(glm::vec3 offset) const {
    const ControllerState& s = sim.controller().state();
    const glm::vec3 above = s.position + offset + s.up * 2.0f;
    auto hit = sim.density().raycast(above, -s.up, 4.0f);
    if (!hit)
      return std::nullopt;
    const OrbitCamera& cam = sim.camera();
    const glm::vec3 p = hit->position, eye = cam.position();
    // Hidden behind the figure, or behind terrain, is no ground sample.
    const AstronautProxy proxy = astronautProxy(s.position, s.up);
    const float len = glm::length(p - eye);
    for (float t = 0.0f; t < len - 0.3f; t += 0.05f) {
      const glm::vec3 q = eye + (p - eye) * (t / len);
      if (distanceToProxy(q, proxy) < 0.05f)
        return std::nullopt;
    }
    if (auto h = sim.density().raycast(eye, (p - eye) / len, len); h && h->distance < len - 0.3f)
      return std::nullopt;
    const glm::vec3 d = p - eye;
    const float z = glm::dot(d, cam.forward());
    if (z <= 0.1f)
      return std::nullopt;
    const float th = std::tan(0.5f * kCamFovY), aspect = static_cast<float>(kW) / kH;
    const float nx = glm::dot(d, cam.right()) / (z * th * aspect), ny = glm::dot(d, cam.up()) / (z * th);
    const glm::ivec2 px{static_cast<int>((nx * 0.5f + 0.5f) * kW), static_cast<int>((0.5f - ny * 0.5f) * kH)};
    if (px.x < 1 || px.y < 1 || px.x >= kW - 1 || px.y >= kH - 1)
      return std::nullopt;
    return px;
  }
};

// The debug views write sRGB-encoded grey: back to the linear term.
float linear(const Image& im, glm::ivec2 p) {
  const float c = im.pixel(p.x, p.y)[0] / 255.0f;
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

// Mean linear value over the ground ring foot + radius * (cos a, sin a) in the tangent plane.
struct Ring {
  float mean = 0.0f;
  int n = 0;
};
Ring ring(const SpawnView& v, const Image& im, float radius, glm::vec3 e0, glm::vec3 e1, float from = 0.0f,
          float to = 6.2832f) {
  Ring r;
  for (int i = 0; i < 24; ++i) {
    const float a = from + (to - from) * (static_cast<float>(i) + 0.5f) / 24.0f;
    if (auto px = v.groundPixel(radius * (std::cos(a) * e0 + std::sin(a) * e1))) {
      r.mean += linear(im, *px);
      ++r.n;
    }
  }
  if (r.n > 0)
    r.mean /= static_cast<float>(r.n);
  return r;
}

class FirstView : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(FirstView, AoDarkensTheGroundAtTheFeetAndLeavesOpenGroundLit) {
  const std::uint64_t seed = GetParam();
  const SpawnView v(seed);
  const ControllerState& s = v.sim.controller().state();
  const glm::vec3 e0 = s.heading, e1 = glm::normalize(glm::cross(s.up, s.heading));
  for (const char* quality : {"medium", "high"}) {
    const Image ao = render(seed, "ao", quality);
    ASSERT_TRUE(ao.valid());
    const Ring feet = ring(v, ao, 0.45f, e0, e1);
    // Open ground: the median of every ground pixel of the view (most of it is far from anything).
    std::vector<float> ground;
    const Image depth = render(seed, "depth", quality);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        if (depth.pixel(x, y)[0] > 0)
          ground.push_back(linear(ao, {x, y}));
    ASSERT_GT(ground.size(), static_cast<size_t>(kW * kH / 5)) << "the spawn view must show ground";
    std::nth_element(ground.begin(), ground.begin() + ground.size() / 2, ground.end());
    const float open = ground[ground.size() / 2];
    std::printf("seed %llu %s: AO at the feet %.2f (%d px), median ground %.2f\n",
                static_cast<unsigned long long>(seed), quality, feet.mean, feet.n, open);
    ASSERT_GE(feet.n, 6) << quality;
    EXPECT_LT(feet.mean, 0.8f) << quality;
    EXPECT_GT(open, 0.9f) << quality;
  }
}

TEST_P(FirstView, AstronautShadowLiesOnTheGroundAwayFromTheSun) {
  const std::uint64_t seed = GetParam();
  const SpawnView v(seed);
  const ControllerState& s = v.sim.controller().state();
  glm::vec3 away = -towardSun(s.up);
  away = glm::normalize(away - glm::dot(away, s.up) * s.up);
  const glm::vec3 side = glm::normalize(glm::cross(s.up, away));
  for (const char* quality : {"low", "high"}) {
    const Image sh = render(seed, "shadow", quality);
    ASSERT_TRUE(sh.valid());
    // The figure's width round the sun-away line, 0.9 to 1.5 units out (the shadow of the old
    // 64-degree sun ended at 0.9), against the same points on the sunward side.
    Ring shadow{}, lit{};
    for (float d : {0.9f, 1.2f, 1.5f})
      for (float a : {-0.08f, 0.0f, 0.08f}) {
        if (auto px = v.groundPixel(d * (std::cos(a) * away + std::sin(a) * side)))
          shadow.mean += linear(sh, *px), ++shadow.n;
        if (auto px = v.groundPixel(d * (-std::cos(a) * away + std::sin(a) * side)))
          lit.mean += linear(sh, *px), ++lit.n;
      }
    ASSERT_GE(shadow.n, 3) << quality << ": the sun-away ground must be in view";
    ASSERT_GE(lit.n, 3) << quality;
    shadow.mean /= static_cast<float>(shadow.n);
    lit.mean /= static_cast<float>(lit.n);
    std::printf("seed %llu %s: shadow term 0.9-1.5 units sun-away %.2f (%d px), sunward %.2f (%d px)\n",
                static_cast<unsigned long long>(seed), quality, shadow.mean, shadow.n, lit.mean, lit.n);
    EXPECT_LT(shadow.mean, 0.45f) << quality;
    EXPECT_GT(lit.mean, 0.8f) << quality;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, FirstView, ::testing::Values(1u, 2u));

} // namespace
