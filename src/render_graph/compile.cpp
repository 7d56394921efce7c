// RenderGraph::compile(): cull (reference counting), order (Kahn, declaration order on ties), resource
// lifetimes and pooled memory, and the glMemoryBarrier bits each surviving pass needs.
#include "render_graph/barriers.h"
#include "render_graph/render_graph.h"

#include <algorithm>
#include <array>
#include <bit>
#include <functional>
#include <queue>

namespace terranaut::render_graph {

namespace {
constexpr std::size_t kMaxTrackedMips = 16; // levels beyond share the last level's hazard state
} // namespace

void RenderGraph::compile() {
  if (compiled_)
    return;
  if (!errors_.empty()) {
    std::string message = "render graph: " + std::to_string(errors_.size()) + " error(s)";
    for (const std::string& e : errors_)
      message += "\n  " + e;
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
  for (VersionNode& v : versions_)
    v.refCount = resources_[v.resource].imported ? 1 : 0;
  for (PassNode& p : passes_) {
    p.culled = false;
    p.refCount = static_cast<int>(p.writes.size());
    for (std::uint32_t d : p.deps)
      ++versions_[d].refCount;
  }
  std::vector<std::uint32_t> stack;
  auto killPass = [&](PassNode& p) {
    p.culled = true;
    for (std::uint32_t d : p.deps)
      if (--versions_[d].refCount == 0)
        stack.push_back(d);
  };
  for (PassNode& p : passes_)
    if (p.refCount == 0 && !p.sideEffect)
      killPass(p);
  for (std::uint32_t v = 0; v < versions_.size(); ++v)
    if (versions_[v].refCount == 0)
      stack.push_back(v);
  while (!stack.empty()) {
    const std::uint32_t v = stack.back();
    stack.pop_back();
    const int producer = versions_[v].producer;
    if (producer < 0)
      continue;
    PassNode& p = passes_[static_cast<std::size_t>(producer)];
    if (p.culled || p.sideEffect)
      continue;
    if (--p.refCount == 0)
      killPass(p);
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
      if (v.producer >= 0)
        edge(v.producer, pi);
      if (v.nextWriter >= 0 && v.nextWriter != pi)
        edge(pi, v.nextWriter);
    }
  }
  std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
  for (std::size_t i = 0; i < n; ++i)
    if (indegree[i] == 0)
      ready.push(static_cast<int>(i));
  std::vector<int> sorted;
  sorted.reserve(n);
  while (!ready.empty()) {
    const int p = ready.top();
    ready.pop();
    sorted.push_back(p);
    for (int q : out[static_cast<std::size_t>(p)])
      if (--indegree[static_cast<std::size_t>(q)] == 0)
        ready.push(q);
  }
  if (sorted.size() != n) {
    std::string names;
    for (std::size_t i = 0; i < n; ++i)
      if (indegree[i] > 0)
        names += (names.empty() ? "'" : ", '") + passes_[i].name + "'";
    throw RenderGraphError("render graph: cycle among passes " + names);
  }
  order_.clear();
  for (int p : sorted)
    if (!passes_[static_cast<std::size_t>(p)].culled)
      order_.push_back(p);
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
      if (r.first < 0)
        r.first = static_cast<int>(pos);
      r.last = static_cast<int>(pos);
    }
  }
  ResourcePool& pool = runtime_.pool();
  pool.beginFrame();
  for (std::size_t pos = 0; pos < order_.size(); ++pos) {
    const int ipos = static_cast<int>(pos);
    for (std::size_t ri = 0; ri < resources_.size(); ++ri) {
      ResourceNode& r = resources_[ri];
      if (r.imported || r.first != ipos)
        continue;
      r.poolSlot = r.kind == ResourceKind::Texture ? pool.acquireTexture(r.texture, r.name)
                                                   : pool.acquireBuffer(r.buffer, r.name);
      r.aliasOf = pool.lastHolder(r.poolSlot);
      pool.setLastHolder(r.poolSlot, static_cast<int>(ri));
      r.physicalId = pool.id(r.poolSlot);
    }
    for (ResourceNode& r : resources_)
      if (!r.imported && r.last == ipos)
        pool.release(r.poolSlot);
  }
  pool.collect();
}

