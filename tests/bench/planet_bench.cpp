// Planet CPU benchmarks: generate (threads 1/2/all, and the per-sample reference), brush edits at radii 2/4/8
// cells, raycast and the CPU marcher, each at N = 64/128/256.
#include "planet/cpu_marcher.h"
#include "planet/planet_density.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

namespace terranaut::planet {
namespace {

constexpr std::uint64_t kSeed = 1;

// One generated planet per grid size, shared by the benchmarks that do not modify it.
const PlanetDensity& planet(int n) {
  static std::map<int, std::unique_ptr<PlanetDensity>> cache;
  auto& slot = cache[n];
  if (!slot) {
    slot = std::make_unique<PlanetDensity>(n);
    slot->generate(kSeed);
  }
  return *slot;
}

// Row-cached noise over std::jthread z-slabs (args: N, threads; 0 = every hardware thread).
void BM_PlanetGenerate(benchmark::State& state) {
  PlanetDensity d(static_cast<int>(state.range(0)));
  const int threads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    d.generate(kSeed, threads);
    benchmark::DoNotOptimize(d.data().data());
  }
  state.counters["samples"] = static_cast<double>(d.data().size());
}
BENCHMARK(BM_PlanetGenerate)
    ->ArgsProduct({{64, 128, 256}, {1, 2, 0}})
    ->ArgNames({"N", "threads"})
    ->Unit(benchmark::kMillisecond);

// The per-sample single-threaded evaluation generate() must reproduce bit for bit (the old generator).
void BM_PlanetGenerateReference(benchmark::State& state) {
  PlanetDensity d(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    d.generateReference(kSeed);
    benchmark::DoNotOptimize(d.data().data());
  }
}
BENCHMARK(BM_PlanetGenerateReference)->Arg(64)->Arg(256)->Unit(benchmark::kMillisecond);

// Alternating add / carve at the same spot on the surface, so the field stays put across iterations.
void BM_PlanetEdit(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  PlanetDensity d = planet(n);
  const float radius = static_cast<float>(state.range(1)) * d.cellSize();
  const glm::vec3 centre(0.3f, kPlanetRadius, 0.2f);
  float sign = 1.0f;
  for (auto _ : state) {
    benchmark::DoNotOptimize(d.edit(centre, radius, 0.5f * sign));
    sign = -sign;
  }
}
BENCHMARK(BM_PlanetEdit)
    ->ArgsProduct({{64, 128, 256}, {2, 4, 8}})
    ->ArgNames({"N", "radiusCells"})
    ->Unit(benchmark::kMicrosecond);

// Rays from a ring of viewpoints outside the volume toward the planet centre (camera aim / grounding).
void BM_PlanetRaycast(benchmark::State& state) {
  const PlanetDensity& d = planet(static_cast<int>(state.range(0)));
  int i = 0, hits = 0;
  for (auto _ : state) {
    const float a = 0.7f * static_cast<float>(i++ % 64);
    const glm::vec3 eye(45.0f * std::cos(a), 20.0f * std::sin(1.3f * a), 45.0f * std::sin(a));
    const auto hit = d.raycast(eye, -eye, 200.0f);
    hits += hit.has_value();
    benchmark::DoNotOptimize(hit);
  }
  state.counters["hitRate"] =
      benchmark::Counter(static_cast<double>(hits) / static_cast<double>(std::max(i, 1)));
}
BENCHMARK(BM_PlanetRaycast)->Arg(64)->Arg(128)->Arg(256)->Unit(benchmark::kMicrosecond);

void BM_PlanetCpuMarch(benchmark::State& state) {
  const PlanetDensity& d = planet(static_cast<int>(state.range(0)));
  std::vector<MeshVertex> soup;
  for (auto _ : state) {
    soup.clear();
    marchCubes(gridOf(d), soup);
    benchmark::DoNotOptimize(soup.data());
  }
  state.counters["triangles"] = static_cast<double>(soup.size() / 3);
}
BENCHMARK(BM_PlanetCpuMarch)->Arg(64)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);

} // namespace
} // namespace terranaut::planet
