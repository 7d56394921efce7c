// Shared helpers for the sky/atmosphere/IBL GL tests: view-block setup for a camera on the planet,
// HDR read-back and a fixed tonemap to 8-bit images for goldens.
#pragma once

#include "app/image_io.h"
#include "gl/buffer.h"
#include "passes/frame_inputs.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <vector>

namespace terranaut::testing {

// Local tangent frame at a point on the planet (up = radial), azimuth reference from world X.
struct LocalFrame {
  glm::vec3 up, east, north;
};
inline LocalFrame localFrame(glm::vec3 p) {
  LocalFrame f;
  f.up = glm::normalize(p);
  glm::vec3 ref = std::abs(f.up.x) > 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  f.east = glm::normalize(ref - glm::dot(ref, f.up) * f.up);
  f.north = glm::cross(f.up, f.east);
  return f;
}
inline glm::vec3 toWorld(const LocalFrame& f, glm::vec3 local) {
  return f.east * local.x + f.up * local.y + f.north * local.z;
}

inline passes::ViewUniforms makeView(glm::vec3 pos, glm::vec3 forward, glm::vec3 up, glm::vec3 towardSun,
                                     int w, int h, float planetRadius, float fovY = glm::radians(70.0f)) {
  passes::ViewUniforms v{};
  v.view = glm::lookAt(pos, pos + forward, up);
  v.proj = passes::reverseZPerspective(fovY, float(w) / float(h), 0.1f);
  v.viewProj = v.proj * v.view;
  v.invViewProj = glm::inverse(v.viewProj);
  v.prevViewProj = v.viewProj;
  v.unjitteredViewProj = v.viewProj;
  v.cameraPos = glm::vec4(pos, planetRadius);
  v.towardSun = glm::vec4(glm::normalize(towardSun), 1.0f);
  v.sunColor = glm::vec4(1.0f);
  v.viewport = glm::vec4(float(w), float(h), 1.0f / float(w), 1.0f / float(h));
  v.timeFrame = glm::vec4(0.0f, 0.0f, 0.1f, 1.0f);
  return v;
}

inline std::vector<float> readRgba32f(GLuint tex, int w, int h, int level = 0) {
  std::vector<float> px(static_cast<size_t>(w) * h * 4);
  glGetTextureImage(tex, level, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(px.size() * sizeof(float)),
                    px.data());
  return px;
}

// exposure * x, Reinhard on luminance-free channels, sRGB; rows flipped to PNG order.
inline app::Image tonemapToImage(const std::vector<float>& px, int w, int h, float exposure) {
  app::Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float* s = &px[(static_cast<size_t>(h - 1 - y) * w + x) * 4];
      std::uint8_t* d = img.pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        float v = s[c] * exposure;
        v = v / (1.0f + v);
        v = v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
        d[c] = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
      }
      d[3] = 255;
    }
  return img;
}

} // namespace terranaut::testing
