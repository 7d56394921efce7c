// PlanetClouds implementation: noise generation at start-up, the march and composite programs and
// their two graph passes.
#include "passes/clouds.h"

#include "gl/debug_output.h"
#include "passes/clouds_shell.h"
#include "passes/render_data.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <string>

namespace terranaut::passes {

namespace rg = render_graph;

namespace {
gl::Texture noiseCube(int size, const char* label) {
  gl::Texture t({GL_TEXTURE_3D, GL_RGBA8, size, size, size}, label);
  t.setFilter(GL_LINEAR, GL_LINEAR);
  t.setWrap(GL_REPEAT);
  return t;
}
void generate(const gl::Program& prog, const gl::Texture& tex) {
  prog.use();
  glBindImageTexture(0, tex.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA8);
  prog.dispatchCovering(tex.desc().width, tex.desc().height, tex.desc().depth);
}
} // namespace

PlanetClouds::PlanetClouds(const gl::ShaderLoader& loader, CloudSettings settings)
    : settings_(settings),
      marchProg_(gl::Program::compute(loader, "clouds/march.comp.glsl",
                                      {"LIGHT_TAPS " + std::to_string(std::max(1, settings.quality.lightTaps))})),
      compositeProg_(gl::Program::compute(loader, "clouds/composite.comp.glsl")),
      baseNoise_(noiseCube(settings.quality.baseNoiseSize, "clouds.baseNoise")),
      detailNoise_(noiseCube(settings.quality.detailNoiseSize, "clouds.detailNoise")) {
  gl::ScopedDebugGroup group("Clouds.noise");
  const gl::Program base = gl::Program::compute(loader, "clouds/noise_gen.comp.glsl");
  const gl::Program detail = gl::Program::compute(loader, "clouds/noise_gen.comp.glsl", {"DETAIL"});
  generate(base, baseNoise_);
  generate(detail, detailNoise_);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
}

void PlanetClouds::setSettings(const CloudSettings& s) {
  const CloudQuality q = settings_.quality;
  settings_ = s;
  settings_.quality = q;
}

glm::ivec2 PlanetClouds::overlaySize(glm::ivec2 full) const {
  const int d = settings_.quality.downscale();
  return (full + d - 1) / d;
}

void PlanetClouds::dispatchMarch(GLuint overlay, GLuint depth, glm::ivec2 size, float time,
                                 float planetRadius) const {
  const CloudSettings& s = settings_;
  const GLuint id = marchProg_.id();
  const glm::mat3 frame = cloudNoiseFrame(time, s.windSpeed, planetRadius + 0.5f * (s.baseAltitude + s.topAltitude));
  glProgramUniformMatrix3fv(id, marchProg_.uniform("uNoiseFrame"), 1, GL_FALSE, glm::value_ptr(frame));
  glProgramUniform4f(id, marchProg_.uniform("uShell"), planetRadius + s.baseAltitude, planetRadius + s.topAltitude,
                     s.coverage, s.extinction);
  glProgramUniform4f(id, marchProg_.uniform("uNoise"), 1.0f / s.baseTile, 1.0f / s.detailTile, s.detailErosion, 0.0f);
  glProgramUniform4i(id, marchProg_.uniform("uSteps"), s.quality.minSteps, std::max(s.quality.minSteps, s.quality.maxSteps),
                     s.quality.downscale(), 0);
  glProgramUniform4f(id, marchProg_.uniform("uAmbient"), s.ambient.r, s.ambient.g, s.ambient.b, s.lightMarchLength);
  glBindTextureUnit(3, depth);
  glBindTextureUnit(4, baseNoise_.id());
  glBindTextureUnit(5, detailNoise_.id());
  marchProg_.use();
  glBindImageTexture(0, overlay, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  marchProg_.dispatchCovering(size.x, size.y);
}

void PlanetClouds::dispatchComposite(GLuint hdr, GLuint depth, GLuint overlay, glm::ivec2 size) const {
  glProgramUniform1i(compositeProg_.id(), compositeProg_.uniform("uStride"), settings_.quality.downscale());
  glBindTextureUnit(3, depth);
  glBindTextureUnit(6, overlay);
  compositeProg_.use();
  glBindImageTexture(0, hdr, 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA16F);
  compositeProg_.dispatchCovering(size.x, size.y);
}

rg::TextureHandle PlanetClouds::addMarchPass(rg::RenderGraph& g, rg::TextureHandle depth, glm::ivec2 renderSize,
                                             float time, float planetRadius) {
  struct MarchData {
    rg::TextureHandle overlay, depth;
  };
  const auto base = g.importTexture("clouds.baseNoise", baseNoise_.desc(), baseNoise_.id());
  const auto detail = g.importTexture("clouds.detailNoise", detailNoise_.desc(), detailNoise_.id());
  const glm::ivec2 os = overlaySize(renderSize);
  const auto& m = g.addPass<MarchData>(
      "Clouds.march",
      [&](rg::PassBuilder& b, MarchData& d) {
        b.read(base, rg::Usage::Sampled);
        b.read(detail, rg::Usage::Sampled);
        d.depth = b.read(depth, rg::Usage::Sampled);
        // Every texel is written (clear sky stores zero), so the overlay needs no clear.
        const auto created = b.create("clouds.overlay", {GL_TEXTURE_2D, GL_RGBA16F, os.x, os.y, 1, 1});
        d.overlay = b.write(created, rg::Usage::StorageWrite);
      },
      [this, time, planetRadius](const MarchData& d, rg::PassResources& res) {
        const auto& od = res.desc(d.overlay);
        dispatchMarch(res.texture(d.overlay), res.texture(d.depth), {od.width, od.height}, time, planetRadius);
      });
  return m.overlay;
}

rg::TextureHandle PlanetClouds::addCompositePass(rg::RenderGraph& g, rg::TextureHandle hdr, rg::TextureHandle depth,
                                                 rg::TextureHandle overlay) {
  struct CompositeData {
    rg::TextureHandle hdr, depth, overlay;
  };
  const auto& c = g.addPass<CompositeData>(
      "Clouds.composite",
      [&](rg::PassBuilder& b, CompositeData& d) {
        d.overlay = b.read(overlay, rg::Usage::Sampled);
        d.depth = b.read(depth, rg::Usage::Sampled);
        d.hdr = b.write(hdr, rg::Usage::StorageWrite); // read-modify-write of the same image
      },
      [this](const CompositeData& d, rg::PassResources& res) {
        const auto& hd = res.desc(d.hdr);
        dispatchComposite(res.texture(d.hdr), res.texture(d.depth), res.texture(d.overlay), {hd.width, hd.height});
      });
  return c.hdr;
}

void PlanetClouds::addToGraph(rg::RenderGraph& g, const FrameInputs& in, glm::ivec2 renderSize) {
  if (!in.clouds) return;
  rg::Blackboard& bb = g.blackboard();
  HdrData& hdr = bb.get<HdrData>();
  const rg::TextureHandle depth = bb.get<GBufferData>().depth;
  const rg::TextureHandle overlay = addMarchPass(g, depth, renderSize, in.time, in.planetRadius);
  hdr.hdr = addCompositePass(g, hdr.hdr, depth, overlay);
}

} // namespace terranaut::passes
