// Blackboard entries of the frame graph: how one pass finds another's results without knowing who
// made them (GTAO publishes AoData, the sky publishes HdrData/SkyData, lighting reads both...).
#pragma once
#include "passes/frame_inputs.h"
#include "render_graph/types.h"

#include <vector>

namespace terranaut::passes {

namespace rg = terranaut::render_graph;

// G-buffer formats: see frame_inputs.h.
struct GBufferData {
  rg::TextureHandle albedo, normal, material, motion, depth;
};

// Cascaded shadow map: 4-layer GL_DEPTH_COMPONENT32F array. Its matrices live in the shadow UBO
// (binding 1, glsl/shadow/cascades.glsl), uploaded by the renderer before the graph runs.
struct ShadowData {
  rg::TextureHandle cascades;
};

// Ambient occlusion, R channel, render size (or 1x1 white until GTAO lands: sample with uv, not texel).
struct AoData {
  rg::TextureHandle ao;
};

// The HDR scene colour (GL_RGBA16F, render size). A sky pass that runs before lighting publishes it
// with the sky already written and sets skyWritten; lighting then leaves depth==0 pixels alone.
struct HdrData {
  rg::TextureHandle hdr;
  bool skyWritten = false;
};

// Cloud shadow map (PlanetClouds::addShadowPass): RGBA16F Beer shadow map seen from the sun, and the
// cloud parameter block holding its frame (glsl/clouds/shadow_sample.glsl). Lighting binds a
// no-shadow fallback when absent.
struct CloudShadowData {
  rg::TextureHandle map;
  rg::BufferHandle params;
};

// The atmosphere's LUTs as this frame's handles (Atmosphere::addSkyPass publishes them), for passes
// lit or hazed through the atmosphere after the sky (the clouds).
struct AtmosphereLutData {
  rg::TextureHandle transmittance, multiScat, skyView;
};

// The sky pass's own output for the `sky` debug view (optional).
struct SkyData {
  rg::TextureHandle sky;
};

// IBL maps as graph handles (e.g. DynamicSky::addBakePass / import in a PreLighting hook). When
// absent, the lighting imports DeferredLightingPass::ibl() (or its constant fallbacks) itself.
// irradiance holds E(n)/pi; prefiltered has prefilteredMips roughness levels.
struct IblData {
  rg::TextureHandle irradiance, prefiltered, brdfLut;
  int prefilteredMips = 1;
  float intensity = 1.0f;
};

// Persistent exposure SSBO (glsl/exposure/exposure_layout.glsl) and the histogram it was metered from.
struct ExposureData {
  rg::BufferHandle exposure;
  rg::BufferHandle histogram;
};

// Buffers a drawer reads while drawing, imported into the graph by the renderer each frame so the
// G-buffer and shadow passes can declare them (vertex pull + indirect) and a compute pass that
// fills them (the planet's march) orders before the draws. A hook that writes one must store the
// renamed handle back into its entry.
struct GeometryBufferHandles {
  struct Entry {
    GeometryDrawer* drawer = nullptr;
    rg::BufferHandle vertices; // invalid when the drawer declared none
    rg::BufferHandle indirect;
  };
  std::vector<Entry> entries;
  Entry* find(const GeometryDrawer* d) {
    for (Entry& e : entries)
      if (e.drawer == d) return &e;
    return nullptr;
  }
};

// The final RGBA8 (sRGB-encoded) image the app presents.
struct OutputData {
  rg::TextureHandle output;
};

} // namespace terranaut::passes
