// DynamicSky implementation: panorama, SH9 irradiance, GGX prefilter and BRDF LUT dispatches.
#include "passes/dynamic_sky.h"

#include "gl/debug_output.h"
#include "passes/slots.h"

#include <algorithm>

namespace terranaut::passes {

namespace rg = render_graph;

namespace {
gl::Texture cube(int size, int mips, const char* label) {
  gl::Texture t({GL_TEXTURE_CUBE_MAP, GL_RGBA16F, size, size, 1, mips}, label);
  t.setFilter(mips > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR, GL_LINEAR);
  t.setWrap(GL_CLAMP_TO_EDGE);
  return t;
}
} // namespace

DynamicSky::DynamicSky(const gl::ShaderLoader& loader, Atmosphere& atmosphere, float bakeExposure,
                       DynamicSkyQuality q)
    : atmosphere_(atmosphere), exposure_(bakeExposure), quality_(q),
      panoramaProg_(gl::Program::compute(loader, "sky/panorama.comp.glsl")),
      shProg_(gl::Program::compute(loader, "sky/sh_project.comp.glsl")),
      irradianceProg_(gl::Program::compute(loader, "sky/irradiance.comp.glsl")),
      prefilterProg_(gl::Program::compute(loader, "sky/prefilter.comp.glsl")),
      brdfProg_(gl::Program::compute(loader, "sky/brdf_lut.comp.glsl")),
      skyView_({GL_TEXTURE_2D, GL_RGBA16F, Atmosphere::kSkyViewW, Atmosphere::kSkyViewH},
               "dynamicSky.skyView"),
      panorama_({GL_TEXTURE_2D, GL_RGBA16F, q.panoramaWidth, q.panoramaWidth / 2, 1,
                 gl::fullMipCount(q.panoramaWidth, q.panoramaWidth / 2)},
                "dynamicSky.panorama"),
      irradiance_{cube(q.irradianceSize, 1, "dynamicSky.irradiance0"),
                  cube(q.irradianceSize, 1, "dynamicSky.irradiance1")},
      prefiltered_{cube(q.prefilteredSize, q.prefilteredMips, "dynamicSky.prefiltered0"),
                   cube(q.prefilteredSize, q.prefilteredMips, "dynamicSky.prefiltered1")},
      brdf_({GL_TEXTURE_2D, GL_RG16F, q.brdfSize, q.brdfSize}, "dynamicSky.brdfLut"),
      sh_({.size = 9 * 16, .flags = 0, .label = "dynamicSky.sh9"}) {
  skyView_.setFilter(GL_LINEAR, GL_LINEAR);
  skyView_.setWrap(GL_CLAMP_TO_EDGE);
  panorama_.setFilter(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  glTextureParameteri(panorama_.id(), GL_TEXTURE_WRAP_S, GL_REPEAT); // azimuth wraps
  glTextureParameteri(panorama_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  brdf_.setFilter(GL_LINEAR, GL_LINEAR);
  brdf_.setWrap(GL_CLAMP_TO_EDGE);
  computeBrdfLut();
}

void DynamicSky::computeBrdfLut() {
  gl::ScopedDebugGroup group("DynamicSky.brdfLut");
  brdfProg_.use();
  glProgramUniform1i(brdfProg_.id(), brdfProg_.uniform("uSamples"), quality_.brdfSamples);
  glBindImageTexture(slots::kOutImage, brdf_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG16F);
  brdfProg_.dispatchCovering(quality_.brdfSize, quality_.brdfSize);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

void DynamicSky::runStep(int step, int set, glm::vec3 towardSun, glm::vec3 position, GLuint panorama) {
  if (step == 0) {
    atmosphere_.updateLutsIfDirty();
    const glm::vec3 sun = glm::normalize(towardSun);
    atmosphere_.dispatchSkyView(skyView_.id(), position, sun);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    atmosphere_.bindShared(skyView_.id());
    panoramaProg_.use();
    glProgramUniform3fv(panoramaProg_.id(), panoramaProg_.uniform("uOrigin"), 1, &position.x);
    glProgramUniform3fv(panoramaProg_.id(), panoramaProg_.uniform("uTowardSun"), 1, &sun.x);
    glProgramUniform1f(panoramaProg_.id(), panoramaProg_.uniform("uExposure"), exposure_);
    glBindImageTexture(slots::kOutImage, panorama_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    panoramaProg_.dispatchCovering(panorama_.desc().width, panorama_.desc().height);
    // generateMipmap reads through the texture path.
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
    panorama_.generateMipmaps();
    return;
  }
  glBindTextureUnit(slots::kPanorama, panorama);
  if (step == 1) {
    shProg_.use();
    sh_.bindBase(GL_SHADER_STORAGE_BUFFER, slots::kShBuffer);
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    irradianceProg_.use();
    glBindImageTexture(slots::kOutImage, irradiance_[set].id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    irradianceProg_.dispatchCovering(quality_.irradianceSize, quality_.irradianceSize, 6);
  } else {
    const int m = step - 2;
    const int size = std::max(quality_.prefilteredSize >> m, 1);
    prefilterProg_.use();
    glProgramUniform1f(prefilterProg_.id(), prefilterProg_.uniform("uRoughness"), mipRoughness(m));
    glProgramUniform1i(prefilterProg_.id(), prefilterProg_.uniform("uSamples"), quality_.prefilterSamples);
    glBindImageTexture(slots::kOutImage, prefiltered_[set].id(), m, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    prefilterProg_.dispatchCovering(size, size, 6);
  }
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

void DynamicSky::bake(glm::vec3 towardSun, glm::vec3 position) {
  gl::ScopedDebugGroup group("DynamicSky.bake");
  runStep(0, front_, towardSun, position, panorama_.id());
  convolve(panorama_.id());
  ++bakes_;
}

void DynamicSky::convolve(GLuint panorama) {
  gl::ScopedDebugGroup group("DynamicSky.convolve");
  for (int step = 1; step < bakeSteps(); ++step)
    runStep(step, front_, {}, {}, panorama);
}

void DynamicSky::requestBake(glm::vec3 towardSun, glm::vec3 position) {
  BakeJob& j = job_.active ? queued_ : job_;
  j = BakeJob{towardSun, position, 0, true};
}

bool DynamicSky::stepBake() {
  if (!job_.active)
    return false;
  gl::ScopedDebugGroup group("DynamicSky.bakeStep");
  runStep(job_.step, 1 - front_, job_.towardSun, job_.position, panorama_.id());
  if (++job_.step < bakeSteps())
    return false;
  front_ = 1 - front_;
  ++bakes_;
  job_ = queued_; // the queued request (if any) starts next frame
  queued_ = BakeJob{};
  return true;
}

DynamicSky::Handles DynamicSky::import(rg::RenderGraph& g) const {
  return {g.importTexture("ibl.irradiance", irradiance_[front_].desc(), irradiance_[front_].id()),
          g.importTexture("ibl.prefiltered", prefiltered_[front_].desc(), prefiltered_[front_].id()),
          g.importTexture("ibl.brdfLut", brdf_.desc(), brdf_.id())};
}

DynamicSky::Handles DynamicSky::addBakePass(rg::RenderGraph& g, glm::vec3 towardSun, glm::vec3 position) {
  Handles in = import(g);
  const auto& out = g.addPass<Handles>(
      "DynamicSkyBake",
      [&](rg::PassBuilder& b, Handles& d) {
        d.irradiance = b.write(in.irradiance, rg::Usage::StorageWrite);
        d.prefiltered = b.write(in.prefiltered, rg::Usage::StorageWrite);
        d.brdfLut = b.read(in.brdfLut, rg::Usage::Sampled);
        b.sideEffect();
      },
      [this, towardSun, position](const Handles&, rg::PassResources&) { bake(towardSun, position); });
  return out;
}

DynamicSky::Handles DynamicSky::addBakeStepPass(rg::RenderGraph& g) {
  const int back = 1 - front_;
  struct StepData {
    rg::TextureHandle irradiance, prefiltered;
  };
  const auto irr = g.importTexture("ibl.irradiance.back", irradiance_[back].desc(), irradiance_[back].id());
  const auto pre =
      g.importTexture("ibl.prefiltered.back", prefiltered_[back].desc(), prefiltered_[back].id());
  g.addPass<StepData>(
      "DynamicSkyBake.step",
      [&](rg::PassBuilder& b, StepData& d) {
        d.irradiance = b.write(irr, rg::Usage::StorageWrite);
        d.prefiltered = b.write(pre, rg::Usage::StorageWrite);
        b.sideEffect();
      },
      [this](const StepData&, rg::PassResources&) { stepBake(); });
  return import(g); // the front set as it is now: the swap, if this step completes it, shows next frame
}

} // namespace terranaut::passes
