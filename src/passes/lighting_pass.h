// DeferredLightingPass: compute pass turning the G-buffer, cascaded shadows, AO and the IBL maps
// into the HDR target. IBL comes from DynamicSky (the sky helper) or constant fallbacks made here.
#pragma once
#include "gl/objects.h"
#include "gl/program.h"
#include "gl/texture.h"
#include "passes/render_data.h"
#include "render_graph/render_graph.h"

namespace terranaut::passes {

// GL names of the image-based-lighting maps. Zero ids select the built-in fallbacks.
struct IblTextures {
  GLuint irradiance = 0;  // cube, diffuse irradiance (already divided by pi is NOT assumed: radiance-like)
  GLuint prefiltered = 0; // cube with mips, GGX-prefiltered radiance, mip = roughness * (mips - 1)
  GLuint brdfLut = 0;     // 2D RG: (n.v, roughness) -> (scale, bias) on F0
  int prefilteredMips = 1;
  float intensity = 1.0f;
};

class DeferredLightingPass {
public:
  // pcfSide: shadow PCF kernel side (4 = 16 taps, 2 = 4 taps; glsl/shadow/cascades.glsl).
  explicit DeferredLightingPass(const gl::ShaderLoader& loader, int pcfSide = 4);
  void setIbl(const IblTextures& ibl) { ibl_ = ibl; }
  const IblTextures& ibl() const { return ibl_; }
  IblTextures fallbackIbl() const;

  // Reads GBufferData, ShadowData, AoData, IblData if published (else ibl()), and HdrData when a sky
  // pass published one; publishes HdrData.
  void addToGraph(rg::RenderGraph& graph, glm::ivec2 size, glm::vec3 skyColor);

private:
  gl::Program program_;
  gl::Texture fallbackIrradiance_, fallbackPrefiltered_, fallbackLut_;
  gl::Sampler shadowSampler_, cubeSampler_, linearSampler_;
  IblTextures ibl_;
};

} // namespace terranaut::passes
