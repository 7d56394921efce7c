// GroundDisc: one attribute-less fan draw per pass.
#include "astronaut/gpu/ground_disc.h"

#include <glm/gtc/type_ptr.hpp>

namespace terranaut::astronaut::gpu {

GroundDisc::GroundDisc(const gl::ShaderLoader& loader, glm::vec3 center, float radius, glm::vec3 albedo,
                       int segments)
    : gbuffer_(gl::Program::graphics(loader, "astronaut/ground.vert.glsl", "gbuffer/sphere.frag.glsl")),
      shadow_(gl::Program::graphics(loader, "astronaut/ground.vert.glsl", "gbuffer/depth_only.frag.glsl",
                                    {"SHADOW_PASS"})),
      center_(center), albedo_(albedo), radius_(radius), segments_(segments) {}

void GroundDisc::setDisc(const gl::Program& p) const {
  glUniform4f(p.uniform("uDisc"), center_.x, center_.y, center_.z, radius_);
  glUniform1i(p.uniform("uSegments"), segments_);
}

void GroundDisc::drawGBuffer(GLuint /*viewUbo: bound by the pass*/) {
  gbuffer_.use();
  setDisc(gbuffer_);
  glUniform3fv(gbuffer_.uniform("uAlbedo"), 1, glm::value_ptr(albedo_));
  glUniform2f(gbuffer_.uniform("uMaterial"), 0.9f, 0.0f);
  glDrawArrays(GL_TRIANGLES, 0, segments_ * 3);
}

void GroundDisc::drawShadow(const glm::mat4& lightViewProj, int /*cascade*/) {
  shadow_.use();
  setDisc(shadow_);
  glUniformMatrix4fv(shadow_.uniform("uLightViewProj"), 1, GL_FALSE, glm::value_ptr(lightViewProj));
  glDrawArrays(GL_TRIANGLES, 0, segments_ * 3);
}

} // namespace terranaut::astronaut::gpu
