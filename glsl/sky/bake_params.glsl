// SkyBakeParams: the IBL bake's per-dispatch parameters (sky-view bake, panorama, prefilter, BRDF LUT),
// one std140 block at PASS_BLOCK shared by those shaders; each reads the members it needs.
// Mirror: passes::SkyBakeParams (src/passes/pass_params.h). Include after lib/slots.glsl.
layout(std140, binding = PASS_BLOCK) uniform SkyBakeParams {
  vec3 uOrigin;     // bake point (sky view, panorama)
  float uExposure;  // panorama: the bake exposure
  vec3 uTowardSun;  // sky view, panorama
  float uRoughness; // prefilter: this mip's roughness
  int uSamples;     // prefilter, BRDF LUT: importance samples
};
