// GroundDisc: a flat, static disc under a model in the model viewer, so the figure has a floor to
// stand on and cast its shadow onto. Reuses the test-sphere fragment shader (constant material).
#pragma once
#include "gl/program.h"
#include "passes/frame_inputs.h"

namespace terranaut::astronaut::gpu {

class GroundDisc final : public passes::GeometryDrawer {
public:
  GroundDisc(const gl::ShaderLoader& loader, glm::vec3 center, float radius,
             glm::vec3 albedo = glm::vec3(0.42f), int segments = 96);
  const char* name() const override { return "GroundDisc"; }
  void drawGBuffer(GLuint viewUbo) override;
  void drawShadow(const glm::mat4& lightViewProj, int cascade) override;
  std::uint64_t triangleCount() const override { return std::uint64_t(segments_); }

private:
  void setDisc(const gl::Program& p) const;
  gl::Program gbuffer_, shadow_;
  glm::vec3 center_, albedo_;
  float radius_;
  int segments_;
};

} // namespace terranaut::astronaut::gpu