// Simulates the frame in order. Per resource and mip level: position of the last shader store
// (incoherent write) and of the last access; per barrier bit: the position it was last issued at. A
// bit is needed when the table (barriers.cpp) asks for it and it was not issued after the hazard.
// glMemoryBarrier is global, so one issue covers every resource, and each pass gets the union of what
// it still needs. Imported objects start from the hazards the runtime carried from earlier graphs
// (position kCarried, with the bits issued since), and leave theirs in carryOut_ for execute().
void RenderGraph::deriveBarriers() {
  constexpr int kNever = -2;   // no such access this frame or carried from an earlier one
  constexpr int kCarried = -1; // the access happened in an earlier executed graph
  struct State {
    int storePos = kNever;
    int accessPos = kNever;
    GLbitfield storeCovered = 0;  // bits issued after a carried store, before this graph
    GLbitfield accessCovered = 0; // same for a carried access
  };
  auto mipsOf = [](const ResourceNode& r) {
    return r.kind == ResourceKind::Texture
               ? std::clamp<std::size_t>(std::size_t(r.texture.levels), 1, kMaxTrackedMips)
               : std::size_t(1);
  };

  // One state per physical object: two imports of the same GL name share the first one's state.
  std::vector<std::size_t> canon(resources_.size());
  for (std::size_t ri = 0; ri < resources_.size(); ++ri) {
    canon[ri] = ri;
    if (!resources_[ri].imported)
      continue;
    for (std::size_t o = 0; o < ri; ++o)
      if (resources_[o].imported && resources_[o].kind == resources_[ri].kind &&
          resources_[o].physicalId == resources_[ri].physicalId) {
        canon[ri] = o;
        break;
      }
  }
  std::vector<std::vector<State>> state(resources_.size());
  std::vector<char> started(resources_.size(), 0);
  for (std::size_t ri = 0; ri < resources_.size(); ++ri) {
    const ResourceNode& r = resources_[ri];
    state[ri].resize(mipsOf(r));
    if (!r.imported || canon[ri] != ri)
      continue;
    started[ri] = 1;
    if (const std::vector<CarriedHazard>* c = runtime_.carried(r.kind, r.physicalId)) {
      for (std::size_t m = 0; m < state[ri].size() && m < c->size(); ++m) {
        const CarriedHazard& h = (*c)[m];
        State& st = state[ri][m];
        if (h.store)
          st.storePos = kCarried, st.storeCovered = h.storeCovered;
        if (h.access)
          st.accessPos = kCarried, st.accessCovered = h.accessCovered;
      }
    }
  }
  std::array<int, 32> lastIssued;
  lastIssued.fill(-1);
  auto uncovered = [&](GLbitfield bits, int hazardPos, GLbitfield covered) {
    GLbitfield need = 0;
    for (bits &= ~covered; bits; bits &= bits - 1) {
      const int b = std::countr_zero(bits);
      if (lastIssued[static_cast<std::size_t>(b)] <= hazardPos)
        need |= GLbitfield(1u << b);
    }
    return need;
  };
  auto mipRange = [&](std::size_t ri, Subresource mips) {
    const std::size_t n = state[ri].size();
    const std::size_t first = std::min<std::size_t>(mips.baseMip, n - 1);
    const std::size_t count =
        mips.mipCount == Subresource::kAll ? n : std::max<std::size_t>(mips.mipCount, 1);
    return std::pair{first, std::min(n, first + count)};
  };

  for (PassNode& p : passes_)
    p.barriers = 0;
  for (std::size_t pos = 0; pos < order_.size(); ++pos) {
    PassNode& p = passes_[static_cast<std::size_t>(order_[pos])];
    GLbitfield bits = 0;
    for (const Access& a : p.accesses) {
      const std::size_t ri = canon[versions_[a.version].resource];
      const ResourceNode& r = resources_[ri];
      if (!started[ri]) {
        started[ri] = 1;
        if (r.aliasOf >= 0)
          state[ri] = state[static_cast<std::size_t>(r.aliasOf)];
        state[ri].resize(mipsOf(r));
      }
      const bool texture = r.kind == ResourceKind::Texture;
      const auto [m0, m1] = mipRange(ri, a.mips);
      for (std::size_t m = m0; m < m1; ++m) {
        const State& s = state[ri][m];
        if (s.storePos != kNever)
          bits |= uncovered(barrierBits(texture ? Usage::StorageWrite : Usage::SsboWrite, a.usage, r.kind),
                            s.storePos, s.storeCovered);
        if (isIncoherentWrite(a.usage) && s.accessPos != kNever)
          bits |= uncovered(texture ? GL_SHADER_IMAGE_ACCESS_BARRIER_BIT : GL_SHADER_STORAGE_BARRIER_BIT,
                            s.accessPos, s.accessCovered);
      }
    }
    p.barriers = bits;
    for (GLbitfield b = bits; b; b &= b - 1)
      lastIssued[static_cast<std::size_t>(std::countr_zero(b))] = int(pos);
    for (const Access& a : p.accesses) {
      const std::size_t ri = canon[versions_[a.version].resource];
      const auto [m0, m1] = mipRange(ri, a.mips);
      for (std::size_t m = m0; m < m1; ++m) {
        State& s = state[ri][m];
        s.accessPos = static_cast<int>(pos);
        s.accessCovered = 0;
        if (isIncoherentWrite(a.usage)) {
          s.storePos = static_cast<int>(pos);
          s.storeCovered = 0;
        }
      }
    }
  }

  // What each imported object still has outstanding at the end of this graph.
  auto issuedAfter = [&](int pos) {
    GLbitfield bits = 0;
    for (std::size_t b = 0; b < lastIssued.size(); ++b)
      if (lastIssued[b] > pos)
        bits |= GLbitfield(1u << b);
    return bits;
  };
  carryOut_.clear();
  for (std::size_t ri = 0; ri < resources_.size(); ++ri) {
    const ResourceNode& r = resources_[ri];
    if (!r.imported || canon[ri] != ri)
      continue;
    std::vector<CarriedHazard> hazards(state[ri].size());
    bool any = false;
    for (std::size_t m = 0; m < hazards.size(); ++m) {
      const State& s = state[ri][m];
      CarriedHazard& h = hazards[m];
      h.store = s.storePos != kNever;
      h.access = s.accessPos != kNever;
      if (h.store)
        h.storeCovered = s.storeCovered | issuedAfter(s.storePos);
      if (h.access)
        h.accessCovered = s.accessCovered | issuedAfter(s.accessPos);
      any |= h.store || h.access;
    }
    if (any)
      carryOut_.push_back({r.kind, r.physicalId, std::move(hazards)});
  }
}

} // namespace terranaut::render_graph
