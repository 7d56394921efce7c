// The handle bundles the frame's passes hand each other (Renderer::buildFrame chains them in the
// open), and FrameResources, everything one frame produced.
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

// Ambient occlusion, R channel, render size (or 1x1 white without GTAO: sample with uv, not texel).
struct AoData {
  rg::TextureHandle ao;
};

// Cloud shadow map (PlanetClouds::addShadowPass): RGBA16F Beer shadow map seen from the sun, and the
// cloud parameter block holding its frame (glsl/clouds/shadow_sample.glsl). Lighting binds a
// no-shadow fallback (DeferredLightingPass::noCloudShadow) when the clouds are off.
struct CloudShadowData {
  rg::TextureHandle map;
  rg::BufferHandle params;
};

// The atmosphere's LUTs as this frame's handles (Atmosphere::addSkyPass's lutsOut), for passes
// lit or hazed through the atmosphere after the sky (the clouds).
struct AtmosphereLutData {
  rg::TextureHandle transmittance, multiScat, skyView;
};

// The low preset's aerial-perspective froxel volumes (AerialLut::add): the lighting applies them when
// both are valid. maxDist: the distance of the last slice (slice k at maxDist * (k / (slices-1))^2).
struct AerialLutData {
  rg::TextureHandle inScatter, transmittance;
  float maxDist = 0.0f;
};

// IBL maps as graph handles (DynamicSky::addBakePass / import, or DeferredLightingPass::importIbl).
// irradiance holds E(n)/pi; prefiltered has prefilteredMips roughness levels.
struct IblData {
  rg::TextureHandle irradiance, prefiltered, brdfLut;
  int prefilteredMips = 1;
  float intensity = 1.0f;
};

// The bloom chain's finest accumulated level (half the render size, the sum of every level's blur)
// and its mix weights (Bloom::add). The composite adds it (glsl/post/bloom_mix.glsl); chain is invalid
// without bloom.
struct BloomData {
  rg::TextureHandle chain;
  float intensity = 0.0f; // lerp weight of the bloom image
  float invLevels = 1.0f; // 1 / level count: the chain holds the sum of the levels
};

// Persistent exposure SSBO (glsl/exposure/exposure_layout.glsl) and the histogram it was metered from.
struct ExposureData {
  rg::BufferHandle exposure;
  rg::BufferHandle histogram;
};

// Buffers a drawer reads while drawing, imported into the graph each frame so the G-buffer and shadow
// passes can declare them (vertex pull + indirect) and the drawer's own GPU update (the planet's
// march, the astronaut's skinning) orders before the draws.
struct DrawerBufferHandles {
  GeometryDrawer* drawer = nullptr;
  rg::BufferHandle vertices; // invalid when the drawer declared none
  rg::BufferHandle indirect;
  rg::BufferHandle culled; // per-view draw commands (GeometryDrawer::addCullPass), invalid without
};
struct GeometryBufferHandles {
  using Entry = DrawerBufferHandles;
  std::vector<Entry> entries;
  Entry* find(const GeometryDrawer* d) {
    for (Entry& e : entries)
      if (e.drawer == d)
        return &e;
    return nullptr;
  }
};

// Every handle the frame function (Renderer::buildFrame) produced, in the order it produced them.
struct FrameResources {
  GeometryBufferHandles geometry; // after the drawers' GPU updates
  ShadowData shadow;
  GBufferData gbuffer;
  AoData ao;
  IblData ibl;
  CloudShadowData cloudShadow; // the clouds' sun-view map, or the lighting's no-shadow fallback
  rg::TextureHandle hdrLit;    // HDR after sky + lighting: what the exposure meters
  ExposureData exposure;
  rg::TextureHandle hdrScene; // after gizmo, aerial perspective and clouds: TAA's input
  rg::TextureHandle hdr;      // after TAA (and the bloom mix in debug views): the composite's input
  BloomData bloom;            // the chain the composite adds (invalid in debug views and without bloom)
  rg::TextureHandle output;   // RGBA8 sRGB-encoded, imported, presented
};

} // namespace terranaut::passes
