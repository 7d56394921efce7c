// AstronautRenderer: a skinned glTF Model on the GPU. A compute pass ("Astronaut.skin") poses every
// vertex into a world-space buffer once per frame; the G-buffer and every shadow cascade then draw
// that buffer by vertex pulling, so shadows track the live pose. The previous frame's skinned buffer
// is kept (ping-pong) for motion vectors.
#pragma once
#include "astronaut/animation.h"
#include "astronaut/gpu/skin_layout.h"
#include "astronaut/gpu/skin_palette.h"
#include "astronaut/model.h"
#include "gl/buffer.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "gl/texture.h"
#include "passes/renderer.h"

#include <span>
#include <string>
#include <vector>

namespace terranaut::astronaut::gpu {

namespace rg = terranaut::render_graph;

class AstronautRenderer final : public passes::GeometryDrawer {
public:
  // Uploads the static data and keeps a copy of the hierarchy only (no reference to `model`).
  AstronautRenderer(const Model& model, const gl::ShaderLoader& loader, std::string name = "Astronaut");
  AstronautRenderer(const AstronautRenderer&) = delete;
  AstronautRenderer& operator=(const AstronautRenderer&) = delete;

  // Starts a new frame: builds the palette from `pose` (node-local TRS, e.g. the state machine's)
  // and uploads it with the model-to-world matrix. The previous frame's skinned result is kept.
  void setPose(const Pose& pose, const glm::mat4& modelMatrix);
  // Same with a palette already built (layout() order; for a single-skin model that is the identity
  // matrix followed by that skin's skinMatrices()).
  void setPalette(std::span<const glm::mat4> palette, const glm::mat4& modelMatrix);

  // The "Astronaut.skin" compute pass, the drawer's GPU update: writes this frame's skinned buffer.
  void addGpuUpdate(rg::RenderGraph& graph, passes::DrawerBufferHandles& handles) override;
  // Records the dispatch now, outside any graph (tests); the caller issues the barrier it needs.
  void skinNow();
  passes::GeometryBuffers buffers() const override;

  const char* name() const override { return name_.c_str(); }
  void drawGBuffer(GLuint viewUbo) override;
  void drawShadow(const glm::mat4& lightViewProj, int cascade) override;
  std::uint64_t triangleCount() const override { return indexCount_ / 3; }

  // 1 drawn .. 0 gone: the G-buffer draw discards a per-frame ordered dither of the rest (the camera
  // forced close, 1 - OrbitCamera::astronautFade()). Shadows keep the whole figure.
  void setOpacity(float opacity);
  float opacity() const { return opacity_; }

  const PaletteLayout& layout() const { return layout_; }
  std::size_t vertexCount() const { return vertexCount_; }
  // Synchronous read-backs (tests): this frame's or the previous frame's skinned vertices.
  std::vector<SkinnedVertex> readSkinned(bool previous = false) const;

private:
  struct DrawRange {
    std::uint32_t firstIndex, indexCount;
    int material;
  };
  struct GpuMaterial {
    glm::vec4 baseColor{1.0f};
    float roughness = 1.0f, metalness = 1.0f;
    int texture = -1;
  };
  void bindDrawInputs() const;
  const gl::Buffer& current() const { return skinned_[cur_]; }
  const gl::Buffer& previous() const { return skinned_[prevValid_ ? 1 - cur_ : cur_]; }

  std::string name_;
  gl::Program skin_, gbuffer_, shadow_;
  Model skeleton_; // nodes, roots and skins only
  PaletteLayout layout_;
  std::size_t vertexCount_ = 0, indexCount_ = 0;
  gl::Buffer positions_, normals_, joints_, weights_, paletteBase_, uvs_, indices_, palette_;
  gl::Buffer skinned_[2];
  gl::VertexArray vao_;
  std::vector<gl::Texture> textures_;
  gl::Texture white_;
  gl::Sampler sampler_;
  std::vector<GpuMaterial> materials_;
  std::vector<DrawRange> draws_;
  std::vector<glm::mat4> paletteScratch_, globalsScratch_;
  glm::mat4 modelMatrix_{1.0f};
  float opacity_ = 1.0f;
  int cur_ = 0;
  bool skinnedThisPose_ = false; // the current pose has been skinned into skinned_[cur_]
  bool prevValid_ = false;       // skinned_[1 - cur_] holds the previous frame's pose
};

} // namespace terranaut::astronaut::gpu
