// Engine-free kernels of the planet cloud pass: the spherical-shell ray range, the adaptive step
// count and the wind/noise frame. Mirrored in glsl/clouds/shell.glsl; the GPU test compares the two.
#pragma once

#include <glm/glm.hpp>

namespace terranaut::passes {

// Ray parameter range [t0, t1] inside the shell rInner <= |p| <= rOuter. Only the first contiguous
// stretch ahead of the origin counts (one range per ray, as in spec §7); empty() when the ray misses.
struct ShellRange {
  float t0 = 0.0f;
  float t1 = -1.0f;
  bool empty() const { return !(t1 > t0); }
  float length() const { return empty() ? 0.0f : t1 - t0; }
};

// ro: ray origin relative to the planet centre; rd: unit direction. Three cases by |ro|:
// below the shell: leave the inner sphere (its far hit) and exit the outer sphere;
// inside: start at 0 and stop at the nearer of the inner sphere ahead and the outer exit;
// above: enter the outer sphere and stop at the first boundary after it.
ShellRange shellRange(glm::vec3 ro, glm::vec3 rd, float rInner, float rOuter);

// clamp(ceil(span / (thickness * 0.4)), minSteps, maxSteps): a ray straight through the shell gets
// minSteps, a grazing one up to maxSteps.
int cloudStepCount(float span, float thickness, int minSteps, int maxSteps);

// The frame the noise is sampled in: q = noiseFrame(time, ...) * p. A fixed rotation about a generic
// axis (no world axis lines up with the noise lattice) composed with the wind, a rotation of the
// field about kWindAxis through the planet centre by windSpeed * time / windRadius radians, so a
// cloud at radius windRadius drifts at windSpeed units/s along a great circle and every observer
// sees the same clouds. Deterministic in the (fixed-step) simulation time.
inline constexpr glm::vec3 kCloudWindAxis{0.28f, 0.94f, -0.19f}; // normalised in cloudNoiseFrame
glm::mat3 cloudNoiseFrame(float time, float windSpeed, float windRadius);

// The cloud shadow map's frame: an orthographic square of half side `extent` centred on the planet,
// seen along -towardSun from a plane `planeDistance` above the centre. u, v span the square,
// s = towardSun; a world point p maps to uv = (dot(p, u), dot(p, v)) / (2 extent) + 0.5.
struct CloudShadowFrame {
  glm::vec3 u, v, s;
  float extent, planeDistance;
};
CloudShadowFrame cloudShadowFrame(glm::vec3 towardSun, float extent, float planeDistance);

// One Beer-shadow-map texel (glsl/clouds/shadow_map.comp.glsl): front = height along s where the
// cloud starts, meanExtinction over the cloudy part, opticalDepth in total. Transmittance toward the
// sun at p; the CPU twin of glsl/clouds/shadow_sample.glsl without the filtering.
struct CloudShadowTexel {
  float front = 0.0f, meanExtinction = 0.0f, opticalDepth = 0.0f;
};
float cloudShadowTransmittance(const CloudShadowTexel& t, const CloudShadowFrame& f, glm::vec3 p);

} // namespace terranaut::passes
