// The planet's radial layout in one place: relief, floating-island shell, camera ceiling, cloud shell
// and atmosphere top, as altitudes above kPlanetRadius. They are chosen together (issue 19): the
// orbit camera never rises to the cloud base in normal play, the clouds lie inside the atmosphere
// (so sky light surrounds them, spec §7), and the islands float under the clouds.
#pragma once

#include "planet/planet_density.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace terranaut::planet {

// Generated relief (src/planet/planet_density.cpp): hills and mountain crests reach about +7, the
// island masses float in [kIslandShellInner, kIslandShellOuter] and their tops reach about +10.2.
inline constexpr float kIslandShellInnerAltitude = 6.0f;
inline constexpr float kIslandShellOuterAltitude = 10.0f;
inline constexpr float kTerrainTopAltitude = 10.5f; // highest generated ground (tests check it)
// Radius that bounds every generated shadow caster and receiver: the highest ground plus the
// astronaut standing on it (1.7) and a margin (the low preset's planet-fitted shadow map).
inline constexpr float kShadowBoundAltitude = kTerrainTopAltitude + 2.5f;

// The orbit camera (src/game/orbit_camera.cpp) pulls in so that it stays at or below this altitude.
// Standing on an island top (+10.2, head +11.7) the default framing (7 units, pitch 0.5) still
// fits: the camera rises 1.5 + 7 sin(0.5) = 4.9 above the feet.
inline constexpr float kCameraCeilingAltitude = 16.0f;

// Cloud shell. Two units of clear air above the camera ceiling; inside the atmosphere top.
inline constexpr float kCloudBaseAltitude = 18.0f;
inline constexpr float kCloudTopAltitude = 22.0f;
// A camera that still enters the shell (a sculpted tower, a jump from an island) sees the clouds
// around it fade: density x smoothstep(start, end, distance to the camera).
inline constexpr float kCloudCameraFadeStart = 0.5f;
inline constexpr float kCloudCameraFadeEnd = 3.5f;

// Atmosphere top. The medium keeps the 40 km over 12 units scaling of earthLikeAtmosphere
// (src/passes/sky_model.h), so the air below +12 is unchanged and the band above it, nearly empty,
// only gives the clouds sky around them.
inline constexpr float kAtmosphereHeight = 26.0f;
inline constexpr float kAtmosphereEarthKm = 40.0f * kAtmosphereHeight / 12.0f;

static_assert(kIslandShellOuterAltitude < kTerrainTopAltitude);
static_assert(kTerrainTopAltitude + 4.9f <= kCameraCeilingAltitude,
              "default camera framing on an island top");
static_assert(kCameraCeilingAltitude + 1.0f < kCloudBaseAltitude, "clear air above the camera");
static_assert(kCloudTopAltitude < kAtmosphereHeight, "clouds inside the atmosphere");
static_assert(kCloudCameraFadeStart < kCloudCameraFadeEnd);

inline constexpr float kCameraCeilingRadius = kPlanetRadius + kCameraCeilingAltitude;
inline constexpr float kCloudBaseRadius = kPlanetRadius + kCloudBaseAltitude;
inline constexpr float kCloudTopRadius = kPlanetRadius + kCloudTopAltitude;

// Largest t >= 0 with |from + dir * t| <= radius (dir unit length). Infinite when `from` is already
// above `radius` (nothing to keep below: the caller leaves its distance alone).
inline float distanceToRadius(glm::vec3 from, glm::vec3 dir, float radius) {
  const float b = glm::dot(from, dir);
  const float c = glm::dot(from, from) - radius * radius;
  if (c > 0.0f)
    return std::numeric_limits<float>::infinity();
  return -b + std::sqrt(std::max(b * b - c, 0.0f));
}

} // namespace terranaut::planet
