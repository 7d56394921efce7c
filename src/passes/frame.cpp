// Renderer::buildFrame: the whole frame in one place, in execution order. Every stage takes the
// handles it reads and returns the ones it wrote, so the order below is the data flow
// (docs/architecture.md): geometry updates -> shadows + G-buffer -> AO, IBL, cloud shadows -> sky + lighting
// -> exposure
// -> gizmo, aerial perspective, clouds -> TAA -> bloom -> composite -> present. With mergedShading (no
// preset) the cloud march runs first and one Shading pass does sky, lighting, gizmo and composite.
#include "passes/atmosphere.h"
#include "passes/dynamic_sky.h"
#include "passes/renderer.h"
#include "passes/tile_classify.h"

#include <optional>
#include <utility>

namespace terranaut::passes {

FrameResources Renderer::buildFrame(rg::RenderGraph& g, const FrameInputs& in) {
  FrameResources f;
  f.geometry = importGeometry(g);
  for (GeometryBufferHandles::Entry& e : f.geometry.entries) {
    e.drawer->addGpuUpdate(g, e); // march, skinning
    if (options_.cullGeometry)
      e.drawer->addCullPass(g, e, drawViews_); // per-view draw lists (the planet's chunks)
  }

  f.shadow = shadow_.add(g, cascades_, f.geometry, options_.cascades.count);
  f.gbuffer = gbuffer_.add(g, renderSize_, f.geometry, viewUbo_.id());
  f.ao = gtao_ ? gtao_->add(g, f.gbuffer, in)
               : AoData{g.importTexture("ao.white", whiteAo_.desc(), whiteAo_.id())};
  f.ibl = sky_ ? skyIbl(g, in) : lighting_.importIbl(g);
  std::optional<CloudShadowData> cloudShadow;
  if (clouds_)
    cloudShadow = clouds_->addShadowPass(g, in); // nullopt with --noclouds or no shadow map
  f.cloudShadow = cloudShadow ? *cloudShadow : lighting_.noCloudShadow(g);

  rg::TextureHandle hdr;
  if (shading_) {
    hdr = addMergedShading(g, in, f); // no preset: one Shading pass (shading_pass.h)
  } else {
    // The sky writes the pixels without geometry, the lighting the others: no clear needed.
    hdr = g.createTexture("hdr", {GL_TEXTURE_2D, GL_RGBA16F, renderSize_.x, renderSize_.y, 1, 1});
    AtmosphereLutData skyLuts; // the sky pass's LUTs, which light and haze the clouds
    const TileListData tiles =
        tiles_ ? tiles_->add(g, f.gbuffer.depth) : TileListData{}; // sky/geometry tiles
    if (atmosphere_)
      hdr = atmosphere_->addSkyPass(g, hdr, f.gbuffer.depth, &skyLuts, tiles.sky);
    DeferredLightingPass::Params lit{!atmosphere_, options_.skyColor, {}, tiles.geometry};
    if (aerialLut_) // the low preset hazes in the lighting; the gizmo is then drawn unhazed
      lit.aerial = aerialLut_->add(g, *atmosphere_, skyLuts, in.camera.position,
                                   options_.planetRadius + options_.atmosphereHeight);
    hdr = lighting_.add(g, hdr, f.gbuffer, f.shadow, f.ao, f.ibl, f.cloudShadow, lit);
    f.hdrLit = hdr;
    f.exposure = exposure_.add(g, hdr, {in.autoExposure, in.fixedExposure, in.dt, options_.metering});

    if (in.brush.visible)
      hdr = gizmo_.add(g, hdr, f.gbuffer.depth, in.brush, view_.viewProj);
    if (atmosphere_ && !aerialLut_)
      hdr = atmosphere_->addAerialPerspectivePass(g, hdr, f.gbuffer.depth);
    if (clouds_ && in.clouds)
      hdr = clouds_->add(g, hdr, f.gbuffer.depth, atmosphere_ ? &skyLuts : nullptr, in, renderSize_);
    f.hdrScene = hdr;
  }

  if (taa_)
    hdr = taa_->add(g, hdr, f.gbuffer, in); // resolves the jitter; passes through when !in.taa
  if (bloom_) { // the composite mixes the chain in; the debug views show the mixed HDR
    f.bloom = bloom_->add(g, hdr);
    if (in.view != DebugView::Final)
      hdr = bloom_->mix(g, hdr, std::exchange(f.bloom, {}));
  }
  f.hdr = hdr;

  f.output = composite_.add(g, in.view, f, g.importTexture("output", output_.desc(), output_.id()),
                            {options_.skyColor, options_.litViewExposure, sky_ != nullptr});
  g.present(f.output); // the app blits, samples (HUD) or reads it next
  return f;
}

// With mergedShading (on in no preset): the clouds are marched first, then one Shading pass shades
// every pixel (sky, lighting, gizmo, cloud composite); sets f.hdrLit, f.exposure and f.hdrScene and
// returns f.hdrScene.
rg::TextureHandle Renderer::addMergedShading(rg::RenderGraph& g, const FrameInputs& in, FrameResources& f) {
  const AtmosphereLutData skyLuts = atmosphere_->addFrameLuts(g);
  const AerialLutData aerial = aerialLut_->add(g, *atmosphere_, skyLuts, in.camera.position,
                                               options_.planetRadius + options_.atmosphereHeight);
  std::optional<CloudOverlayData> clouds;
  if (clouds_)
    clouds = clouds_->addMarch(g, f.gbuffer.depth, &skyLuts, in, renderSize_);
  const BrushGizmoParams gizmo =
      in.brush.visible ? brushGizmoParams(in.brush, view_.viewProj, renderSize_) : BrushGizmoParams{};
  const ShadingPass::Outputs out = shading_->add(g, renderSize_,
                                                 {f.gbuffer, f.shadow, f.ao, f.ibl, f.cloudShadow, aerial,
                                                  skyLuts, clouds, gizmo, atmosphere_->uniformBuffer()});
  f.hdrLit = out.lit;
  f.exposure = exposure_.add(g, f.hdrLit, {in.autoExposure, in.fixedExposure, in.dt, options_.metering});
  f.hdrScene = out.hdr;
  return out.hdr;
}

// The IBL maps: the first frame bakes them whole; later gate firings re-bake one step per frame into
// the back set (DynamicSky::requestBake), so walking never costs a whole-bake frame.
IblData Renderer::skyIbl(rg::RenderGraph& g, const FrameInputs& in) {
  atmosphere_->setSkyViewInputs(in.camera.position, in.towardSun);
  DynamicSky::Handles h;
  if (sky_->bakeCount() == 0) {
    h = sky_->addBakePass(g, in.towardSun, in.bakePosition);
  } else {
    if (in.sunMovedPastGate)
      sky_->requestBake(in.towardSun, in.bakePosition);
    h = sky_->bakeInProgress() ? sky_->addBakeStepPass(g) : sky_->import(g);
  }
  return IblData{h.irradiance, h.prefiltered, h.brdfLut, sky_->prefilteredMips()};
}

} // namespace terranaut::passes
