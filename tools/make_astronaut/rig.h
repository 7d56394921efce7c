// make_astronaut internals: the humanoid skeleton (bind pose = pure translations, +Y up, facing
// +Z, the figure's left on +X) and the generated body and clips built on it.
#pragma once
#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "astronaut/shapes.h"

namespace terranaut::make_astronaut {

enum Joint : int {
  kHips,
  kSpine,
  kChest,
  kNeck,
  kHead,
  kShoulderL,
  kUpperArmL,
  kLowerArmL,
  kHandL,
  kShoulderR,
  kUpperArmR,
  kLowerArmR,
  kHandR,
  kUpperLegL,
  kLowerLegL,
  kFootL,
  kUpperLegR,
  kLowerLegR,
  kFootR,
  kJointCount
};

struct JointDef {
  const char* name;
  int parent;
  glm::vec3 position; // model-space bind position
};

const std::array<JointDef, kJointCount>& joints();

// Bone segment used for skin weighting: from the joint to its child (or a short tip for leaves).
glm::vec3 boneTip(int joint);

struct BodyPart {
  astronaut::ShapeMesh mesh;
  int material = 0;
  std::vector<glm::uvec4> joints; // per vertex
  std::vector<glm::vec4> weights; // per vertex, exact multiples of 1/1024 summing to exactly 1
};

enum MaterialId : int { kSuit, kVisor, kGear, kTrim, kMaterialCount };

std::vector<BodyPart> buildBody();

// One baked clip: per-key local rotations of every joint plus the hips translation.
struct BakedClip {
  std::string name;
  std::vector<float> times;
  std::vector<std::array<glm::quat, kJointCount>> rotations;
  std::vector<glm::vec3> hipsTranslation;
};

std::vector<BakedClip> buildClips();

} // namespace terranaut::make_astronaut
