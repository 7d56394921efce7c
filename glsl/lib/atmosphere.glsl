// Physically based atmosphere (Hillaire 2020, LUT parameterisations from Bruneton 2017 and the UE
// sample): medium, LUT mappings, the scattering integrator and sky-view lookups. World units,
// planet centred on the origin; the zenith is always normalize(position) (planet mode).
// Mirror of the block: src/passes/sky_model.h (AtmosphereGpu).
#ifndef LIB_ATMOSPHERE_GLSL
#define LIB_ATMOSPHERE_GLSL
#include "lib/constants.glsl"
#include "lib/ray_sphere.glsl"
#include "lib/slots.glsl"

layout(std140, binding = ATMOSPHERE_BLOCK) uniform AtmosphereBlock {
  vec4 aRadii;    // bottom, top, sun angular radius, sun disk scale
  vec4 aRayleigh; // scattering, scale height
  vec4 aMie;      // scattering, scale height
  vec4 aMieExt;   // extinction, phase g
  vec4 aOzone;    // absorption, centre altitude
  vec4 aGround;   // albedo, ozone half width
  vec4 aSun;      // top-of-atmosphere illuminance, multiple-scattering factor
  vec4 aStars;    // brightness, sky cutoff
};

// A pass that also reads the G-buffer's albedo/normal/material units (the merged shading pass,
// lighting/shading.comp.glsl) defines ATMOSPHERE_LUTS_ABOVE_GBUFFER: its LUTs sit on the SHADING_* units.
#ifdef ATMOSPHERE_LUTS_ABOVE_GBUFFER
layout(binding = SHADING_TRANSMITTANCE_UNIT) uniform sampler2D uTransmittanceLut;
layout(binding = SHADING_MULTISCAT_UNIT) uniform sampler2D uMultiScatLut;
layout(binding = SHADING_SKY_VIEW_UNIT) uniform sampler2D uSkyViewLut;
#else
layout(binding = ATMOSPHERE_TRANSMITTANCE_UNIT) uniform sampler2D uTransmittanceLut;
layout(binding = ATMOSPHERE_MULTISCAT_UNIT) uniform sampler2D uMultiScatLut;
layout(binding = ATMOSPHERE_SKY_VIEW_UNIT) uniform sampler2D uSkyViewLut;
#endif

const vec2 kTransmittanceLutSize = vec2(256.0, 64.0);
const vec2 kMultiScatLutSize = vec2(32.0, 32.0);
const vec2 kSkyViewLutSize = vec2(192.0, 108.0);
// Tiny offset so points on the boundary spheres count as inside.
const float kPlanetEps = 1e-3;

float bottomRadius() { return aRadii.x; }
float topRadius() { return aRadii.y; }

struct Medium {
  vec3 rayleighScattering;
  vec3 mieScattering;
  vec3 extinction;
};
Medium sampleMedium(float altitude) {
  float h = max(altitude, 0.0);
  float dr = exp(-h / aRayleigh.w);
  float dm = exp(-h / aMie.w);
  float dozone = max(0.0, 1.0 - abs(h - aOzone.w) / aGround.w);
  Medium m;
  m.rayleighScattering = aRayleigh.rgb * dr;
  m.mieScattering = aMie.rgb * dm;
  m.extinction = m.rayleighScattering + aMieExt.rgb * dm + aOzone.rgb * dozone;
  return m;
}

float rayleighPhase(float cosTheta) { return 3.0 / (16.0 * kPi) * (1.0 + cosTheta * cosTheta); }
// Cornette-Shanks: Henyey-Greenstein with the Rayleigh-like (1 + cos^2) term.
float miePhase(float g, float cosTheta) {
  float k = 3.0 / (8.0 * kPi) * (1.0 - g * g) / (2.0 + g * g);
  return k * (1.0 + cosTheta * cosTheta) / pow(max(1.0 + g * g - 2.0 * g * cosTheta, 1e-6), 1.5);
}

