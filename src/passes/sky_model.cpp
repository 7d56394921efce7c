// CPU twin of the atmosphere medium and transmittance (the GPU LUT test compares against it).
#include "passes/sky_model.h"

#include <algorithm>
#include <cmath>

namespace terranaut::passes {

AtmosphereSettings earthLikeAtmosphere(float planetRadius, float atmosphereHeight, float earthKm) {
  const float kmPerUnit = earthKm / atmosphereHeight;
  AtmosphereSettings s;
  s.bottomRadius = planetRadius;
  s.atmosphereHeight = atmosphereHeight;
  // Per-km Earth values from Hillaire 2020 (Table 1 of the paper's sample code).
  s.rayleighScattering = glm::vec3(5.802e-3f, 13.558e-3f, 33.1e-3f) * kmPerUnit;
  s.rayleighScaleHeight = 8.0f / kmPerUnit;
  s.mieScattering = glm::vec3(3.996e-3f) * kmPerUnit;
  s.mieExtinction = glm::vec3(4.440e-3f) * kmPerUnit;
  s.mieScaleHeight = 1.2f / kmPerUnit;
  s.miePhaseG = 0.8f;
  s.ozoneAbsorption = glm::vec3(0.650e-3f, 1.881e-3f, 0.085e-3f) * kmPerUnit;
  s.ozoneCenter = 25.0f / kmPerUnit;
  s.ozoneHalfWidth = 15.0f / kmPerUnit;
  return s;
}

AtmosphereGpu packAtmosphere(const AtmosphereSettings& s) {
  AtmosphereGpu g{};
  g.radii = {s.bottomRadius, s.bottomRadius + s.atmosphereHeight, s.sunAngularRadius, s.sunDiskScale};
  g.rayleigh = {s.rayleighScattering, s.rayleighScaleHeight};
  g.mie = {s.mieScattering, s.mieScaleHeight};
  g.mieExt = {s.mieExtinction, s.miePhaseG};
  g.ozone = {s.ozoneAbsorption, s.ozoneCenter};
  g.ground = {s.groundAlbedo, s.ozoneHalfWidth};
  g.sun = {s.sunIlluminance, s.multipleScatteringFactor};
  g.stars = {s.starBrightness, s.starSkyCutoff, 0.0f, 0.0f};
  return g;
}

MediumSample sampleMedium(const AtmosphereSettings& s, float h) {
  h = std::max(h, 0.0f);
  const float rayleigh = std::exp(-h / s.rayleighScaleHeight);
  const float mie = std::exp(-h / s.mieScaleHeight);
  const float ozone = std::max(0.0f, 1.0f - std::abs(h - s.ozoneCenter) / s.ozoneHalfWidth);
  MediumSample m;
  m.scattering = s.rayleighScattering * rayleigh + s.mieScattering * mie;
  m.extinction = s.rayleighScattering * rayleigh + s.mieExtinction * mie + s.ozoneAbsorption * ozone;
  return m;
}

bool raySphere(glm::vec3 ro, glm::vec3 rd, float radius, float& t0, float& t1) {
  const float b = glm::dot(ro, rd);
  const float c = glm::dot(ro, ro) - radius * radius;
  const float disc = b * b - c;
  if (disc < 0.0f)
    return false;
  const float q = std::sqrt(disc);
  t0 = -b - q;
  t1 = -b + q;
  return true;
}

glm::vec3 transmittanceToTop(const AtmosphereSettings& s, glm::vec3 p, glm::vec3 dir, int steps) {
  const float top = s.bottomRadius + s.atmosphereHeight;
  float g0 = 0, g1 = 0, t0 = 0, t1 = 0;
  if (raySphere(p, dir, s.bottomRadius, g0, g1) && g0 > 0.0f)
    return glm::vec3(0.0f);
  if (!raySphere(p, dir, top, t0, t1) || t1 <= 0.0f)
    return glm::vec3(1.0f);
  const float start = std::max(t0, 0.0f);
  const float dt = (t1 - start) / static_cast<float>(steps);
  glm::vec3 depth(0.0f);
  for (int i = 0; i < steps; ++i) {
    const glm::vec3 q = p + dir * (start + (static_cast<float>(i) + 0.5f) * dt);
    depth += sampleMedium(s, glm::length(q) - s.bottomRadius).extinction * dt;
  }
  return glm::exp(-depth);
}

glm::vec3 sunIlluminanceAt(const AtmosphereSettings& s, glm::vec3 towardSun, glm::vec3 position) {
  const float r = glm::length(position);
  const glm::vec3 up = r > 1e-6f ? position / r : glm::vec3(0, 1, 0);
  // Below the ground (a carved hole) the camera still sees the sun as from just above the surface.
  const glm::vec3 p = up * std::max(r, s.bottomRadius + 1e-3f);
  return s.sunIlluminance * transmittanceToTop(s, p, glm::normalize(towardSun));
}

} // namespace terranaut::passes
