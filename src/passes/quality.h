// Quality presets (--quality low|medium|high): one table saying what every pass does per preset,
// so llvmpipe (2 cores, every texel on the CPU) can play at 30 fps at 640x360 while a GPU keeps the
// full image. Default: low on a software renderer (GlCaps::software), high on a GPU. TAA is on in
// every preset: it hides the noise of the cheaper effects (fewer AO directions, cloud steps).
#pragma once

#include "passes/atmosphere.h"
#include "passes/bloom.h"
#include "passes/clouds.h"
#include "passes/dynamic_sky.h"
#include "passes/gtao.h"
#include "passes/taa.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace terranaut::passes {

enum class Quality { Low, Medium, High };

struct QualitySettings {
  Quality quality = Quality::High;
  int shadowCascades = 4; // 1..kCascadeCount active cascades over the same shadow distance
  int shadowPcfSide = 4;  // taps per side of the PCF kernel (4 = 16 bilinear taps, 2 = 4, 1 = 1)
  int shadowResolutionCap = 2048;
  // One cascade over the whole world's bounding sphere (CascadeParams::worldRadius) instead of the
  // camera's frustum slices: on the small planet that sphere is smaller than any far slice's.
  bool shadowWorldFit = false;
  bool gtao = true; // off: the lighting reads a 1x1 white AO
  GtaoSettings gtaoSettings;
  BloomSettings bloom;
  CloudQuality clouds;
  AtmosphereQuality atmosphere;
  DynamicSkyQuality sky;
  TaaSettings taa;
  int exposureStride = 1; // MeteringParams::stride: the histogram bins every Nth pixel per axis
  // Internal resolution / output (RendererOptions::renderScale): every pass runs on fewer pixels and
  // the composite upsamples; the HUD stays at the output size.
  float renderScale = 1.0f;
  // Sky, lighting, gizmo and cloud composite in one full-screen pass (RendererOptions::mergedShading).
  bool mergedShading = false;
};

QualitySettings qualitySettings(Quality q);
// --quality when given, else low on software renderers and high elsewhere.
Quality defaultQuality(std::optional<Quality> requested, bool softwareRenderer);
std::string_view qualityName(Quality q);
std::optional<Quality> parseQuality(std::string_view name);

// One line per pass: "Shadows: 2 cascades, 4-tap PCF" (README table, tests, HUD help).
std::vector<std::string> describeQuality(const QualitySettings& s);

} // namespace terranaut::passes
