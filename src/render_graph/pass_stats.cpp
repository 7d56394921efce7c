// PassStatsTable and GpuTimerRing; summaries are computed on demand so recording stays O(1).
#include "render_graph/pass_stats.h"

#include <algorithm>
#include <cmath>

namespace terranaut::render_graph {

int PassStatsTable::indexOf(std::string_view name) {
  auto it = byName_.find(name);
  if (it != byName_.end())
    return it->second;
  int index = static_cast<int>(series_.size());
  byName_.emplace(std::string(name), index);
  names_.emplace_back(name);
  series_.emplace_back();
  return index;
}

void PassStatsTable::Series::push(double ms, std::size_t capacity) {
  last = ms;
  if (capacity == 0)
    return;
  if (ring.size() < capacity) {
    ring.push_back(static_cast<float>(ms));
    return;
  }
  ring[head] = static_cast<float>(ms);
  head = (head + 1) % ring.size();
}

TimingSummary PassStatsTable::Series::summarize() const {
  TimingSummary s;
  s.samples = ring.size();
  s.lastMs = last;
  if (ring.empty())
    return s;
  std::vector<float> sorted(ring);
  std::sort(sorted.begin(), sorted.end());
  std::size_t n = sorted.size();
  s.medianMs = n % 2 ? sorted[n / 2] : 0.5 * (double(sorted[n / 2 - 1]) + double(sorted[n / 2]));
  std::size_t rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(n)));
  s.p95Ms = sorted[std::clamp<std::size_t>(rank, 1, n) - 1];
  return s;
}

PassStats PassStatsTable::summary(std::string_view name) const {
  auto it = byName_.find(name);
  if (it == byName_.end())
    throw RenderGraphError("PassStatsTable: no statistics for '" + std::string(name) + "'");
  const Entry& e = series_[static_cast<std::size_t>(it->second)];
  return {e.cpu.summarize(), e.gpu.summarize()};
}

void PassStatsTable::clear() {
  byName_.clear();
  names_.clear();
  series_.clear();
}

GpuTimerRing::GpuTimerRing(Backend& backend, int frames)
    : backend_(backend), slots_(static_cast<std::size_t>(std::max(frames, 2))) {}

GpuTimerRing::~GpuTimerRing() {
  for (Slot& s : slots_)
    for (std::uint32_t q : s.queries)
      backend_.destroyQuery(q);
}

std::uint32_t GpuTimerRing::nextQuery(Slot& s) {
  if (s.used == s.queries.size())
    s.queries.push_back(backend_.createTimestampQuery());
  return s.queries[s.used++];
}

void GpuTimerRing::beginFrame(PassStatsTable& stats, int frameIndex) {
  current_ = (current_ + 1) % slots_.size();
  Slot& s = slots_[current_];
  bool haveFrame = !s.samples.empty();
  std::uint64_t first = 0;
  std::uint64_t last = 0;
  bool frameComplete = haveFrame;
  for (const Sample& smp : s.samples) {
    // The later timestamp first: if it landed, the earlier one has too.
    if (!backend_.queryAvailable(smp.q1) || !backend_.queryAvailable(smp.q0)) {
      ++dropped_;
      frameComplete = false;
      continue;
    }
    std::uint64_t t0 = backend_.queryResultNs(smp.q0);
    std::uint64_t t1 = backend_.queryResultNs(smp.q1);
    stats.recordGpu(smp.statsIndex, t1 >= t0 ? double(t1 - t0) * 1e-6 : 0.0);
    ++harvested_;
    if (&smp == &s.samples.front())
      first = t0;
    if (&smp == &s.samples.back())
      last = t1;
  }
  if (frameComplete && s.frameIndex >= 0 && last >= first)
    stats.recordGpu(s.frameIndex, double(last - first) * 1e-6);
  s.samples.clear();
  s.used = 0;
  s.frameIndex = frameIndex;
}

void GpuTimerRing::begin(int statsIndex) {
  Slot& s = slots_[current_];
  std::uint32_t q0 = nextQuery(s);
  backend_.writeTimestamp(q0);
  s.samples.push_back({statsIndex, q0, 0});
}

void GpuTimerRing::end() {
  Slot& s = slots_[current_];
  std::uint32_t q1 = nextQuery(s);
  backend_.writeTimestamp(q1);
  s.samples.back().q1 = q1;
}

} // namespace terranaut::render_graph
