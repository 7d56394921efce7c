// AstronautRenderer: static uploads, per-frame palette, the skinning compute pass and the draws.
#include "astronaut/gpu/astronaut_renderer.h"

#include "passes/render_data.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

namespace terranaut::astronaut::gpu {

namespace {
template <class T> gl::Buffer staticBuffer(const std::vector<T>& v, const std::string& label) {
  // Zero-length SSBOs are not bindable: keep at least one element.
  const std::size_t bytes = std::max<std::size_t>(v.size() * sizeof(T), sizeof(T));
  std::vector<T> data = v;
  data.resize(std::max<std::size_t>(v.size(), 1));
  return gl::Buffer(gl::BufferDesc{bytes, 0, data.data(), label});
}
} // namespace

AstronautRenderer::AstronautRenderer(const Model& model, const gl::ShaderLoader& loader, std::string name)
    : name_(std::move(name)), skin_(gl::Program::compute(loader, "astronaut/skin.comp.glsl")),
      gbuffer_(
          gl::Program::graphics(loader, "astronaut/astronaut.vert.glsl", "astronaut/astronaut.frag.glsl")),
      shadow_(gl::Program::graphics(loader, "astronaut/astronaut.vert.glsl", "gbuffer/depth_only.frag.glsl",
                                    {"SHADOW_PASS"})),
      layout_(makePaletteLayout(model)), vertexCount_(model.positions.size()),
      indexCount_(model.indices.size()), vao_(name_ + ".vao"),
      sampler_(gl::SamplerDesc{GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, GL_NONE, GL_LEQUAL, 4.0f},
               name_ + ".sampler") {
  // Only the hierarchy is needed to pose: keep that, not the vertex arrays.
  skeleton_.nodes = model.nodes;
  skeleton_.roots = model.roots;
  skeleton_.skins = model.skins;
  // The loader fills every attribute; padding only guards hand-built models against reads past the end.
  std::vector<glm::vec2> uvs = model.uvs;
  uvs.resize(vertexCount_, glm::vec2(0.0f));
  std::vector<glm::vec4> normals = model.normals;
  normals.resize(vertexCount_, glm::vec4(0.0f, 1.0f, 0.0f, 0.0f));
  positions_ = staticBuffer(model.positions, name_ + ".bindPositions");
  normals_ = staticBuffer(normals, name_ + ".bindNormals");
  joints_ = staticBuffer(layout_.joints, name_ + ".joints");
  weights_ = staticBuffer(layout_.weights, name_ + ".weights");
  paletteBase_ = staticBuffer(layout_.vertexBase, name_ + ".paletteBase");
  uvs_ = staticBuffer(uvs, name_ + ".uvs");
  indices_ = staticBuffer(model.indices, name_ + ".indices");
  palette_ = gl::Buffer(
      gl::BufferDesc{layout_.size * sizeof(glm::mat4), GL_DYNAMIC_STORAGE_BIT, nullptr, name_ + ".palette"});
  const std::size_t skinnedBytes = std::max<std::size_t>(vertexCount_, 1) * sizeof(SkinnedVertex);
  for (int i = 0; i < 2; ++i)
    skinned_[i] =
        gl::Buffer(gl::BufferDesc{skinnedBytes, 0, nullptr, name_ + ".skinned" + std::to_string(i)});
  glVertexArrayElementBuffer(vao_.id(), indices_.id());

  white_ = gl::onePixelTexture(GL_SRGB8_ALPHA8, {1.0f, 1.0f, 1.0f, 1.0f}, name_ + ".white");
  for (const Texture& t : model.textures) {
    const bool ok =
        t.width > 0 && t.height > 0 && t.rgba.size() == std::size_t(t.width) * std::size_t(t.height) * 4;
    if (!ok) {
      textures_.emplace_back(); // drawn white
      continue;
    }
    gl::Texture tex(
        {GL_TEXTURE_2D, GL_SRGB8_ALPHA8, t.width, t.height, 1, gl::fullMipCount(t.width, t.height)},
        name_ + ".tex." + t.name);
    // glTF uv (0,0) is the image's first (top) row, which is also GL's first row: no flip.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    tex.upload(0, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    tex.generateMipmaps();
    textures_.push_back(std::move(tex));
  }
  for (const Material& m : model.materials) {
    GpuMaterial g;
    g.baseColor = m.baseColorFactor;
    g.roughness = std::clamp(m.roughnessFactor, 0.0f, 1.0f);
    g.metalness = std::clamp(m.metallicFactor, 0.0f, 1.0f);
    g.texture = (m.baseColorTexture >= 0 && std::size_t(m.baseColorTexture) < textures_.size() &&
                 textures_[std::size_t(m.baseColorTexture)])
                    ? m.baseColorTexture
                    : -1;
    materials_.push_back(g);
  }
  // A mesh drawn by no node keeps its bind pose (as in skinModel), so every primitive is drawn once.
  for (const Mesh& mesh : model.meshes)
    for (const Primitive& p : mesh.primitives)
      if (p.indexCount > 0 && std::size_t(p.firstIndex) + p.indexCount <= indexCount_)
        draws_.push_back({p.firstIndex, p.indexCount, p.material});

  setPose(restPose(model), glm::mat4(1.0f));
}

void AstronautRenderer::setPose(const Pose& pose, const glm::mat4& modelMatrix) {
  buildPalette(skeleton_, layout_, pose, paletteScratch_, globalsScratch_);
  setPalette(paletteScratch_, modelMatrix);
}

void AstronautRenderer::setPalette(std::span<const glm::mat4> palette, const glm::mat4& modelMatrix) {
  if (skinnedThisPose_) {
    // A new frame: last frame's result becomes the previous buffer, the older one is overwritten.
    cur_ = 1 - cur_;
    prevValid_ = true;
  }
  skinnedThisPose_ = false;
  const std::size_t n = std::min<std::size_t>(palette.size(), layout_.size);
  if (n > 0)
    palette_.upload(palette.data(), n * sizeof(glm::mat4));
  modelMatrix_ = modelMatrix;
}

void AstronautRenderer::skinNow() {
  // Skinning the same pose twice means nothing moved: the previous frame is this one.
  if (skinnedThisPose_)
    prevValid_ = false;
  skinnedThisPose_ = true;
  if (vertexCount_ == 0)
    return;
  skin_.use();
  glUniformMatrix4fv(skin_.uniform("uModel"), 1, GL_FALSE, glm::value_ptr(modelMatrix_));
  glUniform1ui(skin_.uniform("uVertexCount"), static_cast<GLuint>(vertexCount_));
  positions_.bindBase(GL_SHADER_STORAGE_BUFFER, kBindPositions);
  normals_.bindBase(GL_SHADER_STORAGE_BUFFER, kBindNormals);
  joints_.bindBase(GL_SHADER_STORAGE_BUFFER, kJoints);
  weights_.bindBase(GL_SHADER_STORAGE_BUFFER, kWeights);
  paletteBase_.bindBase(GL_SHADER_STORAGE_BUFFER, kPaletteBase);
  palette_.bindBase(GL_SHADER_STORAGE_BUFFER, kPalette);
  current().bindBase(GL_SHADER_STORAGE_BUFFER, kSkinned);
  skin_.dispatchCovering(static_cast<int>(vertexCount_));
}

passes::GeometryBuffers AstronautRenderer::buffers() const {
  passes::GeometryBuffers b;
  b.vertices = current().id();
  b.vertexBytes = current().size();
  return b;
}

void AstronautRenderer::addGpuUpdate(rg::RenderGraph& graph, passes::DrawerBufferHandles& handles) {
  struct Data {
    rg::BufferHandle skinned;
  };
  const Data& d = graph.addPass<Data>(
      name_ + ".skin",
      [&](rg::PassBuilder& b, Data& data) { data.skinned = b.write(handles.vertices, rg::Usage::SsboWrite); },
      [this](const Data&, rg::PassResources&) { skinNow(); });
  handles.vertices = d.skinned;
}

void AstronautRenderer::bindDrawInputs() const {
  current().bindBase(GL_SHADER_STORAGE_BUFFER, kSkinned);
  previous().bindBase(GL_SHADER_STORAGE_BUFFER, kPrevSkinned);
  uvs_.bindBase(GL_SHADER_STORAGE_BUFFER, kUvs);
}

void AstronautRenderer::drawGBuffer(GLuint /*viewUbo: bound at binding 0 by the pass*/) {
  GLint prevVao = 0;
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &prevVao);
  gbuffer_.use();
  bindDrawInputs();
  glBindVertexArray(vao_.id());
  glBindSampler(kBaseColorUnit, sampler_.id());
  const GLint baseColor = gbuffer_.uniform("uBaseColor"), material = gbuffer_.uniform("uMaterial");
  glUniform1f(gbuffer_.uniform("uOpacity"), opacity_);
  for (const DrawRange& r : draws_) {
    const GpuMaterial m = r.material >= 0 && std::size_t(r.material) < materials_.size()
                              ? materials_[std::size_t(r.material)]
                              : GpuMaterial{};
    glUniform4fv(baseColor, 1, glm::value_ptr(m.baseColor));
    glUniform2f(material, m.roughness, m.metalness);
    glBindTextureUnit(kBaseColorUnit, m.texture >= 0 ? textures_[std::size_t(m.texture)].id() : white_.id());
    glDrawElements(GL_TRIANGLES, GLsizei(r.indexCount), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(std::uintptr_t(r.firstIndex) * sizeof(std::uint32_t)));
  }
  glBindSampler(kBaseColorUnit, 0);
  glBindVertexArray(GLuint(prevVao));
}

void AstronautRenderer::setOpacity(float opacity) {
  opacity_ = std::clamp(opacity, 0.0f, 1.0f);
}

void AstronautRenderer::drawShadow(const glm::mat4& lightViewProj, int /*cascade*/) {
  GLint prevVao = 0;
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &prevVao);
  shadow_.use();
  glUniformMatrix4fv(shadow_.uniform("uLightViewProj"), 1, GL_FALSE, glm::value_ptr(lightViewProj));
  current().bindBase(GL_SHADER_STORAGE_BUFFER, kSkinned);
  glBindVertexArray(vao_.id());
  for (const DrawRange& r : draws_)
    glDrawElements(GL_TRIANGLES, GLsizei(r.indexCount), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(std::uintptr_t(r.firstIndex) * sizeof(std::uint32_t)));
  glBindVertexArray(GLuint(prevVao));
}

std::vector<SkinnedVertex> AstronautRenderer::readSkinned(bool previousFrame) const {
  std::vector<SkinnedVertex> v(vertexCount_);
  if (!v.empty())
    (previousFrame ? previous() : current()).read(v.data(), v.size() * sizeof(SkinnedVertex));
  return v;
}

} // namespace terranaut::astronaut::gpu
