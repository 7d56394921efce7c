// Small helpers on the plain-data Model (lookups, TRS composition).
#include "astronaut/model.h"

#include <glm/gtc/matrix_transform.hpp>

namespace terranaut::astronaut {

glm::mat4 trsToMatrix(const Trs& trs) {
  glm::mat4 m = glm::mat4_cast(trs.rotation);
  m[0] *= trs.scale.x;
  m[1] *= trs.scale.y;
  m[2] *= trs.scale.z;
  m[3] = glm::vec4(trs.translation, 1.0f);
  return m;
}

int Model::findNode(const std::string& name) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].name == name)
      return int(i);
  return -1;
}

int Model::findClip(const std::string& name) const {
  for (std::size_t i = 0; i < clips.size(); ++i)
    if (clips[i].name == name)
      return int(i);
  return -1;
}

} // namespace terranaut::astronaut
