// RenderGraph::dumpGraphviz(): passes as boxes, resource versions as ellipses (imports doubled),
// edges labelled with usages; culled passes and the resources only they touch are greyed. The
// execution order leads as "// order N: pass" comment lines.
#include "render_graph/barriers.h"
#include "render_graph/render_graph.h"

#include <ostream>

namespace terranaut::render_graph {

namespace {
std::string escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\')
      out += '\\';
    out += c;
  }
  return out;
}
} // namespace

void RenderGraph::dumpGraphviz(std::ostream& out) const {
  out << "digraph RenderGraph {\n"
         "  rankdir=LR;\n"
         "  node [fontname=\"Helvetica\", fontsize=10];\n"
         "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  // The execution order as comments, for tools and tests that check the frame's pass order.
  for (std::size_t pos = 0; pos < order_.size(); ++pos)
    out << "  // order " << pos << ": " << passes_[static_cast<std::size_t>(order_[pos])].name << "\n";
  for (std::size_t i = 0; i < passes_.size(); ++i) {
    const PassNode& p = passes_[i];
    out << "  p" << i << " [shape=box, style=\"filled,rounded\", label=\"" << escape(p.name);
    if (p.sideEffect)
      out << "\\n(side effect)";
    if (!p.culled && p.barriers)
      out << "\\nbarrier: " << escape(barrierBitsToString(p.barriers));
    out << "\"";
    if (p.culled)
      out << ", fillcolor=\"#e0e0e0\", fontcolor=\"#9a9a9a\", color=\"#b0b0b0\"";
    else
      out << ", fillcolor=\"#ffd27f\"";
    out << "];\n";
  }
  // A version is grey when no surviving pass produces or consumes it.
  std::vector<char> live(versions_.size(), 0);
  for (const PassNode& p : passes_) {
    if (p.culled)
      continue;
    for (std::uint32_t w : p.writes)
      live[w] = 1;
    for (std::uint32_t d : p.deps)
      live[d] = 1;
  }
  for (std::size_t v = 0; v < versions_.size(); ++v) {
    const VersionNode& vn = versions_[v];
    const ResourceNode& r = resources_[vn.resource];
    // Unwritten, unread versions (e.g. a transient's v0) are noise.
    bool referenced = vn.producer >= 0 || r.imported;
    for (const PassNode& p : passes_)
      for (std::uint32_t d : p.deps)
        referenced |= d == v;
    if (!referenced)
      continue;
    out << "  r" << v << " [shape=" << (r.imported ? "doubleoctagon" : "ellipse")
        << ", style=filled, label=\"" << escape(r.name) << " v" << vn.version << "\\n";
    if (r.kind == ResourceKind::Texture)
      out << r.texture.width << "x" << r.texture.height
          << (r.texture.depth > 1 ? "x" + std::to_string(r.texture.depth) : "") << " fmt 0x" << std::hex
          << r.texture.format << std::dec;
    else
      out << r.buffer.size << " bytes";
    if (r.imported)
      out << "\\n(imported)";
    out << "\"";
    if (live[v] || (r.imported && vn.version == 0))
      out << ", fillcolor=\"" << (r.imported ? "#9fd4ff" : "#c8f0c8") << "\"";
    else
      out << ", fillcolor=\"#eeeeee\", fontcolor=\"#9a9a9a\", color=\"#b0b0b0\"";
    out << "];\n";
  }
  for (std::size_t i = 0; i < passes_.size(); ++i) {
    const PassNode& p = passes_[i];
    const char* grey = p.culled ? ", color=\"#b0b0b0\", fontcolor=\"#9a9a9a\"" : "";
    for (const Access& a : p.accesses) {
      if (isWrite(a.usage))
        out << "  p" << i << " -> r" << a.version << " [label=\"" << toString(a.usage) << "\"" << grey
            << "];\n";
      else
        out << "  r" << a.version << " -> p" << i << " [label=\"" << toString(a.usage) << "\"" << grey
            << "];\n";
    }
    // The previous version a write builds on (load ops): dashed, no usage of its own.
    for (std::uint32_t d : p.deps) {
      bool explicitRead = false;
      for (const Access& a : p.accesses)
        explicitRead |= (a.version == d && !isWrite(a.usage));
      if (!explicitRead)
        out << "  r" << d << " -> p" << i << " [style=dashed, label=\"overwrites\"" << grey << "];\n";
    }
  }
  out << "}\n";
}

} // namespace terranaut::render_graph
