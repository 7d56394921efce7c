// Blackboard: typed per-frame results (e.g. GBufferData{albedo, normal, depth}) that passes publish
// and later passes look up by type, so no pass needs to know which pass produced its inputs.
#pragma once
#include "render_graph/types.h"

#include <any>
#include <string>
#include <typeindex>
#include <typeinfo>
#include <unordered_map>
#include <utility>

namespace terranaut::render_graph {

class Blackboard {
public:
  // Adds (or replaces) the T entry; returns it for filling in.
  template <class T, class... Args> T& add(Args&&... args) {
    std::any& slot = entries_[std::type_index(typeid(T))];
    return slot.emplace<T>(std::forward<Args>(args)...);
  }
  template <class T> bool has() const { return entries_.count(std::type_index(typeid(T))) != 0; }
  template <class T> T* tryGet() {
    auto it = entries_.find(std::type_index(typeid(T)));
    return it == entries_.end() ? nullptr : std::any_cast<T>(&it->second);
  }
  template <class T> const T* tryGet() const {
    auto it = entries_.find(std::type_index(typeid(T)));
    return it == entries_.end() ? nullptr : std::any_cast<T>(&it->second);
  }
  template <class T> T& get() {
    if (T* t = tryGet<T>())
      return *t;
    throw RenderGraphError(std::string("Blackboard: no entry of type ") + typeid(T).name());
  }
  template <class T> const T& get() const {
    if (const T* t = tryGet<T>())
      return *t;
    throw RenderGraphError(std::string("Blackboard: no entry of type ") + typeid(T).name());
  }
  void clear() { entries_.clear(); }

private:
  std::unordered_map<std::type_index, std::any> entries_;
};

} // namespace terranaut::render_graph