// Keeps texel centres at the LUT edges (the "sub-uv" trick of the Bruneton/Hillaire samples).
float unitToSubUv(float u, float res) { return (u + 0.5 / res) * (res / (res + 1.0)); }
float subUvToUnit(float u, float res) { return (u - 0.5 / res) * (res / (res - 1.0)); }
// A LUT texel's parameter-space coordinate in [0,1]^2 (texel centres map onto the end points).
vec2 lutTexelToUnit(ivec2 p, ivec2 size) {
  vec2 uv = (vec2(p) + 0.5) / vec2(size);
  return vec2(subUvToUnit(uv.x, float(size.x)), subUvToUnit(uv.y, float(size.y)));
}

// Transmittance LUT: (r, mu) <-> uv, Bruneton's distance-to-top parameterisation.
vec2 transmittanceUv(float r, float mu) {
  float rb = bottomRadius(), rt = topRadius();
  float H = sqrt(max(rt * rt - rb * rb, 0.0));
  float rho = sqrt(max(r * r - rb * rb, 0.0));
  float disc = r * r * (mu * mu - 1.0) + rt * rt;
  float d = max(0.0, -r * mu + sqrt(max(disc, 0.0)));
  float dMin = rt - r, dMax = rho + H;
  float xMu = (d - dMin) / max(dMax - dMin, 1e-6);
  float xR = rho / H;
  return vec2(xMu, xR);
}
void transmittanceRMu(vec2 uv, out float r, out float mu) {
  float rb = bottomRadius(), rt = topRadius();
  float H = sqrt(max(rt * rt - rb * rb, 0.0));
  float rho = H * uv.y;
  r = sqrt(rho * rho + rb * rb);
  float dMin = rt - r, dMax = rho + H;
  float d = dMin + uv.x * (dMax - dMin);
  mu = d == 0.0 ? 1.0 : (H * H - rho * rho - d * d) / (2.0 * r * d);
  mu = clamp(mu, -1.0, 1.0);
}

vec3 transmittanceToTop(float r, float mu) {
  vec2 uv = transmittanceUv(r, mu);
  uv = vec2(unitToSubUv(uv.x, kTransmittanceLutSize.x), unitToSubUv(uv.y, kTransmittanceLutSize.y));
  return textureLod(uTransmittanceLut, uv, 0.0).rgb;
}
vec3 multiScattering(float r, float sunZenithCos) {
  vec2 uv = clamp(vec2(sunZenithCos * 0.5 + 0.5, (r - bottomRadius()) / (topRadius() - bottomRadius())), 0.0, 1.0);
  uv = vec2(unitToSubUv(uv.x, kMultiScatLutSize.x), unitToSubUv(uv.y, kMultiScatLutSize.y));
  return textureLod(uMultiScatLut, uv, 0.0).rgb;
}

// Optical-depth integral from p toward dir, to the top (used by the transmittance LUT only).
vec3 opticalDepthToTop(vec3 p, vec3 dir, int steps) {
  float tMax = raySphereRange(p, dir, topRadius()).y; // p is inside the top sphere: its exit
  vec3 depth = vec3(0.0);
  float dt = max(tMax, 0.0) / float(steps);
  for (int i = 0; i < steps; ++i) {
    vec3 q = p + dir * ((float(i) + 0.5) * dt);
    depth += sampleMedium(length(q) - bottomRadius()).extinction * dt;
  }
  return depth;
}

struct ScatteringResult {
  vec3 luminance;     // in-scattered radiance (per unit sun illuminance when sunIllum = 1)
  vec3 transmittance; // along the segment
  vec3 multiScatAs1;  // multiple-scattering LUT helper (f_ms integrand)
};

