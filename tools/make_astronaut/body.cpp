// make_astronaut: skeleton table and the body (helmet, visor, suit, backpack, arms, gloves, legs,
// boots) as procedural shapes with smooth distance-based skin weights.
#include <algorithm>
#include <cmath>

#include "rig.h"

namespace terranaut::make_astronaut {
namespace {

using astronaut::makeBox;
using astronaut::makeCapsule;
using astronaut::makeEllipsoid;

float segmentDistance(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
  const glm::vec3 ab = b - a;
  const float t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
  return glm::length(p - (a + t * ab));
}

// Inverse-distance weights (power 4) over the candidate bones: 50/50 where two bone segments are
// equally near (at a joint), falling off smoothly within about a limb radius.
void weigh(BodyPart& part, std::initializer_list<int> candidates) {
  for (const glm::vec3& p : part.mesh.positions) {
    std::vector<std::pair<float, int>> w;
    float total = 0.0f;
    for (int j : candidates) {
      const float d = segmentDistance(p, joints()[std::size_t(j)].position, boneTip(j)) + 0.01f;
      const float x = 1.0f / (d * d * d * d);
      w.emplace_back(x, j);
      total += x;
    }
    for (auto& e : w)
      e.first /= total;
    std::sort(w.begin(), w.end(), [](auto& a, auto& b) {
      return a.first > b.first || (a.first == b.first && a.second < b.second);
    });
    w.resize(std::min<std::size_t>(w.size(), 4));
    while (w.size() > 1 && w.back().first < 0.02f)
      w.pop_back(); // drop negligible influences
    float kept = 0.0f;
    for (auto& e : w)
      kept += e.first;
    // Quantise to 1/1024 so the float sum is exactly 1 (the validator checks normalisation).
    int q[4] = {0, 0, 0, 0}, used = 0;
    for (std::size_t i = 1; i < w.size(); ++i)
      used += q[i] = int(std::lround(w[i].first / kept * 1024.0f));
    q[0] = 1024 - used;
    glm::uvec4 ji(0u);
    glm::vec4 wi(0.0f);
    int slot = 0;
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (q[i] <= 0)
        continue;
      ji[slot] = unsigned(w[i].second);
      wi[slot] = float(q[i]) / 1024.0f;
      ++slot;
    }
    part.joints.push_back(ji);
    part.weights.push_back(wi);
  }
}

BodyPart part(astronaut::ShapeMesh mesh, int material, std::initializer_list<int> candidates) {
  BodyPart p;
  p.mesh = std::move(mesh);
  p.material = material;
  weigh(p, candidates);
  return p;
}

} // namespace

const std::array<JointDef, kJointCount>& joints() {
  static const std::array<JointDef, kJointCount> table = {{
      {"hips", -1, {0.0f, 0.95f, 0.0f}},
      {"spine", kHips, {0.0f, 1.08f, 0.0f}},
      {"chest", kSpine, {0.0f, 1.25f, 0.0f}},
      {"neck", kChest, {0.0f, 1.44f, 0.0f}},
      {"head", kNeck, {0.0f, 1.54f, 0.0f}},
      {"shoulder_L", kChest, {0.08f, 1.40f, 0.0f}},
      {"upperArm_L", kShoulderL, {0.22f, 1.39f, 0.0f}},
      {"lowerArm_L", kUpperArmL, {0.26f, 1.12f, 0.0f}},
      {"hand_L", kLowerArmL, {0.29f, 0.88f, 0.0f}},
      {"shoulder_R", kChest, {-0.08f, 1.40f, 0.0f}},
      {"upperArm_R", kShoulderR, {-0.22f, 1.39f, 0.0f}},
      {"lowerArm_R", kUpperArmR, {-0.26f, 1.12f, 0.0f}},
      {"hand_R", kLowerArmR, {-0.29f, 0.88f, 0.0f}},
      {"upperLeg_L", kHips, {0.10f, 0.90f, 0.0f}},
      {"lowerLeg_L", kUpperLegL, {0.10f, 0.50f, 0.0f}},
      {"foot_L", kLowerLegL, {0.10f, 0.11f, 0.0f}},
      {"upperLeg_R", kHips, {-0.10f, 0.90f, 0.0f}},
      {"lowerLeg_R", kUpperLegR, {-0.10f, 0.50f, 0.0f}},
      {"foot_R", kLowerLegR, {-0.10f, 0.11f, 0.0f}},
  }};
  return table;
}

