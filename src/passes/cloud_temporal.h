// The low preset's temporal cloud march (CloudQuality::temporal): Clouds.march marches one texel of
// each 2x2 block of the overlay per frame, in a fixed order by frame index, and Clouds.reproject fills
// the other three from last frame's overlay (glsl/clouds/temporal.glsl, reproject.comp.glsl). Here:
// the pass block's C++ mirror, the order, and the CPU mirror of the reprojection maths the tests
// compare the kernel against.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

namespace terranaut::passes {

// Mirror of CloudTemporalBlock (glsl/clouds/temporal.glsl), std140 at PASS_BLOCK.
struct CloudTemporalParams {
  glm::ivec4 lattice{0, 0, 1, 0}; // xy: marched texel of each 2x2 block, z: stride (1 = all texels), w unused
};
static_assert(sizeof(CloudTemporalParams) == 16);

// glsl/clouds/texel_ray.glsl kCloudSkyDistance: the scene distance of a ray that meets nothing.
inline constexpr float kCloudSkyDistance = 1e9f;

// The marched texel of every 2x2 block on frame `frame`: all four within any 4 consecutive frames;
// (0,0) then (1,1), so each pair of frames refreshes one checkerboard colour of the overlay.
glm::ivec2 cloudMarchPhase(std::uint64_t frame);

// Marched lattice points along one axis of an overlay side n for phase p (0 or 1): ceil((n - p) / 2).
inline int cloudLatticeCount(int n, int p) {
  return (n - p + 1) / 2;
}

// CPU mirror of the shader's ray of overlay texel o: through the centre of full pixel
// min(o * stride, full - 1), unprojected with the (jittered) inverse view-projection.
glm::vec3 cloudTexelRay(glm::ivec2 o, int stride, glm::ivec2 fullSize, const glm::mat4& invViewProj,
                        glm::vec3 cameraPos);

// CPU mirror of previousOverlayCoord(): world point p in last frame's overlay (texel centres at
// integers); x = -1e9 when p was behind last frame's camera.
glm::vec2 previousOverlayCoord(glm::vec3 p, const glm::mat4& prevViewProj, glm::vec2 prevJitter,
                               glm::ivec2 fullSize, int stride);

// CPU mirror of sameSurface(): two scene distances within 10% of the larger.
bool cloudSameSurface(float a, float b);

} // namespace terranaut::passes
