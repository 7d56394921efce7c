// Engine-free atmosphere model: Earth-like parameters scaled to a small planet, the std140 mirror of
// glsl/lib/atmosphere.glsl's block, and CPU twins of the density profile and transmittance.
#pragma once

#include <glm/glm.hpp>

namespace terranaut::passes {

// Physical description in world units. Scattering/absorption coefficients are per world unit.
struct AtmosphereSettings {
  float bottomRadius = 20.0f;     // planet radius (world units)
  float atmosphereHeight = 12.0f; // top of the atmosphere above bottomRadius
  glm::vec3 rayleighScattering{0.0f};
  float rayleighScaleHeight = 0.0f; // density exp(-h / H)
  glm::vec3 mieScattering{0.0f};
  float mieScaleHeight = 0.0f;
  glm::vec3 mieExtinction{0.0f};
  float miePhaseG = 0.8f;
  glm::vec3 ozoneAbsorption{0.0f}; // tent profile: max(0, 1 - |h - centre| / halfWidth)
  float ozoneCenter = 0.0f;
  float ozoneHalfWidth = 0.0f;
  glm::vec3 groundAlbedo{0.25f};
  glm::vec3 sunIlluminance{3.0f}; // top-of-atmosphere illuminance (linear HDR units)
  float multipleScatteringFactor = 1.0f;
  float sunAngularRadius = 0.0093f; // rad, twice the real sun so it reads at game FOVs
  float sunDiskScale = 1.0f;        // 1 = physical radiance E / solid angle
  float starBrightness = 0.6f;
  float starSkyCutoff = 0.004f; // stars fade out once the sky luminance reaches this
};

// Hillaire 2020 / Bruneton Earth coefficients with altitudes rescaled so that the lowest
// `earthKm` of Earth's atmosphere maps onto `atmosphereHeight` world units (kmPerUnit = earthKm /
// height). Scale heights shrink and coefficients grow by kmPerUnit, so vertical optical depths equal
// Earth's and the zenith sky, sunset reddening and ozone tint match; only the curvature differs (a
// 20-unit planet curves away fast). Default 40 km (kmPerUnit 3.33, Rayleigh H = 2.4 units, Mie
// H = 0.36, ozone 3..12 units): above 40 km lies < 1% of the air column, and the camera (1-5 units up)
// stays at 3-17 km-equivalent, under most of the Rayleigh column; a 100 km mapping would put the
// on-foot camera in the stratosphere under a near-black sky.
inline constexpr float kEarthAtmosphereKm = 40.0f;
AtmosphereSettings earthLikeAtmosphere(float planetRadius, float atmosphereHeight = 12.0f,
                                       float earthKm = kEarthAtmosphereKm);

// std140 mirror of AtmosphereBlock (glsl/lib/atmosphere.glsl, binding slots::kAtmosphereBlock).
struct alignas(16) AtmosphereGpu {
  glm::vec4 radii;    // x bottom, y top, z sun angular radius, w sun disk scale
  glm::vec4 rayleigh; // rgb scattering, w scale height
  glm::vec4 mie;      // rgb scattering, w scale height
  glm::vec4 mieExt;   // rgb extinction, w phase g
  glm::vec4 ozone;    // rgb absorption, w centre altitude
  glm::vec4 ground;   // rgb albedo, w ozone half width
  glm::vec4 sun;      // rgb top-of-atmosphere illuminance, w multiple-scattering factor
  glm::vec4 stars;    // x brightness, y sky cutoff, zw unused
};
static_assert(sizeof(AtmosphereGpu) == 8 * 16, "AtmosphereGpu must match the std140 block");

AtmosphereGpu packAtmosphere(const AtmosphereSettings& s);

struct MediumSample {
  glm::vec3 scattering; // Rayleigh + Mie
  glm::vec3 extinction; // scattering + Mie absorption + ozone
};
MediumSample sampleMedium(const AtmosphereSettings& s, float altitude);

// Transmittance from `position` along `dir` to the top of the atmosphere (0 if the ray hits the
// ground). `steps` midpoint samples; the GPU LUT uses the same quadrature.
glm::vec3 transmittanceToTop(const AtmosphereSettings& s, glm::vec3 position, glm::vec3 dir, int steps = 64);

// Sun illuminance arriving at `position` (top-of-atmosphere illuminance * transmittance), for the
// lighting's sun colour. `towardSun` is a unit vector; position is clamped above the ground.
glm::vec3 sunIlluminanceAt(const AtmosphereSettings& s, glm::vec3 towardSun, glm::vec3 position);

// Distances along a ray to a sphere centred at the origin; returns false when missed.
bool raySphere(glm::vec3 ro, glm::vec3 rd, float radius, float& t0, float& t1);

} // namespace terranaut::passes
