// Micro-benchmarks of the engine: one time step of a dense clump (force loop,
// integration, neighbour checks) and a neighbour-list build.
// Run: build/release/dustsim_bench  (counters: grain_steps_per_second).
#include <benchmark/benchmark.h>

#include <random>

#include "engine/simulation.hpp"

namespace dustsim {
namespace {

// Grains on a jittered cubic lattice at the equilibrium spacing 2R - delta_equ
// (up to six contacts each, a bound solid that stays put), with random
// velocities of ~0.1 m/s, in the reference 5e-4 m box.
Particles lattice_clump(int n) {
  const Material m = silica();
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particles p;
  int side = 1;
  while (side * side * side < n) ++side;
  const double a = 2.0 * m.grain_radius - derive(m).equilibrium_overlap, c = 2.5e-4;
  for (int k = 0; k < n; ++k) {
    const Vec3 pos{c + a * (k % side), c + a * ((k / side) % side), c + a * (k / (side * side))};
    p.add(pos + 1e-3 * m.grain_radius * Vec3{u(rng), u(rng), u(rng)}, 0.1 * Vec3{u(rng), u(rng), u(rng)}, m.grain_radius,
          m.density);
  }
  return p;
}

void BM_Step(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ModelSettings s;
  Simulation sim(lattice_clump(n), Box{5e-4}, ContactModel(silica(), s), {s.time_step, 0.2e-6});
  for (auto _ : state) sim.step();
  state.counters["grain_steps_per_second"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["contacts_per_grain"] = 2.0 * static_cast<double>(sim.contact_count()) / n;
}
BENCHMARK(BM_Step)->Arg(1000)->Arg(8000)->Arg(64000)->Unit(benchmark::kMicrosecond);

void BM_NeighborBuild(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Particles p = lattice_clump(n);
  VerletList list(0.2e-6);
  for (auto _ : state) {
    list.build(p, Box{5e-4});
    benchmark::DoNotOptimize(list.pair_count());
  }
  state.counters["grains_per_second"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_NeighborBuild)->Arg(8000)->Arg(64000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dustsim

BENCHMARK_MAIN();
