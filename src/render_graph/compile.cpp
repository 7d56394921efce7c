// RenderGraph::compile(): cull (reference counting), order (Kahn, declaration order on ties), resource
// lifetimes and pooled memory, and the glMemoryBarrier bits each surviving pass needs.
#include "render_graph/barriers.h"
#include "render_graph/render_graph.h"

#include <array>
#include <bit>
#include <functional>
#include <queue>

namespace terranaut::render_graph {

void RenderGraph::compile() {
  if (compiled_) return;
  if (!errors_.empty()) {
    std::string message = "render graph: " + std::to_string(errors_.size()) + " error(s)";
    for (const std::string& e : errors_) message += "\n  " + e;
    throw RenderGraphError(message);
  }
  cull();
  order();
  assignLifetimesAndMemory();
  deriveBarriers();
  compiled_ = true;
}

// Frostbite/filament style: a version is referenced by the passes that need it (plus the outside
// world for imports); a pass by the versions it produces. Unreferenced producers die transitively.
void RenderGraph::cull() {
  for (VersionNode& v : versions_) v.refCount = resources_[v.resource].imported ? 1 : 0;
  for (PassNode& p : passes_) {
    p.culled = false;
    p.refCount = static_cast<int>(p.writes.size());
    for (std::uint32_t d : p.deps) ++versions_[d].refCount;
  }
  std::vector<std::uint32_t> stack;
  auto killPass = [&](PassNode& p) {
    p.culled = true;
    for (std::uint32_t d : p.deps)
      if (--versions_[d].refCount == 0) stack.push_back(d);
  };
  for (PassNode& p : passes_)
    if (p.refCount == 0 && !p.sideEffect) killPass(p);
  for (std::uint32_t v = 0; v < versions_.size(); ++v)
    if (versions_[v].refCount == 0) stack.push_back(v);
  while (!stack.empty()) {
    const std::uint32_t v = stack.back();
    stack.pop_back();
    const int producer = versions_[v].producer;
    if (producer < 0) continue;
    PassNode& p = passes_[static_cast<std::size_t>(producer)];
    if (p.culled || p.sideEffect) continue;
    if (--p.refCount == 0) killPass(p);
  }
}

// Edges: producer -> consumer for every dependency, and reader -> next writer (write-after-read),
// so an in-place overwrite never overtakes the passes still reading the old contents.
void RenderGraph::order() {
  const std::size_t n = passes_.size();
  std::vector<int> indegree(n, 0);
  std::vector<std::vector<int>> out(n);
  auto edge = [&](int from, int to) {
    out[static_cast<std::size_t>(from)].push_back(to);
    ++indegree[static_cast<std::size_t>(to)];
  };
  for (std::size_t i = 0; i < n; ++i) {
    const int pi = static_cast<int>(i);
    for (std::uint32_t d : passes_[i].deps) {
      const VersionNode& v = versions_[d];
      if (v.producer == pi)
        throw RenderGraphError("render graph: cycle: pass '" + passes_[i].name + "' reads '" +
                               resources_[v.resource].name + "' version " + std::to_string(v.version) +
                               ", which it produces itself");
      if (v.producer >= 0) edge(v.producer, pi);
      if (v.nextWriter >= 0 && v.nextWriter != pi) edge(pi, v.nextWriter);
    }
  }
  std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
  for (std::size_t i = 0; i < n; ++i)
    if (indegree[i] == 0) ready.push(static_cast<int>(i));
  std::vector<int> sorted;
  sorted.reserve(n);
  while (!ready.empty()) {
    const int p = ready.top();
    ready.pop();
    sorted.push_back(p);
    for (int q : out[static_cast<std::size_t>(p)])
      if (--indegree[static_cast<std::size_t>(q)] == 0) ready.push(q);
  }
  if (sorted.size() != n) {
    std::string names;
    for (std::size_t i = 0; i < n; ++i)
      if (indegree[i] > 0) names += (names.empty() ? "'" : ", '") + passes_[i].name + "'";
    throw RenderGraphError("render graph: cycle among passes " + names);
  }
  order_.clear();
  for (int p : sorted)
    if (!passes_[static_cast<std::size_t>(p)].culled) order_.push_back(p);
}

void RenderGraph::assignLifetimesAndMemory() {
  for (ResourceNode& r : resources_) {
    r.first = r.last = -1;
    r.aliasOf = -1;
    if (!r.imported) {
      r.physicalId = 0;
      r.poolSlot = -1;
    }
  }
  for (std::size_t pos = 0; pos < order_.size(); ++pos) {
    for (const Access& a : passes_[static_cast<std::size_t>(order_[pos])].accesses) {
      ResourceNode& r = resources_[versions_[a.version].resource];
      if (r.first < 0) r.first = static_cast<int>(pos);
      r.last = static_cast<int>(pos);
    }
  }
  ResourcePool& pool = runtime_.pool();
  pool.beginFrame();
  for (std::size_t pos = 0; pos < order_.size(); ++pos) {
    const int ipos = static_cast<int>(pos);
    for (std::size_t ri = 0; ri < resources_.size(); ++ri) {
      ResourceNode& r = resources_[ri];
      if (r.imported || r.first != ipos) continue;
      r.poolSlot = r.kind == ResourceKind::Texture ? pool.acquireTexture(r.texture, r.name)
                                                   : pool.acquireBuffer(r.buffer, r.name);
      r.aliasOf = pool.lastHolder(r.poolSlot);
      pool.setLastHolder(r.poolSlot, static_cast<int>(ri));
      r.physicalId = pool.id(r.poolSlot);
    }
    for (ResourceNode& r : resources_)
      if (!r.imported && r.last == ipos) pool.release(r.poolSlot);
  }
  pool.collect();
}

// Simulates the frame in order. Per resource: position of the last shader store (incoherent write)
// and of the last access; per barrier bit: the position it was last issued at. A bit is needed when
// the table (barriers.cpp) asks for it and it was not issued after the hazard. glMemoryBarrier is
// global, so one issue covers every resource, and each pass gets the union of what it still needs.
void RenderGraph::deriveBarriers() {
  constexpr int kNever = -2;   // no access this frame (earlier frames' work is finished)
  constexpr int kPending = -1; // written before the frame without a barrier (ImportOptions)
  struct State {
    int storePos = kNever;
    int accessPos = kNever;
  };
  std::vector<State> state(resources_.size());
  std::vector<char> started(resources_.size(), 0);
  std::array<int, 32> lastIssued;
  lastIssued.fill(-1);

  auto uncovered = [&](GLbitfield bits, int hazardPos) {
    GLbitfield need = 0;
    while (bits) {
      const int b = std::countr_zero(bits);
      bits &= bits - 1;
      if (lastIssued[static_cast<std::size_t>(b)] <= hazardPos) need |= GLbitfield(1u << b);
    }
    return need;
  };

  for (PassNode& p : passes_) p.barriers = 0;
  for (std::size_t pos = 0; pos < order_.size(); ++pos) {
    PassNode& p = passes_[static_cast<std::size_t>(order_[pos])];
    GLbitfield bits = 0;
    for (const Access& a : p.accesses) {
      const std::uint32_t ri = versions_[a.version].resource;
      if (!started[ri]) {
        started[ri] = 1;
        const ResourceNode& r = resources_[ri];
        if (r.aliasOf >= 0) state[ri] = state[static_cast<std::size_t>(r.aliasOf)];
        if (r.imported && r.pendingShaderWrite) state[ri] = {kPending, kPending};
      }
      const State& s = state[ri];
      const bool texture = resources_[ri].kind == ResourceKind::Texture;
      if (s.storePos != kNever)
        bits |= uncovered(barrierBits(texture ? Usage::StorageWrite : Usage::SsboWrite, a.usage), s.storePos);
      if (isIncoherentWrite(a.usage) && s.accessPos != kNever)
        bits |= uncovered(texture ? GL_SHADER_IMAGE_ACCESS_BARRIER_BIT : GL_SHADER_STORAGE_BARRIER_BIT,
                          s.accessPos);
    }
    p.barriers = bits;
    for (GLbitfield b = bits; b; b &= b - 1) lastIssued[static_cast<std::size_t>(std::countr_zero(b))] = int(pos);
    for (const Access& a : p.accesses) {
      State& s = state[versions_[a.version].resource];
      s.accessPos = static_cast<int>(pos);
      if (isIncoherentWrite(a.usage)) s.storePos = static_cast<int>(pos);
    }
  }
}

} // namespace terranaut::render_graph
