// Clip sampling and pose evaluation: local TRS per node -> global node matrices -> skin matrices.
// Plain functions over plain data (no GL); the GPU skinning pass consumes the skin matrices as a
// std430 mat4 array.
#pragma once
#include <vector>

#include "astronaut/model.h"

namespace terranaut::astronaut {

// Local transform of every node. Nodes that use a glTF matrix keep it (they are never animated).
struct Pose {
  std::vector<Trs> local;
};

enum class Wrap { Loop, Clamp };

Pose restPose(const Model& model);

// Writes the clip's channels at time t into `pose` (which must hold model.nodes.size() entries);
// nodes the clip does not animate keep whatever `pose` had. Loop wraps t into [0, duration);
// Clamp holds the first/last key outside the key range.
void sampleClip(const Model& model, const Clip& clip, float t, Wrap wrap, Pose& pose);
Pose sampleClip(const Model& model, const Clip& clip, float t, Wrap wrap);

// One channel at time t (times already wrapped); out receives 3 or 4 floats (x y z w for rotations).
void sampleChannel(const Channel& channel, float t, float* out);

// Global (model-space) matrix of every node, parents applied before children.
void evaluateGlobals(const Model& model, const Pose& pose, std::vector<glm::mat4>& globals);

// Skin matrices in model space:  skin.rootTransform * global(joint) * inverseBind(joint).
// Convention: as the glTF spec requires, the transform of the node that carries the skinned mesh
// is ignored, so skinned vertices are drawn with the model's (not the mesh node's) transform.
void skinMatrices(const Model& model, int skin, const std::vector<glm::mat4>& globals,
                  std::vector<glm::mat4>& out);

// Crossfade: t = 0 gives a, t = 1 gives b; translation/scale lerp, rotation shortest-path slerp.
void blendPoses(const Pose& a, const Pose& b, float t, Pose& out);

// Shortest-path normalised slerp used by sampling and blending (exposed for tests).
glm::quat slerpShortest(const glm::quat& a, const glm::quat& b, float t);

} // namespace terranaut::astronaut
