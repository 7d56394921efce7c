// PassBindCheck: while RenderGraph::execute() runs one pass, fails it (RenderGraphError naming the pass,
// the resource and the GL call) when it binds or attaches the GL name of a graph resource of this
// frame that its setup did not declare. A pass's private objects (LUTs, parameter blocks it owns and
// never imports) are not graph resources and pass. Every bind entry point is checked, raw glBind*
// calls as well as gl::ScopedBindings (gl/bind_guard.h). On when GraphRuntime::bindGuard() is:
// $TERRANAUT_GRAPH_GUARD (README: render graph).
#pragma once
#include "gl/bind_guard.h"
#include "render_graph/render_graph.h"

#include <cstdint>
#include <vector>

namespace terranaut::render_graph {

class PassBindCheck final : public gl::BindGuard {
public:
  // `frame`: RenderGraph::graphNames(), sorted by key; the pass's declared names are derived here.
  PassBindCheck(const RenderGraph& graph, int pass, const std::vector<std::uint64_t>& frame);
  void check(gl::BoundKind kind, GLuint name, std::string_view call) override;

  static std::uint64_t key(gl::BoundKind kind, GLuint name) {
    return (static_cast<std::uint64_t>(kind) << 32) | name;
  }
  // Every GL name the graph's resources hold this frame (imports and pooled transients), sorted.
  static std::vector<std::uint64_t> frameNames(const RenderGraph& graph);

private:
  const RenderGraph& graph_;
  int pass_;
  const std::vector<std::uint64_t>& frame_;
  std::vector<std::uint64_t> declared_; // sorted
  gl::ScopedBindGuard scope_;           // last: installed once the sets are ready
};

} // namespace terranaut::render_graph
