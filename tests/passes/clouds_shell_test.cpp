// Cloud shell traversal: the CPU kernel against analytic answers for a camera below / inside / above
// the shell, the GPU twin (glsl/clouds/shell.glsl) against the CPU one, and the wind frame.
#include "common/gl_test_context.h"
#include "gl/buffer.h"
#include "gl/debug_output.h"
#include "gl/program.h"
#include "passes/clouds_shell.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace terranaut::passes {
namespace {

constexpr float kIn = 29.5f, kOut = 31.5f;

TEST(CloudShell, BelowTheShellLooksFromInnerExitToOuterExit) {
  // Straight up from r = 21: inner sphere left at 29.5 - 21, outer at 31.5 - 21.
  const ShellRange up = shellRange({0, 21, 0}, {0, 1, 0}, kIn, kOut);
  EXPECT_NEAR(up.t0, kIn - 21.0f, 1e-4f);
  EXPECT_NEAR(up.t1, kOut - 21.0f, 1e-4f);
  // Horizontal: Pythagoras on both spheres.
  const ShellRange side = shellRange({0, 21, 0}, {1, 0, 0}, kIn, kOut);
  EXPECT_NEAR(side.t0, std::sqrt(kIn * kIn - 21.0f * 21.0f), 1e-3f);
  EXPECT_NEAR(side.t1, std::sqrt(kOut * kOut - 21.0f * 21.0f), 1e-3f);
  EXPECT_GT(side.length(), up.length()); // a lower ray crosses more cloud
  EXPECT_EQ(cloudStepCount(up.length(), kOut - kIn, 16, 64), 16);
}

TEST(CloudShell, InsideTheShellStopsAtTheInnerSphereOrTheOuterExit) {
  const glm::vec3 ro(0, 30.5f, 0);
  const ShellRange up = shellRange(ro, {0, 1, 0}, kIn, kOut);
  EXPECT_FLOAT_EQ(up.t0, 0.0f);
  EXPECT_NEAR(up.t1, 1.0f, 1e-4f);
  const ShellRange down = shellRange(ro, {0, -1, 0}, kIn, kOut);
  EXPECT_FLOAT_EQ(down.t0, 0.0f);
  EXPECT_NEAR(down.t1, 1.0f, 1e-4f); // hits the inner sphere first, not the far side
  // Tangent to the inner sphere's horizon: stays in the shell until the outer exit, a long span.
  const ShellRange graze = shellRange(ro, {1, 0, 0}, kIn, kOut);
  EXPECT_NEAR(graze.t1, std::sqrt(kOut * kOut - 30.5f * 30.5f), 1e-3f);
  EXPECT_GT(graze.length(), 3.0f * (kOut - kIn));
  EXPECT_EQ(cloudStepCount(graze.length(), kOut - kIn, 16, 64), 16); // ~9.8 by the formula: clamped up
  EXPECT_EQ(cloudStepCount(1000.0f, kOut - kIn, 16, 64), 64);
}

TEST(CloudShell, AboveTheShellEntersTheOuterSphereAndStopsAtTheFirstBoundary) {
  const glm::vec3 ro(0, 40, 0);
  const ShellRange down = shellRange(ro, {0, -1, 0}, kIn, kOut);
  EXPECT_NEAR(down.t0, 40.0f - kOut, 1e-4f);
  EXPECT_NEAR(down.t1, 40.0f - kIn, 1e-4f);
  EXPECT_TRUE(shellRange(ro, {0, 1, 0}, kIn, kOut).empty()); // looking away
  EXPECT_TRUE(shellRange(ro, {1, 0, 0}, kIn, kOut).empty()); // passes above the shell (40 > 31.5)
  // A chord through the shell that misses the inner sphere: outer entry to outer exit.
  const glm::vec3 far(-40, 30.5f, 0);
  const ShellRange chord = shellRange(far, {1, 0, 0}, kIn, kOut);
  const float half = std::sqrt(kOut * kOut - 30.5f * 30.5f);
  EXPECT_NEAR(chord.t0, 40.0f - half, 1e-3f);
  EXPECT_NEAR(chord.t1, 40.0f + half, 1e-3f);
  // The long chord is above the minimum: the formula itself, ceil(15.7 / 0.8) = 20.
  const int expected = static_cast<int>(std::ceil(2.0f * half / (0.4f * (kOut - kIn))));
  EXPECT_GT(expected, 16);
  EXPECT_EQ(cloudStepCount(chord.length(), kOut - kIn, 16, 64), expected);
}

TEST(CloudShell, WindFrameIsARotationThatMovesTheFieldAtTheRequestedSpeed) {
  const float radius = 30.5f, speed = 0.5f, t = 7.0f;
  const glm::mat3 m0 = cloudNoiseFrame(0.0f, speed, radius);
  const glm::mat3 m1 = cloudNoiseFrame(t, speed, radius);
  const glm::mat3 i = glm::transpose(m1) * m1;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      EXPECT_NEAR(i[c][r], c == r ? 1.0f : 0.0f, 1e-5f);
  // No lattice axis of the noise lines up with a world axis.
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      EXPECT_LT(std::abs(m0[c][r]), 0.99f);
  // The feature sampled at p at time 0 is found at p' at time t, where p' = W p: an equator point
  // of the wind axis moves speed * t along the sphere.
  const glm::vec3 axis = glm::normalize(kCloudWindAxis);
  const glm::vec3 p = glm::normalize(glm::cross(axis, glm::vec3(1, 0, 0))) * radius;
  const glm::vec3 q0 = m0 * p;
  const glm::vec3 moved = glm::transpose(m1) * q0; // world point whose noise coordinate is q0 at t
  EXPECT_NEAR(glm::length(moved), radius, 1e-3f);
  EXPECT_NEAR(glm::distance(moved, p), 2.0f * radius * std::sin(speed * t / radius * 0.5f), 1e-3f);
  EXPECT_NEAR(glm::dot(moved - p, axis), 0.0f, 1e-3f); // drift about the axis, not along it
}

struct Probe {
  glm::vec4 origin, direction;
};

TEST(CloudShell, GpuTwinMatchesCpu) {
  REQUIRE_GL();
  std::vector<Probe> probes;
  std::vector<ShellRange> cpu;
  // Origins below, inside and above the shell; directions over a Fibonacci sphere.
  for (float r : {21.0f, 29.0f, 30.5f, 31.4f, 35.0f, 60.0f})
    for (int k = 0; k < 40; ++k) {
      const float z = 1.0f - (k + 0.5f) / 20.0f;
      const float phi = 2.39996323f * k;
      const glm::vec3 d(std::sqrt(1 - z * z) * std::cos(phi), z, std::sqrt(1 - z * z) * std::sin(phi));
      const glm::vec3 o = glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f)) * r;
      probes.push_back({glm::vec4(o, kIn), glm::vec4(d, kOut)});
      cpu.push_back(shellRange(o, d, kIn, kOut));
    }
  gl::Buffer in({.size = probes.size() * sizeof(Probe), .data = probes.data(), .label = "test.probes"});
  gl::Buffer out({.size = probes.size() * sizeof(glm::vec4), .label = "test.results"});
  const gl::Program prog = gl::Program::compute(testing::shaderLoader(), "clouds/shell_probe.comp.glsl");
  glProgramUniform1i(prog.id(), prog.uniform("uCount"), static_cast<int>(probes.size()));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, in.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, out.id());
  prog.use();
  prog.dispatchCovering(static_cast<int>(probes.size()));
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  const auto gpu = out.readAll<glm::vec4>();
  int hits = 0;
  for (size_t i = 0; i < cpu.size(); ++i) {
    const bool gpuEmpty = !(gpu[i].y > gpu[i].x);
    ASSERT_EQ(gpuEmpty, cpu[i].empty()) << "probe " << i;
    if (cpu[i].empty())
      continue;
    ++hits;
    EXPECT_NEAR(gpu[i].x, cpu[i].t0, 1e-3f * (1.0f + cpu[i].t0)) << "probe " << i;
    EXPECT_NEAR(gpu[i].y, cpu[i].t1, 1e-3f * (1.0f + cpu[i].t1)) << "probe " << i;
    EXPECT_EQ(static_cast<int>(gpu[i].z), cloudStepCount(cpu[i].length(), kOut - kIn, 16, 64))
        << "probe " << i;
  }
  EXPECT_GT(hits, 100);
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::passes
