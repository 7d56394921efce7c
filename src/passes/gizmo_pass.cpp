// BrushGizmoPass: one compute dispatch over the HDR target (load, blend, store per covered pixel).
#include "passes/gizmo_pass.h"

#include "gl/bindings.h"
#include "passes/slots.h"

#include <algorithm>
#include <cmath>

namespace terranaut::passes {
namespace {

// Orthonormal right/up/forward columns for the stamp; a forward hint along up falls back to any
// perpendicular so a degenerate aim still draws the shape.
glm::mat3 shapeFrame(glm::vec3 up, glm::vec3 forward) {
  up = glm::length(up) > 1e-6f ? glm::normalize(up) : glm::vec3(0.0f, 1.0f, 0.0f);
  forward -= up * glm::dot(forward, up);
  if (!(glm::length(forward) > 1e-6f))
    forward = std::fabs(up.x) < 0.9f ? glm::cross(up, glm::vec3(1.0f, 0.0f, 0.0f))
                                     : glm::cross(up, glm::vec3(0.0f, 0.0f, 1.0f));
  forward = glm::normalize(forward);
  return glm::mat3(glm::cross(up, forward), up, forward); // right as planet::stampDistance builds it
}

} // namespace

PixelRect brushGizmoRect(const BrushInputs& brush, const glm::mat4& viewProj, glm::ivec2 size) {
  const PixelRect all{glm::ivec2(0), size};
  // The stamp's cube (corners at sqrt 3 x half) and cylinder (rim at sqrt 2 x half) may reach past the
  // sphere; the flatten disc lies inside it.
  const float r = std::max(brush.radius, 1.7321f * brush.shapeHalf);
  if (!(r > 0.0f) || !std::isfinite(r))
    return all;
  glm::vec2 lo(1e30f), hi(-1e30f);
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner =
        brush.center + r * glm::vec3(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f);
    const glm::vec4 clip = viewProj * glm::vec4(corner, 1.0f);
    if (!(clip.w > 1e-4f))
      return all; // straddles the camera plane: the projection of the box is unbounded
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    lo = glm::min(lo, ndc);
    hi = glm::max(hi, ndc);
  }
  const glm::vec2 s(size);
  const glm::vec2 pLo = glm::floor((lo * 0.5f + 0.5f) * s) - 1.0f,
                  pHi = glm::ceil((hi * 0.5f + 0.5f) * s) + 1.0f;
  PixelRect rect;
  rect.min = glm::ivec2(glm::clamp(pLo, glm::vec2(0.0f), s));
  rect.max = glm::max(glm::ivec2(glm::clamp(pHi, glm::vec2(0.0f), s)), rect.min);
  return rect;
}

glm::vec3 brushGizmoColor(const BrushInputs& brush) {
  switch (brush.look) {
  case BrushLook::Sculpt:
    return brush.carve ? glm::vec3(1.0f, 0.12f, 0.08f) : glm::vec3(0.15f, 1.0f, 0.2f);
  case BrushLook::Smooth:
    return glm::vec3(0.15f, 0.5f, 1.0f);
  case BrushLook::Flatten:
    return glm::vec3(1.0f, 0.65f, 0.05f);
  case BrushLook::Stamp:
    return brush.carve ? glm::vec3(1.0f, 0.2f, 0.65f) : glm::vec3(0.65f, 0.25f, 1.0f);
  }
  return glm::vec3(1.0f);
}

BrushGizmoPass::BrushGizmoPass(const gl::ShaderLoader& loader)
    : program_(gl::Program::compute(loader, "gizmo/brush.comp.glsl")) {}

BrushGizmoParams brushGizmoParams(const BrushInputs& brush, const glm::mat4& viewProj, glm::ivec2 size) {
  const bool shaped =
      brush.look == BrushLook::Stamp && brush.shape != BrushShape::Sphere && brush.shapeHalf > 0.0f;
  const glm::mat3 frame = shapeFrame(brush.shapeUp, brush.shapeForward);
  const bool plane =
      brush.look == BrushLook::Flatten && brush.plane && glm::length(brush.planeNormal) > 1e-6f;
  const glm::vec3 n = plane ? glm::normalize(brush.planeNormal) : glm::vec3(0.0f, 1.0f, 0.0f);
  const PixelRect rect = brushGizmoRect(brush, viewProj, size);
  BrushGizmoParams p;
  p.sphere = glm::vec4(brush.center, brush.radius);
  p.color = brushGizmoColor(brush);
  p.alpha = 0.3f;
  for (int c = 0; c < 3; ++c)
    p.shapeFrame[c] = glm::vec4(frame[c], 0.0f);
  p.shape = shaped ? static_cast<int>(brush.shape) : 0;
  p.shapeHalf = brush.shapeHalf;
  p.planeOn = plane ? 1 : 0;
  p.plane = glm::vec4(n, glm::dot(n, brush.planePoint));
  p.planeColor = kFlattenPlaneColor;
  p.origin = rect.min;
  p.rectMax = rect.max;
  return p;
}

rg::TextureHandle BrushGizmoPass::add(rg::RenderGraph& graph, rg::TextureHandle hdr, rg::TextureHandle depth,
                                      const BrushInputs& brush, const glm::mat4& viewProj) {
  struct Data {
    rg::TextureHandle depth, hdr;
  };
  const Data& d = graph.addPass<Data>(
      "BrushGizmo",
      [&](rg::PassBuilder& b, Data& data) {
        data.depth = b.read(depth, rg::Usage::Sampled);
        data.hdr = b.write(hdr, rg::Usage::StorageWrite); // load + store per pixel
      },
      [this, brush, viewProj](const Data& data, rg::PassResources& res) {
        const auto& desc = res.desc(data.hdr);
        const BrushGizmoParams p = brushGizmoParams(brush, viewProj, {desc.width, desc.height});
        const glm::ivec2 extent = p.rectMax - p.origin;
        if (extent.x <= 0 || extent.y <= 0)
          return; // off-screen
        program_.use();
        params_.update(p);
        gl::ScopedBindings bind;
        bind.texture(slots::kDepth, res.texture(data.depth));
        bind.image(slots::kOutImage, res.texture(data.hdr), GL_READ_WRITE, GL_RGBA16F);
        bind.uniformBuffer(slots::kGizmoBlock, params_.id());
        program_.dispatchCovering(extent.x, extent.y);
      });
  return d.hdr;
}

} // namespace terranaut::passes
