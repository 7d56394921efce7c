// ChunkCull: the per-view chunk cull of the planet's draws on the CPU: the view set-up PlanetGpu
// uploads, and the reference of glsl/planet/cull.comp.glsl (same math) that the tests compare the GPU's
// command lists with. Engine-free.
//
// Why each test is conservative (no fragment that could reach a view is dropped):
// - Planes: the frustum's clip planes (the G-buffer) or the shadow map's side planes, pushed out by
//   kPlaneSlack. Nothing outside a clip plane is rasterised. The shadow view has no near/far plane:
//   its casters are depth-clamped, not clipped.
// - The core ball: every cell that touches a ball of radius coreRadius() has eight solid corners, so
//   no triangle lies in the ball and it is on the solid side of the closed surface. A ray from a point
//   in air to the ball therefore crosses a surface triangle facing that point first, which wins the
//   depth test against anything beyond the ball (by at least the chord the kOccluderMargin leaves).
//   The G-buffer view uses it when the camera is in air (its cell has no solid corner); the shadow
//   view always (the light comes from outside the volume): a chunk in the ball's shadow cylinder on
//   the night side never sets a shadow-map texel, so the map is the same without it.
// - A box is hidden when its eight corners are: both hidden regions are convex (the shadow of a ball
//   from a point, and a half-cylinder).
#pragma once

#include "planet/cpu_marcher.h"
#include "planet/mc_gpu_layout.h"
#include "planet/planet_density.h"

#include <glm/glm.hpp>

#include <vector>

namespace terranaut::planet {

inline constexpr float kPlaneSlack = 0.01f;    // world units every plane is pushed outward
inline constexpr float kOccluderMargin = 0.5f; // world units taken off the core ball's radius

// Planes (normalised, slack added) of clip-space x0 <= x/w <= x1, y0 <= y/w <= y1 for rect =
// (x0, y0, x1, y1), and with nearPlane z <= w (reverse-Z [0,1] depth). `eye` and `mode` as CullView.
gpu::CullView clipRectView(const glm::mat4& viewProj, glm::vec4 rect, bool nearPlane, glm::vec3 eye,
                           gpu::CullMode mode);

// Smallest distance from the origin of an air sample (>= 0) in `box` (sample indices), or +infinity
// when the box holds none. PlanetGpu keeps the minimum over every box it uploaded.
float nearestAirSample(const PlanetDensity& density, const DirtyBox& box);
// Radius of the ball the cull may treat as solid, from nearestAirSample's minimum: every cell it
// touches has only solid corners, less kOccluderMargin. 0 when there is none.
float occluderRadius(float nearestAir, float cellSize);

// The eye's cell has no solid corner (outside the volume counts as air).
bool eyeInAir(const DensityGrid& grid, glm::vec3 eye);

// Whether the chunk's draw stays in view `view`. bias > 0 keeps more (planes pushed out, the ball
// shrunk by bias), < 0 fewer: tests bracket the GPU's float rounding with +-bias.
bool cullKeeps(const gpu::CullParams& params, int view, const gpu::ChunkDraw& draw, const DensityGrid& grid,
               float bias = 0.0f);
// The GPU's output: params.counts.y views of params.counts.x commands, view-major.
std::vector<gpu::DrawArraysIndirectCommand> cullReference(const gpu::CullParams& params,
                                                          const std::vector<gpu::ChunkDraw>& draws,
                                                          const DensityGrid& grid, float bias = 0.0f);

} // namespace terranaut::planet
