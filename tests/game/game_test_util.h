// Shared fixtures for the game tests: analytic density fields (sphere, boxes, balls) written into a
// real PlanetDensity, and InputState helpers that mimic one frame of held / pressed keys.
#pragma once

#include "game/planet_controller.h"
#include "planet/planet_density.h"
#include "platform/input_state.h"

#include <GLFW/glfw3.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

namespace terranaut::game::testutil {

using planet::PlanetDensity;

inline float sphereSdf(glm::vec3 p, float r = planet::kPlanetRadius) {
  return glm::length(p) - r;
}

// Oriented box: centre, orthonormal axes (a0, a1, a2) and half extents along them.
struct Box {
  glm::vec3 center;
  glm::vec3 a0, a1, a2;
  glm::vec3 half;
  float sdf(glm::vec3 p) const {
    glm::vec3 d = p - center;
    glm::vec3 q = glm::abs(glm::vec3(glm::dot(d, a0), glm::dot(d, a1), glm::dot(d, a2))) - half;
    return glm::length(glm::max(q, glm::vec3(0.0f))) + std::min(std::max(q.x, std::max(q.y, q.z)), 0.0f);
  }
};

// A box resting in the local frame at unit direction dir: a0 radial, a1 = northish tangent, a2 = east.
// Its radial extent is [radius0, radius1] measured along dir.
inline Box radialBox(glm::vec3 dir, glm::vec3 tangent, float radius0, float radius1, float halfAlong,
                     float halfSide) {
  glm::vec3 n = glm::normalize(dir);
  glm::vec3 t = transportTangent(tangent, n, glm::vec3(0, 1, 0));
  glm::vec3 e = glm::cross(t, n);
  return Box{n * (0.5f * (radius0 + radius1)), n, t, e,
             glm::vec3(0.5f * (radius1 - radius0), halfAlong, halfSide)};
}

// Samples f at every grid point, keeps the outer ring at the border density like generate() does.
inline void fillField(PlanetDensity& d, const std::function<float(glm::vec3)>& f) {
  int n = d.size();
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        bool border = x == 0 || y == 0 || z == 0 || x == n - 1 || y == n - 1 || z == n - 1;
        d.at(x, y, z) = border ? planet::kBorderDensity : f(d.worldOf({x, y, z}));
      }
  d.markAllDirty();
}

inline PlanetDensity sphereDensity(int n = 64) {
  PlanetDensity d(n);
  fillField(d, [](glm::vec3 p) { return sphereSdf(p); });
  return d;
}

// Builds one frame of input: held keys, plus a pressed edge for the keys in `pressed`.
struct Frame {
  platform::InputState state;
  Frame& hold(int key) {
    state.keysDown[key] = true;
    return *this;
  }
  Frame& press(int key) {
    state.keysDown[key] = true;
    state.keysPressed[key] = true;
    return *this;
  }
  Frame& mouse(glm::vec2 d) {
    state.mouseDelta = d;
    return *this;
  }
  Frame& wheel(float w) {
    state.wheel = w;
    return *this;
  }
  Frame& button(platform::MouseButton b) {
    state.buttonDown[static_cast<int>(b)] = true;
    return *this;
  }
  Frame& captured() {
    state.cursorCaptured = true;
    return *this;
  }
};

// Angle along the great circle through +Z and +Y (the walk plane x = 0), from +Z toward +Y.
inline float arcAngle(glm::vec3 p) {
  return std::atan2(p.y, p.z);
}

} // namespace terranaut::game::testutil
