// Loader internals shared by the glTF import files (mesh and clip conversion); not a public API.
#pragma once
#include <vector>

#include "astronaut/gltf_accessor.h"
#include "astronaut/gltf_model.h"

namespace terranaut::astronaut::detail {

// Fills model.meshes and the vertex/index arrays. meshMaxJoint[m] is the largest joint index
// with non-zero weight used by mesh m (-1 when it has no skinned primitive).
void importMeshes(const AccessorContext& ctx, const LoadOptions& options, Model& model,
                  std::vector<int>& meshMaxJoint);
// Fills model.clips; requires model.nodes.
void importClips(const AccessorContext& ctx, Model& model);

} // namespace terranaut::astronaut::detail
