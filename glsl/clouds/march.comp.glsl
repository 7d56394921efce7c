#version 450 core
// Planet cloud march (spec §7): per pixel of the (half- or full-resolution) overlay, integrate the
// shell range in front of the scene depth and store premultiplied (cloud radiance, 1 - transmittance).
// The overlay texel (x, y) is the ray through the full-resolution pixel (x, y) * stride
// (clouds/texel_ray.glsl), so the upsample (composite.comp.glsl) can compare depths exactly.
// Sun light at each sample comes through the atmosphere's transmittance LUT (reddened where it
// grazes); the cloud is then seen through the air between it and the camera (aerial perspective from
// the same LUTs), so distant clouds melt into the horizon sky instead of standing as a grey wall.
// TEMPORAL (quality low): invocation i marches texel i * tLattice.z + tLattice.xy (one of each 2x2
// block, clouds/temporal.glsl) and also stores the texel's cloud and scene distances for next frame's
// Clouds.reproject.
#include "lib/gbuffer.glsl"
#include "lib/slots.glsl"
#include "lib/noise.glsl"
#include "lib/view_uniforms.glsl"
#include "lib/atmosphere.glsl"
#include "clouds/shell.glsl"
#include "clouds/density.glsl"
#include "clouds/texel_ray.glsl"
#ifndef LIGHT_TAPS
#define LIGHT_TAPS 2
#endif
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = OUT_IMAGE, rgba16f) uniform writeonly image2D uOverlay;
#ifdef TEMPORAL
#include "clouds/temporal.glsl"
layout(binding = CLOUD_AUX_IMAGE, rg32f) uniform writeonly image2D uAux; // cloud, scene distance
#endif

float hg(float c, float g) {
  float d = 1.0 + g * g - 2.0 * g * c;
  return (1.0 - g * g) / (4.0 * kPi * d * sqrt(d));
}
// Forward-scattering lobe plus a weak back lobe (silver lining and a lit underside).
float dualLobe(float c, float k) { return mix(hg(c, 0.6 * k), hg(c, -0.25 * k), 0.25); }
// Wrenninge-style multiple-scattering octaves: each one sees less extinction and a flatter phase.
float multiScatter(float od, float c) {
  float s = 0.0, a = 1.0;
  for (int i = 0; i < 3; ++i) {
    s += a * exp(-a * od) * dualLobe(c, a);
    a *= 0.5;
  }
  return s;
}

// Optical depth toward the sun from p: LIGHT_TAPS taps, clipped to the shell (outside it the density
// is zero), infinite when the planet is in the way.
float lightOpticalDepth(vec3 p, vec3 sun, float planetRadius) {
  vec2 g = raySphereRange(p, sun, planetRadius);
  if (g.x <= g.y && g.x > 0.0) return 1e4;
  float len = cNoise.w * (cShell.y - cShell.x);
  float ds = len / float(LIGHT_TAPS);
  float od = 0.0;
  for (int i = 0; i < LIGHT_TAPS; ++i) od += cloudDensity(p + sun * (ds * (float(i) + 0.5)), false);
  return od * ds * cShell.w;
}

// Sun illuminance arriving at p through the atmosphere (top-of-atmosphere x transmittance LUT).
vec3 sunLightAt(vec3 p, vec3 sun) {
  float r = clamp(length(p), bottomRadius() + 2.0 * kPlanetEps, topRadius() - 2.0 * kPlanetEps);
  return aSun.rgb * transmittanceToTop(r, dot(normalize(p), sun));
}

// Transmittance of the air from the camera to p (ratio of the two to-top transmittances along the
// same ray, valid for rays that do not meet the ground) and the share of the sky's in-scatter that
// lies in front of p.
void airToPoint(vec3 cam, vec3 dir, vec3 p, out vec3 tAir, out vec3 inScatterShare) {
  float rc = lutViewHeight(cam);
  vec3 tCam = transmittanceToTop(rc, dot(dir, normalize(cam)));
  vec3 tP = transmittanceToTop(lutViewHeight(p), dot(dir, normalize(p)));
  tAir = clamp(tCam / max(tP, vec3(1e-4)), 0.0, 1.0);
  inScatterShare = clamp((1.0 - tAir) / max(1.0 - tCam, vec3(1e-4)), 0.0, 1.0);
}

