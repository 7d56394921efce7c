#version 450 core
// Aerial-perspective froxel LUT (AtmosphereQuality::aerialLut, the low preset): for each column of a
// screen-aligned grid, the in-scatter (rgb) and transmittance (rgb) from the camera to each slice's
// distance, slice k at uMaxDist * (k / (slices - 1))^2 (slice 0 is the camera: nothing). One step per
// slice, the same scatterStep (lib/atmosphere.glsl) as integrateScattering's, ground ignored (the
// surface ends the ray, the lighting looks its distance up). The deferred lighting applies it
// (AERIAL_LUT): 2 trilinear fetches per pixel instead of a per-pixel march. uMaxDist reaches the far
// side of the top sphere, so clamping is exact.
#include "lib/atmosphere.glsl"
#include "lib/slots.glsl"
#include "lib/view_uniforms.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = AERIAL_INSCATTER_IMAGE, rgba16f) uniform writeonly image3D uInScatter;
layout(binding = AERIAL_TRANSMITTANCE_IMAGE, rgba16f) uniform writeonly image3D uTransmittance;
// Mirror: passes::AerialLutParams (src/passes/pass_params.h).
layout(std140, binding = PASS_BLOCK) uniform AerialLutParams {
  float uMaxDist;
};

void main() {
  ivec3 size = imageSize(uInScatter);
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, size.xy))) return;
  vec2 ndc = (vec2(p) + 0.5) / vec2(size.xy) * 2.0 - 1.0;
  vec4 nearH = uInvViewProj * vec4(ndc, 1.0, 1.0); // reverse-Z: depth 1 is the near plane
  vec3 ro = uCameraPos.xyz;
  vec3 rd = normalize(nearH.xyz / nearH.w - ro);
  vec3 sunDir = normalize(uTowardSun.xyz);
  float cosTheta = dot(rd, sunDir);
  float phaseR = rayleighPhase(cosTheta), phaseM = miePhase(aMieExt.w, cosTheta);
  vec2 top = raySphereRange(ro, rd, topRadius());
  bool miss = top.y < 0.0 || top.x > top.y;
  float t0 = miss ? 0.0 : max(top.x, 0.0), t1 = miss ? 0.0 : top.y; // the medium along the ray

  vec3 L = vec3(0.0), T = vec3(1.0);
  imageStore(uInScatter, ivec3(p, 0), vec4(L, 1.0));
  imageStore(uTransmittance, ivec3(p, 0), vec4(T, 1.0));
  float prev = 0.0;
  for (int k = 1; k < size.z; ++k) {
    float s = float(k) / float(size.z - 1);
    float d = uMaxDist * s * s;
    float a = clamp(prev, t0, t1), b = clamp(d, t0, t1);
    float dt = b - a;
    if (dt > 0.0) {
      ScatterStep st = scatterStep(ro + rd * (a + 0.5 * dt), dt, sunDir, aSun.rgb, phaseR, phaseM, true);
      L += T * (st.source - st.source * st.transmittance) / st.extinction;
      T *= st.transmittance;
    }
    prev = d;
    imageStore(uInScatter, ivec3(p, k), vec4(L, 1.0));
    imageStore(uTransmittance, ivec3(p, k), vec4(T, 1.0));
  }
}