// One integration step of length dt around the point p: the medium there, lit by the sun (planet shadow,
// transmittance to the top, phases) and the multiple-scattering LUT term. Shared by integrateScattering
// and the aerial-perspective LUT (sky/aerial_lut.comp.glsl), which march different step layouts.
struct ScatterStep {
  vec3 source;        // in-scatter per unit length (S)
  vec3 transmittance; // over the step
  vec3 scattering;    // Rayleigh + Mie scattering coefficients
  vec3 extinction;    // clamped away from 0: the energy-conserving integral divides by it
};
ScatterStep scatterStep(vec3 p, float dt, vec3 sunDir, vec3 sunIllum, float phaseR, float phaseM, bool useMultiScat) {
  float r = length(p);
  vec3 up = p / r;
  Medium m = sampleMedium(r - bottomRadius());
  ScatterStep st;
  st.transmittance = exp(-m.extinction * dt);
  float sunZenithCos = dot(sunDir, up);
  vec3 toSun = transmittanceToTop(r, sunZenithCos);
  float shadow = raySphereNearest(p + up * kPlanetEps, sunDir, bottomRadius()) > 0.0 ? 0.0 : 1.0;
  st.scattering = m.rayleighScattering + m.mieScattering;
  vec3 phaseScat = m.rayleighScattering * phaseR + m.mieScattering * phaseM;
  vec3 ms = useMultiScat ? multiScattering(r, sunZenithCos) : vec3(0.0);
  st.source = sunIllum * (shadow * toSun * phaseScat + ms * st.scattering);
  st.extinction = max(m.extinction, vec3(1e-7));
  return st;
}

// Hillaire 2020 single scattering + multiple-scattering LUT term, energy-conserving step integration.
// isotropic: uniform phase (multiple-scattering LUT); addGround: Lambertian ground if the ray hits it.
// tLimit < 0: no limit (otherwise stop at that distance, e.g. scene depth for aerial perspective).
ScatteringResult integrateScattering(vec3 ro, vec3 rd, vec3 sunDir, vec3 sunIllum, int steps, bool isotropic,
                                     bool useMultiScat, bool addGround, float tLimit) {
  ScatteringResult res;
  res.luminance = vec3(0.0);
  res.transmittance = vec3(1.0);
  res.multiScatAs1 = vec3(0.0);
  vec2 top = raySphereRange(ro, rd, topRadius());
  if (top.y < 0.0 || top.x > top.y) return res;
  float tStart = max(top.x, 0.0);
  float tGround = raySphereNearest(ro, rd, bottomRadius());
  bool hitsGround = tGround > 0.0;
  float tEnd = hitsGround ? tGround : top.y;
  if (tLimit >= 0.0 && tLimit < tEnd) {
    tEnd = tLimit;
    addGround = false;
  }
  if (tEnd <= tStart) return res;

  float cosTheta = dot(rd, sunDir);
  float phaseR = isotropic ? 1.0 / (4.0 * kPi) : rayleighPhase(cosTheta);
  float phaseM = isotropic ? 1.0 / (4.0 * kPi) : miePhase(aMieExt.w, cosTheta);
  float dt = (tEnd - tStart) / float(steps);
  for (int i = 0; i < steps; ++i) {
    float t = tStart + (float(i) + 0.3) * dt; // Hillaire's 0.3 offset within the segment
    ScatterStep st = scatterStep(ro + rd * t, dt, sunDir, sunIllum, phaseR, phaseM, useMultiScat);
    res.luminance += res.transmittance * (st.source - st.source * st.transmittance) / st.extinction;
    res.multiScatAs1 += res.transmittance * (st.scattering - st.scattering * st.transmittance) / st.extinction;
    res.transmittance *= st.transmittance;
  }
  if (addGround && hitsGround) {
    vec3 p = ro + rd * tGround;
    vec3 n = normalize(p);
    float nDotL = clamp(dot(n, sunDir), 0.0, 1.0);
    res.luminance += sunIllum * transmittanceToTop(length(p), dot(n, sunDir)) * res.transmittance * nDotL *
                     aGround.rgb / kPi;
  }
  return res;
}

// Camera height used for LUTs: above the ground (carved holes) and inside the top (high flight).
float lutViewHeight(vec3 pos) {
  return clamp(length(pos), bottomRadius() + 2.0 * kPlanetEps, topRadius() - 2.0 * kPlanetEps);
}

