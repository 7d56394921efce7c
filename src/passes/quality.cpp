// The preset table. Figures per pass are llvmpipe medians at 640x360 (README "Quality presets").
#include "passes/quality.h"

#include <algorithm>
#include <cstdio>

namespace terranaut::passes {

QualitySettings qualitySettings(Quality q) {
  QualitySettings s;
  s.quality = q;
  switch (q) {
  case Quality::Low:
    // Shadows: one cascade over the planet's bounding sphere and one bilinear compare (2x2-texel
    // footprint). Two frustum cascades spent half the shadow cost on the far one, which covered a few
    // percent of the pixels; the planet's sphere (radius ~33) has texels 1.4x the old near cascade's.
    // The 2x2 kernel's three extra compares cost ~1 ms of DeferredLighting's ~6.5 (448x252, llvmpipe)
    // for slightly softer edges, which TAA's jitter mostly gives back (README "Quality presets").
    s.shadowCascades = 1;
    s.shadowWorldFit = true;
    s.shadowPcfSide = 1;
    s.shadowResolutionCap = 1024;
    // GTAO stays off: even at 1 direction x 4 steps its three passes cost ~9 ms of a 200 ms loaded
    // llvmpipe frame at 640x360 (issue 16 measure), several times the 1 ms low can spare.
    s.gtao = false;
    s.bloom.maxLevels = 3;
    s.bloom.quarterStart = true; // the chain from 1/4 res: its first level 4 taps at a quarter of the texels
    // A sixteenth of the pixels affords more steps than half res did: 8 steps streaked visibly.
    s.clouds.quarterResolution = true;
    s.clouds.minSteps = 12;
    s.clouds.maxSteps = 24;
    s.clouds.lightTaps = 1;
    s.clouds.temporal = true;    // a quarter of the overlay marched per frame, the rest reprojected
    s.clouds.shadowMapSize = 64; // soft cloud shadows: 1.2 units per texel is plenty
    s.clouds.shadowSteps = 12;
    s.atmosphere.aerialSteps = 4;  // unused with the LUT
    s.atmosphere.aerialLut = true; // froxel LUT applied in the lighting: no per-pixel march
    s.atmosphere.skyViewSteps = 12;
    s.sky.panoramaWidth = 128;
    s.sky.prefilterSamples = 16;
    s.taa.crossNeighbourhood = true; // 5-tap clip box, bilinear history, centre motion: 7 fetches, not 25
    s.exposureStride = 2;            // meter a quarter of the pixels (within 0.01 stops of all of them)
    s.renderScale = 0.7f;            // half the pixels: the frame is mostly per-pixel work on llvmpipe
    // mergedShading stays off: llvmpipe runs every branch of a shader for every pixel (masked SIMD), so
    // one pass doing sky, lighting, gizmo and composite paid the sky for geometry pixels and the gizmo
    // for the whole screen, and measured no faster than the four passes (README "Quality presets").
    break;
  case Quality::Medium:
    s.shadowCascades = 3;
    s.shadowPcfSide = 4;
    s.shadowResolutionCap = 1024;
    s.gtaoSettings = GtaoSettings::forQuality(1);
    s.bloom.maxLevels = 4;
    s.clouds.minSteps = 12;
    s.clouds.maxSteps = 32;
    s.atmosphere.aerialSteps = 8;
    s.atmosphere.skyViewSteps = 16;
    s.sky.prefilterSamples = 24;
    break;
  case Quality::High:
    s.gtaoSettings = GtaoSettings::forQuality(2);
    break;
  }
  return s;
}

Quality defaultQuality(std::optional<Quality> requested, bool softwareRenderer) {
  if (requested)
    return *requested;
  return softwareRenderer ? Quality::Low : Quality::High;
}

std::string_view qualityName(Quality q) {
  switch (q) {
  case Quality::Low:
    return "low";
  case Quality::Medium:
    return "medium";
  case Quality::High:
    return "high";
  }
  return "high";
}

std::optional<Quality> parseQuality(std::string_view name) {
  for (Quality q : {Quality::Low, Quality::Medium, Quality::High})
    if (name == qualityName(q))
      return q;
  return std::nullopt;
}

std::vector<std::string> describeQuality(const QualitySettings& s) {
  char buf[160];
  std::vector<std::string> out;
  const int pcf = s.shadowPcfSide * s.shadowPcfSide;
  std::snprintf(buf, sizeof buf, "Shadows: %d cascade%s%s, %d-tap PCF, up to %d px", s.shadowCascades,
                s.shadowCascades == 1 ? "" : "s", s.shadowWorldFit ? " fitted to the planet" : "", pcf,
                s.shadowResolutionCap);
  out.emplace_back(buf);
  if (s.gtao)
    std::snprintf(buf, sizeof buf, "GTAO: half res, %d direction%s x %d steps", s.gtaoSettings.slices,
                  s.gtaoSettings.slices == 1 ? "" : "s", s.gtaoSettings.steps);
  else
    std::snprintf(buf, sizeof buf, "GTAO: off (white AO)");
  out.emplace_back(buf);
  std::snprintf(buf, sizeof buf, "Clouds: %s res%s, %d..%d steps, %d light tap%s",
                s.clouds.downscale() == 4   ? "quarter"
                : s.clouds.downscale() == 2 ? "half"
                                            : "full",
                s.clouds.temporal ? " temporal (1/4 per frame)" : "", s.clouds.minSteps, s.clouds.maxSteps,
                s.clouds.lightTaps, s.clouds.lightTaps == 1 ? "" : "s");
  out.emplace_back(buf);
  if (s.atmosphere.aerialLut)
    std::snprintf(buf, sizeof buf,
                  "Aerial perspective: 32^3 froxel LUT in the lighting; sky-view LUT %d steps",
                  s.atmosphere.skyViewSteps);
  else
    std::snprintf(buf, sizeof buf, "Aerial perspective: %d steps per pixel; sky-view LUT %d steps",
                  s.atmosphere.aerialSteps, s.atmosphere.skyViewSteps);
  out.emplace_back(buf);
  std::snprintf(buf, sizeof buf, "IBL bake: %dx%d panorama, %d prefilter samples", s.sky.panoramaWidth,
                s.sky.panoramaWidth / 2, s.sky.prefilterSamples);
  out.emplace_back(buf);
  std::snprintf(buf, sizeof buf, "Bloom: %d levels from 1/%d res", s.bloom.maxLevels,
                1 << s.bloom.startShift());
  out.emplace_back(buf);
  out.emplace_back(s.taa.crossNeighbourhood
                       ? "TAA: on, 5-tap cross clip box (hides the cheaper effects' noise)"
                       : "TAA: on (hides the cheaper effects' noise)");
  std::snprintf(buf, sizeof buf, "Render scale: %.0f%% of the output, bilinear upsample",
                s.renderScale * 100.0f);
  out.emplace_back(buf);
  return out;
}

} // namespace terranaut::passes
