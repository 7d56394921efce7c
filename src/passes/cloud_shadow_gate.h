// When the cloud shadow map must be rebuilt (engine-free, unit-tested in
// tests/passes/clouds_shadow_test.cpp). The map is the cloud shell seen from the sun (clouds_shell.h:
// cloudShadowFrame) at the simulation time of its build; its inputs are the sun direction, the cloud time
// (wind) and the cloud settings. Between builds the lighting samples the last map through the frame it was
// built with, so the only error is how far the shadows have moved since: the wind's drift at the shell top,
// plus the sun's rotation times the longest sun ray from the ground to the shell top (a grazing ray, the
// tangent length sqrt(rTop^2 - rGround^2)). The gate rebuilds once that bound passes maxShift (half a map
// texel: bilinear filtering already blurs the map over a texel, and TAA eases the step).
#pragma once

#include <glm/glm.hpp>

namespace terranaut::passes {

struct CloudShadowGateInputs {
  glm::vec3 towardSun{0.0f, 1.0f, 0.0f}; // unit
  float time = 0.0f;                     // cloud (simulation) time, seconds
};

class CloudShadowGate {
public:
  // groundRadius: the lowest shadowed surface (the planet radius); topRadius: the shell's outer
  // radius; windSpeed: units/s at windRadius (the mid-shell radius, clouds_shell.h: cloudNoiseFrame).
  // A change of any of them invalidates the last build.
  void setGeometry(float groundRadius, float topRadius, float windSpeed, float windRadius);

  // Upper bound, in world units, of how far a shadow on the ground moved from `built` to `now`.
  float shift(const CloudShadowGateInputs& built, const CloudShadowGateInputs& now) const;
  // True when the map must be (re)built for `now` with a maxShift tolerance; remembers `now` as the
  // build when it returns true. invalidate() forces the next call to return true (new settings, size).
  bool update(const CloudShadowGateInputs& now, float maxShift);
  void invalidate() { valid_ = false; }
  const CloudShadowGateInputs& built() const { return built_; }
  int builds() const { return builds_; }

private:
  glm::vec4 geometry_{-1.0f}; // the setGeometry arguments
  float reach_ = 0.0f;        // longest sun ray from the ground to the shell top
  float windRate_ = 0.0f;     // units/s of drift at the shell top
  CloudShadowGateInputs built_;
  bool valid_ = false;
  int builds_ = 0;
};

} // namespace terranaut::passes