// Sky-view LUT (Hillaire 2020 §5.3): u = sqrt of the sun-relative azimuth cosine, v = non-linear
// view-zenith angle that puts half the texels on each side of the horizon and packs them near it.
vec2 skyViewUv(bool intersectsGround, float viewZenithCos, float lightViewCos, float viewHeight) {
  float vHorizon = sqrt(max(viewHeight * viewHeight - bottomRadius() * bottomRadius(), 0.0));
  float beta = acos(clamp(vHorizon / viewHeight, -1.0, 1.0));
  float zenithHorizon = kPi - beta;
  float a = acos(clamp(viewZenithCos, -1.0, 1.0));
  vec2 uv;
  if (!intersectsGround) {
    float c = clamp(a / zenithHorizon, 0.0, 1.0);
    uv.y = (1.0 - sqrt(1.0 - c)) * 0.5;
  } else {
    float c = clamp((a - zenithHorizon) / beta, 0.0, 1.0);
    uv.y = sqrt(c) * 0.5 + 0.5;
  }
  uv.x = sqrt(clamp(-lightViewCos * 0.5 + 0.5, 0.0, 1.0));
  return vec2(unitToSubUv(uv.x, kSkyViewLutSize.x), unitToSubUv(uv.y, kSkyViewLutSize.y));
}
void skyViewParams(vec2 uv, float viewHeight, out float viewZenithCos, out float lightViewCos) {
  uv = vec2(subUvToUnit(uv.x, kSkyViewLutSize.x), subUvToUnit(uv.y, kSkyViewLutSize.y));
  float vHorizon = sqrt(max(viewHeight * viewHeight - bottomRadius() * bottomRadius(), 0.0));
  float beta = acos(clamp(vHorizon / viewHeight, -1.0, 1.0));
  float zenithHorizon = kPi - beta;
  if (uv.y < 0.5) {
    float c = 1.0 - 2.0 * uv.y;
    c = 1.0 - c * c;
    viewZenithCos = cos(zenithHorizon * c);
  } else {
    float c = uv.y * 2.0 - 1.0;
    viewZenithCos = cos(zenithHorizon + beta * c * c);
  }
  float c = uv.x * uv.x;
  lightViewCos = -(c * 2.0 - 1.0);
}

// Sky radiance along world direction dir seen from pos (rgb) and the view-ray transmittance (a),
// from the sky-view LUT built for the same pos and sun. The local frame is built here from
// normalize(pos): that is planet mode, no host-side rotation.
vec4 skyFromLut(vec3 pos, vec3 dir, vec3 sunDir) {
  float h = lutViewHeight(pos);
  vec3 up = normalize(pos);
  float viewZenithCos = dot(dir, up);
  vec3 sunT = sunDir - up * dot(sunDir, up);
  vec3 viewT = dir - up * viewZenithCos;
  float lightViewCos = 1.0;
  if (dot(sunT, sunT) > 1e-10 && dot(viewT, viewT) > 1e-10) lightViewCos = dot(normalize(sunT), normalize(viewT));
  bool ground = raySphereNearest(up * h, dir, bottomRadius()) > 0.0;
  return textureLod(uSkyViewLut, skyViewUv(ground, viewZenithCos, lightViewCos, h), 0.0);
}

// Limb-darkened sun disk radiance (transmittance applied by the caller). Zero outside the disk.
vec3 sunDiskRadiance(vec3 dir, vec3 sunDir) {
  float angR = aRadii.z;
  float cosA = dot(dir, sunDir);
  float cosR = cos(angR);
  if (cosA < cos(angR * 1.05)) return vec3(0.0);
  float ang = acos(clamp(cosA, -1.0, 1.0));
  float x = clamp(ang / angR, 0.0, 1.0);
  float mu = sqrt(max(1.0 - x * x, 0.0));
  vec3 limb = 1.0 - (1.0 - pow(vec3(mu), vec3(0.397, 0.503, 0.652))); // Neckel & Labs fit, u = 1
  float edge = 1.0 - smoothstep(0.95, 1.05, ang / angR);
  float solidAngle = 2.0 * kPi * (1.0 - cosR);
  return aSun.rgb * limb * edge * aRadii.w / solidAngle;
}

#endif