void main() {
#ifdef TEMPORAL
  ivec2 o = ivec2(gl_GlobalInvocationID.xy) * tLattice.z + tLattice.xy;
#else
  ivec2 o = ivec2(gl_GlobalInvocationID.xy);
#endif
  if (any(greaterThanEqual(o, imageSize(uOverlay)))) return;
  CloudRay ray = cloudRay(o);
  ivec2 full = ray.full;
  vec3 cam = uCameraPos.xyz;
  vec3 dir = ray.dir;
  float tEnd = ray.tEnd;
  float planetRadius = uCameraPos.w;
  vec2 range = shellRange(cam, dir, cShell.x, cShell.y);
  range.y = min(range.y, tEnd);
  if (range.y <= range.x) {
    imageStore(uOverlay, o, vec4(0.0));
#ifdef TEMPORAL
    imageStore(uAux, o, vec4(0.0, tEnd, 0.0, 0.0));
#endif
    return;
  }
  float span = range.y - range.x;
  int steps = cloudStepCount(span, cShell.y - cShell.x, cSteps.x, cSteps.y);
  float ds = span / float(steps);
  // Per-frame interleaved gradient noise on the start: TAA averages the banding away.
  float t = range.x + ds * interleavedGradientNoise(vec2(full), uTimeFrame.y);
  vec3 sun = normalize(uTowardSun.xyz);
  float cosTheta = dot(dir, sun);
  float transmittance = 1.0;
  vec3 radiance = vec3(0.0);
  float depthSum = 0.0, weightSum = 0.0; // opacity-weighted mean distance, for the aerial perspective
  for (int i = 0; i < steps; ++i, t += ds) {
    vec3 p = cam + dir * t;
    // Clouds around a camera that entered the shell fade out instead of filling the screen.
    float fade = smoothstep(cFade.x, cFade.y, t);
    if (fade <= 0.0 || cloudDensity(p, false) <= 0.0) continue; // empty: skip detail and light march
    float d = cloudDensity(p, true) * fade;
    if (d <= 0.0) continue;
    float sigma = d * cShell.w;
    float h = cloudHeight(p);
    vec3 sunLight = sunLightAt(p, sun);
    // Sky light from above: brighter at the tops, dimmed where the sun is below the local horizon.
    float day = smoothstep(-0.15, 0.25, dot(normalize(p), sun));
    vec3 ambient = cAmbient.rgb * sunLight * (0.35 + 0.65 * h) * day;
    vec3 scatter = sunLight * multiScatter(lightOpticalDepth(p, sun, planetRadius), cosTheta) + ambient;
    float stepT = exp(-sigma * ds);
    // Energy-conserving step (Hillaire 2015), albedo 1: integral of T * sigma * S over the step.
    float absorbed = transmittance * (1.0 - stepT);
    radiance += scatter * absorbed;
    depthSum += t * absorbed;
    weightSum += absorbed;
    transmittance *= stepT;
    if (transmittance < 0.005) {
      transmittance = 0.0;
      break;
    }
  }
  float alpha = 1.0 - transmittance;
  if (weightSum > 0.0) {
    vec3 tAir, share;
    airToPoint(cam, dir, cam + dir * (depthSum / weightSum), tAir, share);
    // The sky behind (already in the HDR) holds the whole in-scatter along the ray; the part in front
    // of the cloud stays visible over it.
    vec3 sky = skyFromLut(cam, dir, sun).rgb;
    radiance = radiance * tAir + alpha * sky * share;
  }
  imageStore(uOverlay, o, vec4(radiance, alpha));
#ifdef TEMPORAL
  // Where the cloud is (or, clear, the middle of the shell span): what next frame reprojects.
  float cloudT = weightSum > 0.0 ? depthSum / weightSum : 0.5 * (range.x + range.y);
  imageStore(uAux, o, vec4(cloudT, tEnd, 0.0, 0.0));
#endif
}
