// DynamicSky: image-based lighting from the atmosphere. bake() renders a world-space equirect panorama
// of the sky seen from the bake point, then convolves a diffuse irradiance cube (via SH9) and a GGX
// prefiltered specular cube; the split-sum BRDF LUT is computed once at construction.
//
// World space (spec §6): the panorama and cubes are indexed by world direction, so the lighting looks
// them up with world normals/reflections directly. The zenith of the baked sky is normalize(position)
// of the bake point (the player), i.e. the local sky as the player sees it, stored by world direction;
// since the sun is pinned to the player, the 0.02 rad sun gate also re-bakes as the player walks.
// Incremental re-bakes: requestBake() starts a bake into a second (back) set of maps, addBakeStepPass()
// runs one step of it per frame (panorama | SH + irradiance | one prefilter mip each) and the finished
// set becomes the front one, so a gate firing costs one step per frame instead of a whole-bake spike
// and the lighting always reads a complete set. A request during a bake is queued (latest wins).
// GL objects: create and use on the context's thread. The caller gates bake() (game::IblBakeGate).
#pragma once

#include "gl/bindings.h"
#include "gl/buffer.h"
#include "gl/program.h"
#include "gl/texture.h"
#include "passes/atmosphere.h"
#include "passes/pass_params.h"
#include "render_graph/gl_backend.h"
#include "render_graph/render_graph.h"

#include <memory>
#include <vector>

namespace terranaut::passes {

struct DynamicSkyQuality {
  int panoramaWidth = 256; // equirect, height = width / 2
  int irradianceSize = 32;
  int prefilteredSize = 128;
  int prefilteredMips = 6; // 128 .. 4; roughness of mip m = m / (mips - 1)
  int prefilterSamples = 32;
  int brdfSize = 128;
  int brdfSamples = 256;
};

class DynamicSky {
public:
  DynamicSky(const gl::ShaderLoader& loader, Atmosphere& atmosphere, float bakeExposure = 0.7f,
             DynamicSkyQuality quality = {});

  // Immediate GL: panorama from `position` with the sun toward `towardSun`, then convolve(). Each step
  // is a small graph of its own whose closing barrier makes the results visible to texture fetches.
  void bake(glm::vec3 towardSun, glm::vec3 position);
  // Convolves any equirect RGBA16F panorama of panorama() size with a full mip chain (tests, custom
  // skies); bake() calls it with panorama().
  void convolve(GLuint panorama);
  // Graph form of bake(): a side-effect pass "DynamicSkyBake"; returns the IBL textures as imported
  // handles written by it, for the lighting to read.
  struct Handles {
    render_graph::TextureHandle irradiance, prefiltered, brdfLut;
  };
  Handles addBakePass(render_graph::RenderGraph& g, glm::vec3 towardSun, glm::vec3 position);
  // Imports without baking (frames where the gate is closed).
  Handles import(render_graph::RenderGraph& g) const;

  // Incremental bake (see the file comment). stepBake() runs one step now (immediate GL) and returns
  // true when that step completed the set and swapped it to the front.
  void requestBake(glm::vec3 towardSun, glm::vec3 position);
  bool bakeInProgress() const { return job_.active; }
  bool stepBake();
  int bakeSteps() const { return 2 + quality_.prefilteredMips; }
  // Graph form of one step: side-effect pass "DynamicSkyBake.step" writing the back set; returns the
  // front set's handles (what the lighting reads this frame).
  Handles addBakeStepPass(render_graph::RenderGraph& g);

  GLuint irradiance() const { return irradiance_[front_].id(); }   // cube, RGBA16F, E(n)/pi
  GLuint prefiltered() const { return prefiltered_[front_].id(); } // cube, RGBA16F, mips = roughness levels
  GLuint brdfLut() const { return brdf_.id(); }      // 2D RG16F: (NdotV, roughness) -> scale, bias
  GLuint panorama() const { return panorama_.id(); } // 2D RGBA16F equirect, full mips
  int prefilteredMips() const { return quality_.prefilteredMips; }
  int bakeCount() const { return bakes_; }
  float bakeExposure() const { return exposure_; }
  void setBakeExposure(float e) { exposure_ = e; }
  const DynamicSkyQuality& quality() const { return quality_; }
  // Roughness stored in mip `level`: the lighting picks lod = roughness * (mips - 1).
  float mipRoughness(int level) const { return float(level) / float(quality_.prefilteredMips - 1); }

private:
  struct BakeJob {
    glm::vec3 towardSun{0.0f, 1.0f, 0.0f}, position{0.0f};
    int step = 0;
    bool active = false;
  };
  void computeBrdfLut();
  // Step 0: sky view + panorama + mips; 1: SH9 + irradiance; 2 + m: prefilter mip m; into `set`.
  void runStep(int step, int set, glm::vec3 towardSun, glm::vec3 position, GLuint panorama);
  void addPanoramaPasses(render_graph::RenderGraph& g, render_graph::TextureHandle pano, glm::vec3 sun,
                         glm::vec3 position);
  void addIrradiancePasses(render_graph::RenderGraph& g, render_graph::TextureHandle pano, int set);
  void addPrefilterPass(render_graph::RenderGraph& g, render_graph::TextureHandle pano, int set, int mip);

  Atmosphere& atmosphere_;
  float exposure_;
  DynamicSkyQuality quality_;
  gl::Program panoramaProg_, shProg_, irradianceProg_, prefilterProg_, brdfProg_;
  gl::Texture skyView_, panorama_, irradiance_[2], prefiltered_[2], brdf_;
  gl::Buffer sh_;
  gl::UniformBlock<SkyBakeParams> brdfParams_{"dynamicSky.brdfParams"},
      panoramaParams_{"dynamicSky.panoramaParams"};
  std::vector<gl::UniformBlock<SkyBakeParams>> prefilterParams_; // one per mip
  // The bake's own graph (steps run inside a frame pass or immediately); kept so its runtime carries
  // the bake objects' hazards from step to step.
  std::unique_ptr<render_graph::ImmediateGraph> bakeGraph_;
  int bakes_ = 0;
  int front_ = 0; // the set the lighting reads
  BakeJob job_, queued_;
};

} // namespace terranaut::passes
