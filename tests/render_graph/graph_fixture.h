// Shared set-up of the render-graph core tests (NullBackend, no GL): the runtime fixture, an empty
// pass payload with a no-op execute, the compile-error catcher and the barrier the backend saw.
#pragma once
#include "render_graph/null_backend.h"
#include "render_graph/render_graph.h"

#include <gtest/gtest.h>

#include <string>

namespace terranaut::render_graph::graph_testing {

struct Empty {};
inline constexpr auto noop = [](const auto&, PassResources&) {};

struct GraphFixture : ::testing::Test {
  NullBackend backend;
  GraphRuntime runtime{backend};

  // The bits the backend was asked to issue right before executing `pass` (after execute()).
  GLbitfield barrierEventBefore(const std::string& pass) const {
    GLbitfield bits = 0;
    for (std::size_t i = 0; i + 1 < backend.events.size(); ++i)
      if (backend.events[i].kind == NullBackend::Event::Kind::Barrier && backend.events[i + 1].name == pass)
        bits |= backend.events[i].bits;
    return bits;
  }
};

// compile()'s RenderGraphError message, or "" when the graph compiled.
inline std::string compileError(RenderGraph& g) {
  try {
    g.compile();
  } catch (const RenderGraphError& e) {
    return e.what();
  }
  return {};
}

} // namespace terranaut::render_graph::graph_testing
