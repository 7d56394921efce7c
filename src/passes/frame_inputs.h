// The narrow facade between the game and the renderer (STYLE.md "A narrow facade"): the game fills a
// FrameInputs each frame; geometry modules (planet, astronaut) plug in through GeometryDrawer.
//
// Conventions every pass shares:
// - Depth is reverse-Z: glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE), clear depth 0, GL_GREATER,
//   projection from reverseZPerspective() below (infinite far plane). Depth texture GL_DEPTH_COMPONENT32F.
// - World space: planet centred on the origin, local up = normalize(p). No fixed world up anywhere.
// - G-buffer (all GL_TEXTURE_2D, render size): albedo GL_RGBA8 (rgb = base colour, a = 1 where
//   geometry), normal GL_RG16F (octahedral-encoded world normal, glsl/lib/octahedral.glsl),
//   material GL_RG8 (r = roughness, g = metalness), motion GL_RG16F (current - previous NDC xy * 0.5,
//   i.e. in UV units), depth GL_DEPTH_COMPONENT32F.
// - The view block (ViewUniforms, std140, binding 0) is bound by the renderer before every pass.
#pragma once

#include "gl/gl.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace terranaut::render_graph {
class RenderGraph;
}

namespace terranaut::passes {

struct DrawerBufferHandles; // render_data.h
struct DrawViews;           // draw_views.h

// GL buffers a drawer pulls from; imported into each frame's graph so passes can declare them (0 = none).
struct GeometryBuffers {
  GLuint vertices = 0;
  std::size_t vertexBytes = 0;
  GLuint indirect = 0;
  std::size_t indirectBytes = 0;
};

enum class DebugView { Final, Albedo, Normal, Depth, Shadow, Cascades, Sky, Lit, Ao, Motion };

struct CameraInputs {
  glm::vec3 position{0.0f, 0.0f, 30.0f};
  glm::vec3 forward{0.0f, 0.0f, -1.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f}; // camera up (the local radial up projected, from the orbit camera)
  float fovY = glm::radians(60.0f);
  float nearPlane = 0.1f;
};

// How the gizmo reads per kind (colours in src/passes/gizmo_pass.cpp, README "Brushes"). The renderer
// does not know the game's brush types: the game maps its BrushKind onto these.
enum class BrushLook { Sculpt, Smooth, Flatten, Stamp };
enum class BrushShape { Sphere = 0, Cube = 1, Cylinder = 2 }; // = uShape in glsl/gizmo/brush.comp.glsl

struct BrushInputs {
  bool visible = false;
  glm::vec3 center{0.0f};
  float radius = 3.0f;
  bool carve = false; // sculpt: red when carving, green when adding; stamp: pink / violet
  BrushLook look = BrushLook::Sculpt;
  // Stamp: the shape drawn instead of the sphere, half size shapeHalf, axes up (the radial up) and
  // forward (a hint, made perpendicular to up), as planet::stamp builds them.
  BrushShape shape = BrushShape::Sphere;
  float shapeHalf = 0.0f;
  glm::vec3 shapeUp{0.0f, 1.0f, 0.0f};
  glm::vec3 shapeForward{0.0f, 0.0f, -1.0f};
  // Flatten: the plane (point, unit normal into air) drawn as a disc where it cuts the sphere.
  bool plane = false;
  glm::vec3 planePoint{0.0f};
  glm::vec3 planeNormal{0.0f, 1.0f, 0.0f};
};

struct FrameInputs {
  CameraInputs camera;
  glm::vec3 towardSun{0.0f, 1.0f, 0.0f}; // unit vector toward the sun (light travels along -towardSun)
  bool sunMovedPastGate = false;         // IBL re-bake requested this frame (0.02 rad gate)
  BrushInputs brush;
  bool autoExposure = true;
  float fixedExposure = 1.5f;
  bool clouds = true;
  bool taa = true;
  DebugView view = DebugView::Final;
  float time = 0.0f;       // simulation seconds (fixed-step), for animated effects
  std::uint64_t frame = 0; // frame index (TAA jitter, noise)
  float planetRadius = 20.0f;
  // Added by the lighting passes:
  float dt = 1.0f / 60.0f; // fixed simulation step, for exposure adaptation (no wall clock)
  glm::vec3 sunColor{1.0f, 0.96f, 0.9f};
  float sunIntensity = 3.0f; // sun illuminance scale (HDR units)
  bool disableHorizonFade =
      false; // flat-world default fades a sun below world y=0; Terranaut sets true (spec §8)
  glm::vec3 bakePosition{0.0f}; // where the sky IBL is baked from (the player) when the gate opens
};

// std140 mirror of glsl/lib/view_uniforms.glsl (binding 0).
struct alignas(16) ViewUniforms {
  glm::mat4 view;
  glm::mat4 proj;         // jittered when TAA is on
  glm::mat4 viewProj;     // jittered
  glm::mat4 invViewProj;  // jittered
  glm::mat4 prevViewProj; // previous frame's unjittered viewProj (motion vectors)
  glm::mat4 unjitteredViewProj;
  glm::vec4 cameraPos; // xyz, w = planet radius
  glm::vec4 towardSun; // xyz unit, w = sun intensity
  glm::vec4 sunColor;  // rgb, w = unused
  glm::vec4 viewport;  // width, height, 1/width, 1/height
  glm::vec4 jitter;    // xy = current jitter in NDC, zw = previous
  glm::vec4 timeFrame; // x = time s, y = frame index, z = near plane, w = disableHorizonFade (1/0)
};
static_assert(sizeof(ViewUniforms) == 6 * 64 + 6 * 16, "ViewUniforms must match the std140 block");

// Reverse-Z, infinite far plane, [0,1] depth: near -> 1, infinity -> 0.
inline glm::mat4 reverseZPerspective(float fovY, float aspect, float zNear) {
  const float f = 1.0f / std::tan(fovY * 0.5f);
  glm::mat4 m(0.0f);
  m[0][0] = f / aspect;
  m[1][1] = f;
  m[2][3] = -1.0f;
  m[3][2] = zNear;
  return m;
}

// Geometry that draws itself into the G-buffer and the shadow cascades. The renderer's passes
// declare the buffers a drawer needs (declaredBuffers) and call it with the pipeline state set:
// G-buffer FBO bound (4 colour targets + depth, reverse-Z), or a cascade layer's depth FBO with
// the cascade's viewProj in `lightViewProj` (depth-only, no colour).
class GeometryDrawer {
public:
  virtual ~GeometryDrawer() = default;
  virtual const char* name() const = 0;
  virtual void drawGBuffer(GLuint viewUbo) = 0;
  virtual void drawShadow(const glm::mat4& lightViewProj, int cascade) = 0;
  virtual std::uint64_t triangleCount() const { return 0; }
  // The buffers it pulls from, asked every frame (they may grow).
  virtual GeometryBuffers buffers() const { return {}; }
  // GPU work that updates those buffers before the frame's draws (the planet's march, the astronaut's
  // skinning): adds passes that write `handles` and stores the written versions back.
  virtual void addGpuUpdate(render_graph::RenderGraph& /*graph*/, DrawerBufferHandles& /*handles*/) {}
  // Per-view culling after the update (the planet's chunks): adds passes that write per-view draw
  // commands into `handles.culled`, which the G-buffer and shadow passes then declare; the drawer
  // draws from them in this frame's drawGBuffer/drawShadow. Drawing must look the same either way.
  virtual void addCullPass(render_graph::RenderGraph& /*graph*/, DrawerBufferHandles& /*handles*/,
                           const DrawViews& /*views*/) {}
};

} // namespace terranaut::passes
