// PassBindCheck: two sorted vectors of GL names and a binary search per bind (only while enabled).
#include "render_graph/bind_check.h"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace terranaut::render_graph {

bool bindGuardFromEnv() {
  const char* v = std::getenv("TERRANAUT_GRAPH_GUARD");
  return v && *v && std::string_view(v) != "0";
}

namespace {
gl::BoundKind boundKind(ResourceKind k) {
  return k == ResourceKind::Texture ? gl::BoundKind::Texture : gl::BoundKind::Buffer;
}
void sortUnique(std::vector<std::uint64_t>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}
} // namespace

std::vector<std::uint64_t> PassBindCheck::frameNames(const RenderGraph& graph) {
  std::vector<std::uint64_t> names;
  names.reserve(graph.resources_.size());
  for (const RenderGraph::ResourceNode& r : graph.resources_)
    if (r.physicalId)
      names.push_back(key(boundKind(r.kind), r.physicalId));
  sortUnique(names);
  return names;
}

PassBindCheck::PassBindCheck(const RenderGraph& graph, int pass, const std::vector<std::uint64_t>& frame)
    : graph_(graph), pass_(pass), frame_(frame), declared_([&] {
        std::vector<std::uint64_t> d;
        for (const RenderGraph::Access& a : graph.passes_[static_cast<std::size_t>(pass)].accesses) {
          const RenderGraph::ResourceNode& r = graph.resources_[graph.versions_[a.version].resource];
          d.push_back(key(boundKind(r.kind), r.physicalId));
        }
        sortUnique(d);
        return d;
      }()),
      scope_(*this) {}

void PassBindCheck::check(gl::BoundKind kind, GLuint name, std::string_view call) {
  const std::uint64_t k = key(kind, name);
  if (!std::binary_search(frame_.begin(), frame_.end(), k) ||
      std::binary_search(declared_.begin(), declared_.end(), k))
    return;
  std::string resource = "?";
  for (const RenderGraph::ResourceNode& r : graph_.resources_)
    if (r.physicalId == name && boundKind(r.kind) == kind) {
      resource = r.name;
      break;
    }
  throw RenderGraphError(graph_.passLabel(pass_) + " binds graph " +
                         (kind == gl::BoundKind::Texture ? "texture '" : "buffer '") + resource +
                         "' (GL name " + std::to_string(name) + ", " + std::string(call) +
                         ") without declaring it in setup");
}

} // namespace terranaut::render_graph
