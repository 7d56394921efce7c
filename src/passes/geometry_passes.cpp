// G-buffer and shadow passes: fixed-function state set here, drawing delegated to GeometryDrawers.
#include "passes/geometry_passes.h"

#include "passes/slots.h"

#include <algorithm>

#include <string>

namespace terranaut::passes {

namespace {
// Declares each drawer's vertex-pull and indirect buffers (and per-view culled commands), so compute
// that writes them runs first.
void declareDrawerBuffers(rg::PassBuilder& b, const GeometryBufferHandles& geometry) {
  for (const GeometryBufferHandles::Entry& e : geometry.entries) {
    if (e.vertices.valid())
      b.read(e.vertices, rg::Usage::VertexPull);
    if (e.indirect.valid())
      b.read(e.indirect, rg::Usage::IndirectArgs);
    if (e.culled.valid())
      b.read(e.culled, rg::Usage::IndirectArgs);
  }
}
std::vector<GeometryDrawer*> drawersOf(const GeometryBufferHandles& geometry) {
  std::vector<GeometryDrawer*> drawers;
  for (const GeometryBufferHandles::Entry& e : geometry.entries)
    drawers.push_back(e.drawer);
  return drawers;
}
} // namespace

GBufferPass::GBufferPass() : fbo_("gbuffer.fbo"), emptyVao_("gbuffer.emptyVao") {}

GBufferData GBufferPass::add(rg::RenderGraph& graph, glm::ivec2 size, const GeometryBufferHandles& geometry,
                             GLuint viewUbo) {
  const std::vector<GeometryDrawer*> drawers = drawersOf(geometry);
  return graph.addPass<GBufferData>(
      "GBuffer",
      [&](rg::PassBuilder& b, GBufferData& g) {
        auto make = [&](const char* name, GLenum fmt) {
          return b.create(name, {GL_TEXTURE_2D, fmt, size.x, size.y, 1, 1});
        };
        g.albedo = b.write(make("gbuffer.albedo", GL_RGBA8), rg::Usage::ColorAttachment);
        g.normal = b.write(make("gbuffer.normal", GL_RG16F), rg::Usage::ColorAttachment);
        g.material = b.write(make("gbuffer.material", GL_RG8), rg::Usage::ColorAttachment);
        g.motion = b.write(make("gbuffer.motion", GL_RG16F), rg::Usage::ColorAttachment);
        g.depth = b.write(make("gbuffer.depth", GL_DEPTH_COMPONENT32F), rg::Usage::DepthAttachment);
        declareDrawerBuffers(b, geometry);
      },
      [this, drawers, viewUbo, size](const GBufferData& g, rg::PassResources& res) {
        const GLuint fbo = fbo_.id();
        glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, res.texture(g.albedo), 0);
        glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT1, res.texture(g.normal), 0);
        glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT2, res.texture(g.material), 0);
        glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT3, res.texture(g.motion), 0);
        glNamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, res.texture(g.depth), 0);
        const GLenum bufs[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,
                               GL_COLOR_ATTACHMENT3};
        glNamedFramebufferDrawBuffers(fbo, 4, bufs);
        const float zero[4] = {0, 0, 0, 0};
        for (int i = 0; i < 4; ++i)
          glClearNamedFramebufferfv(fbo, GL_COLOR, i, zero);
        const float farDepth = 0.0f; // reverse-Z
        glClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &farDepth);

        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glViewport(0, 0, size.x, size.y);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_GREATER);
        glDepthMask(GL_TRUE);
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glFrontFace(GL_CCW);
        glDisable(GL_BLEND);
        glBindBufferBase(GL_UNIFORM_BUFFER, slots::kViewBlock, viewUbo);
        glBindVertexArray(emptyVao_.id());
        for (GeometryDrawer* drawer : drawers)
          drawer->drawGBuffer(viewUbo);
        glBindVertexArray(0);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
      });
}

ShadowPass::ShadowPass(int resolution, bool polygonOffsetClamp)
    : resolution_(resolution), offsetClamp_(polygonOffsetClamp), emptyVao_("shadow.emptyVao") {
  for (int i = 0; i < kCascadeCount; ++i)
    fbos_[static_cast<std::size_t>(i)] = gl::Framebuffer("shadow.cascade" + std::to_string(i));
}

ShadowData ShadowPass::add(rg::RenderGraph& graph, const std::array<Cascade, kCascadeCount>& cascades,
                           const GeometryBufferHandles& geometry, int count) {
  struct Data {
    rg::TextureHandle map;
  };
  const std::vector<GeometryDrawer*> drawers = drawersOf(geometry);
  rg::TextureHandle map =
      graph.createTexture("shadow.cascades", {GL_TEXTURE_2D_ARRAY, GL_DEPTH_COMPONENT32F, resolution_,
                                              resolution_, kCascadeCount, 1});
  static const char* kNames[kCascadeCount] = {"Shadow.cascade0", "Shadow.cascade1", "Shadow.cascade2",
                                              "Shadow.cascade3"};
  for (int c = 0; c < std::clamp(count, 1, kCascadeCount); ++c) {
    const glm::mat4 lightViewProj = cascades[static_cast<std::size_t>(c)].viewProj;
    const Data& d = graph.addPass<Data>(
        kNames[c],
        [&](rg::PassBuilder& b, Data& data) {
          data.map = b.write(map, rg::Usage::DepthAttachment);
          declareDrawerBuffers(b, geometry);
        },
        [this, c, lightViewProj, drawers](const Data& data, rg::PassResources& res) {
          const GLuint fbo = fbos_[static_cast<std::size_t>(c)].id();
          // The map is only ever sampled with depth comparison; say so on the texture too, so a unit
          // without the comparison sampler object is still well defined.
          glTextureParameteri(res.texture(data.map), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
          glTextureParameteri(res.texture(data.map), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
          glNamedFramebufferTextureLayer(fbo, GL_DEPTH_ATTACHMENT, res.texture(data.map), 0, c);
          glNamedFramebufferDrawBuffer(fbo, GL_NONE);
          glNamedFramebufferReadBuffer(fbo, GL_NONE);
          const float one = 1.0f; // shadow depth is conventional: near 0, far 1
          glClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &one);
          glBindFramebuffer(GL_FRAMEBUFFER, fbo);
          glViewport(0, 0, resolution_, resolution_);
          glEnable(GL_DEPTH_TEST);
          glDepthFunc(GL_LESS);
          glDepthMask(GL_TRUE);
          glEnable(GL_CULL_FACE);
          glCullFace(GL_BACK);
          glFrontFace(GL_CCW);
          glDisable(GL_BLEND);
          // Casters between the light and the cascade's near plane are clamped, not clipped.
          glEnable(GL_DEPTH_CLAMP);
          glEnable(GL_POLYGON_OFFSET_FILL);
          if (offsetClamp_)
            glPolygonOffsetClamp(2.0f, 2.0f, 0.002f);
          else
            glPolygonOffset(2.0f, 2.0f);
          glBindVertexArray(emptyVao_.id());
          for (GeometryDrawer* drawer : drawers)
            drawer->drawShadow(lightViewProj, c);
          glBindVertexArray(0);
          glDisable(GL_POLYGON_OFFSET_FILL);
          glDisable(GL_DEPTH_CLAMP);
          glBindFramebuffer(GL_FRAMEBUFFER, 0);
        });
    map = d.map;
  }
  return ShadowData{map};
}

} // namespace terranaut::passes
