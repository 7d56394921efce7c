// TestSphereDrawer: one non-indexed draw per sphere; the renderer has the pass state set already.
#include "passes/test_sphere_drawer.h"

#include <glm/gtc/type_ptr.hpp>

namespace terranaut::passes {

TestSphereDrawer::TestSphereDrawer(const gl::ShaderLoader& loader, std::vector<TestSphere> spheres)
    : gbuffer_(gl::Program::graphics(loader, "gbuffer/sphere.vert.glsl", "gbuffer/sphere.frag.glsl")),
      shadow_(gl::Program::graphics(loader, "gbuffer/sphere.vert.glsl", "gbuffer/depth_only.frag.glsl",
                                    {"SHADOW_PASS"})),
      spheres_(std::move(spheres)) {}

void TestSphereDrawer::drawGBuffer(GLuint /*viewUbo: bound at binding 0 by the pass*/) {
  gbuffer_.use();
  for (const TestSphere& s : spheres_) {
    glUniform4f(gbuffer_.uniform("uSphere"), s.center.x, s.center.y, s.center.z, s.radius);
    glUniform2i(gbuffer_.uniform("uSegments"), s.segments.x, s.segments.y);
    glUniform3f(gbuffer_.uniform("uAlbedo"), s.albedo.x, s.albedo.y, s.albedo.z);
    glUniform2f(gbuffer_.uniform("uMaterial"), s.roughness, s.metalness);
    glDrawArrays(GL_TRIANGLES, 0, s.segments.x * s.segments.y * 6);
  }
}

void TestSphereDrawer::drawShadow(const glm::mat4& lightViewProj, int /*cascade*/) {
  shadow_.use();
  glUniformMatrix4fv(shadow_.uniform("uLightViewProj"), 1, GL_FALSE, glm::value_ptr(lightViewProj));
  for (const TestSphere& s : spheres_) {
    glUniform4f(shadow_.uniform("uSphere"), s.center.x, s.center.y, s.center.z, s.radius);
    glUniform2i(shadow_.uniform("uSegments"), s.segments.x, s.segments.y);
    glDrawArrays(GL_TRIANGLES, 0, s.segments.x * s.segments.y * 6);
  }
}

std::uint64_t TestSphereDrawer::triangleCount() const {
  std::uint64_t n = 0;
  for (const TestSphere& s : spheres_)
    n += static_cast<std::uint64_t>(s.segments.x) * s.segments.y * 2;
  return n;
}

} // namespace terranaut::passes