glm::vec3 boneTip(int j) {
  const glm::vec3 p = joints()[std::size_t(j)].position;
  switch (j) {
  case kHips:
    return joints()[kSpine].position;
  case kSpine:
    return joints()[kChest].position;
  case kChest:
    return joints()[kNeck].position;
  case kNeck:
    return joints()[kHead].position;
  case kHead:
    return p + glm::vec3(0, 0.2f, 0);
  case kHandL:
  case kHandR:
    return p + glm::vec3(std::copysign(0.01f, p.x), -0.1f, 0);
  case kFootL:
  case kFootR:
    return p + glm::vec3(0, -0.06f, 0.12f);
  default:
    break;
  }
  for (int c = 0; c < kJointCount; ++c)
    if (joints()[std::size_t(c)].parent == j)
      return joints()[std::size_t(c)].position;
  return p;
}

std::vector<BodyPart> buildBody() {
  std::vector<BodyPart> parts;
  // Head: a round white helmet, the gold visor bulging out of its front, a dark neck ring.
  parts.push_back(part(makeEllipsoid({0, 1.62f, 0}, glm::vec3(0.18f), 20, 14), kSuit, {kHead}));
  parts.push_back(part(makeEllipsoid({0, 1.63f, 0.055f}, {0.155f, 0.125f, 0.15f}, 20, 12), kVisor, {kHead}));
  parts.push_back(
      part(makeEllipsoid({0, 1.455f, 0}, {0.12f, 0.04f, 0.11f}, 16, 6), kTrim, {kNeck, kChest, kHead}));
  // Torso, belt/pelvis, chest control box and backpack.
  parts.push_back(part(makeEllipsoid({0, 1.22f, 0}, {0.19f, 0.26f, 0.13f}, 20, 14), kSuit,
                       {kHips, kSpine, kChest, kShoulderL, kShoulderR}));
  parts.push_back(part(makeEllipsoid({0, 0.96f, 0}, {0.175f, 0.1f, 0.125f}, 18, 8), kSuit,
                       {kHips, kSpine, kUpperLegL, kUpperLegR}));
  parts.push_back(part(makeBox({0, 1.27f, 0.125f}, {0.07f, 0.05f, 0.025f}), kTrim, {kChest}));
  parts.push_back(part(makeBox({0, 1.24f, -0.19f}, {0.15f, 0.2f, 0.07f}), kGear, {kChest}));
  parts.push_back(
      part(makeCapsule({0.1f, 1.46f, -0.19f}, {-0.1f, 1.46f, -0.19f}, 0.04f, 10, 3), kGear, {kChest}));
  for (int side = 0; side < 2; ++side) {
    const int o = side == 0 ? 0 : kShoulderR - kShoulderL; // arm joint offset
    const int l = side == 0 ? 0 : kUpperLegR - kUpperLegL; // leg joint offset
    const float sx = side == 0 ? 1.0f : -1.0f;
    const auto& J = joints();
    parts.push_back(part(makeCapsule(J[std::size_t(kUpperArmL + o)].position,
                                     J[std::size_t(kLowerArmL + o)].position, 0.06f, 12, 3),
                         kSuit, {kShoulderL + o, kUpperArmL + o, kLowerArmL + o, kChest}));
    parts.push_back(part(makeCapsule(J[std::size_t(kLowerArmL + o)].position,
                                     J[std::size_t(kHandL + o)].position, 0.052f, 12, 3),
                         kSuit, {kUpperArmL + o, kLowerArmL + o, kHandL + o}));
    parts.push_back(part(makeEllipsoid({sx * 0.295f, 0.815f, 0.0f}, {0.05f, 0.075f, 0.055f}, 12, 8), kGear,
                         {kLowerArmL + o, kHandL + o}));
    parts.push_back(part(makeCapsule(J[std::size_t(kUpperLegL + l)].position,
                                     J[std::size_t(kLowerLegL + l)].position, 0.08f, 12, 3),
                         kSuit, {kHips, kUpperLegL + l, kLowerLegL + l}));
    parts.push_back(
        part(makeCapsule(J[std::size_t(kLowerLegL + l)].position, {sx * 0.10f, 0.19f, 0.0f}, 0.068f, 12, 3),
             kSuit, {kUpperLegL + l, kLowerLegL + l, kFootL + l}));
    parts.push_back(part(makeEllipsoid({sx * 0.10f, 0.08f, 0.035f}, {0.075f, 0.08f, 0.13f}, 14, 8), kGear,
                         {kLowerLegL + l, kFootL + l}));
  }
  return parts;
}

} // namespace terranaut::make_astronaut
