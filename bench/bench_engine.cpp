// Micro-benchmarks of the engine's pieces, so regressions show:
//   BM_Step            one time step of a bound cubic solid (force kernel, integration, checks)
//   BM_CollisionStep   one time step of two grown porous clusters in contact (the reference set-up)
//   BM_CollisionStepJkrDt   the same under the jkr-dt law (per-contact history), at 1 and 2 threads
//   BM_ContactKernel   the block contact kernel alone over a collision's listed pairs
//   BM_NeighborBuild   a Verlet-list build; BM_SpatialOrder the Morton sort
//   BM_FindFragments, BM_LocalFillingFactors   the analysis of a collision state
// Run: build/release/dustsim_bench (counters: grain_steps_per_second, pairs_per_second, grains_per_second).
// Not a test: nothing here asserts; the side-by-side comparison with LAMMPS is bench/lammps/.
#include <benchmark/benchmark.h>

#include <map>
#include <utility>
#include <random>

#include "contact/derived_constants.hpp"
#include "contact/jkr_dt_model.hpp"
#include "analysis/filling_factor.hpp"
#include "analysis/fragments.hpp"
#include "engine/contact_kernel.hpp"
#include "engine/simulation.hpp"
#include "engine/spatial_order.hpp"
#include "generate/collision_setup.hpp"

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

// Two grown clusters of n grains (phi = 0.205) head-on at 5 m/s, advanced 4000
// steps (2e-7 s) so that they touch; grown once per n and kept.
const Particles& collision_state(int n) {
  static std::map<int, Particles> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  CollisionSpec spec;
  spec.grains = static_cast<std::size_t>(n);
  const CollisionSetup setup = set_up_collision(silica(), spec);
  const ModelSettings s;
  Simulation sim(setup.particles, setup.box, ContactModel(silica(), s), {0.2e-6, 1});
  sim.run(4000);
  return cache.emplace(n, sim.particles()).first->second;
}

ModelSettings jkr_springs_settings() {
  ModelSettings s;
  s.contact = kJkrSpringsLaw;
  return s;
}

// The same collision under the jkr-dt law: clusters bonded at its resting
// overlap, advanced 4000 steps, then the simulation itself kept (a grain
// state alone would drop the contacts' history).
Simulation& jkr_springs_collision(int n, int threads) {
  static std::map<std::pair<int, int>, Simulation> cache;
  auto it = cache.find({n, threads});
  if (it != cache.end()) return it->second;
  CollisionSpec spec;
  spec.grains = static_cast<std::size_t>(n);
  const ModelSettings s = jkr_springs_settings();
  const CollisionSetup setup = set_up_collision(silica(), spec, s);
  Simulation sim(setup.particles, setup.box, JkrSpringsModel(silica(), s), {0.2e-6, threads});
  sim.run(4000);
  return cache.emplace(std::pair{n, threads}, std::move(sim)).first->second;
}

void report_grain_steps(benchmark::State& state, std::size_t steps_per_iteration, const Simulation& sim) {
  const double grains = static_cast<double>(sim.particles().size());
  state.counters["grain_steps_per_second"] = benchmark::Counter(grains * static_cast<double>(steps_per_iteration),
                                                                benchmark::Counter::kIsIterationInvariantRate);
  state.counters["contacts_per_grain"] = 2.0 * static_cast<double>(sim.contact_count()) / grains;
}

void BM_Step(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ModelSettings s;
  Simulation sim(lattice_clump(n), Box{5e-4}, ContactModel(silica(), s), {0.2e-6, 1});
  for (auto _ : state) sim.step();
  report_grain_steps(state, 1, sim);
}
BENCHMARK(BM_Step)->Arg(1000)->Arg(8000)->Arg(64000)->Unit(benchmark::kMicrosecond);

void BM_CollisionStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), threads = static_cast<int>(state.range(1));
  const ModelSettings s;
  Simulation sim(collision_state(n), Box{5e-4}, ContactModel(silica(), s), {0.2e-6, threads});
  // 100 steps per iteration: a threaded run pays its start-up once per run() call.
  for (auto _ : state) sim.run(100);
  report_grain_steps(state, 100, sim);
}
BENCHMARK(BM_CollisionStep)->Args({2000, 1})->Args({2000, 2})->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_CollisionStepJkrDt(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), threads = static_cast<int>(state.range(1));
  Simulation& sim = jkr_springs_collision(n, threads);
  for (auto _ : state) sim.run(100);
  report_grain_steps(state, 100, sim);
}
BENCHMARK(BM_CollisionStepJkrDt)->Args({2000, 1})->Args({2000, 2})->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_ContactKernel(benchmark::State& state) {
  const Particles& p = collision_state(2000);
  const Box box{5e-4};
  VerletList list(0.2e-6);
  list.build(p, box);
  ForceSchedule schedule;
  schedule.build(list, list.reference_positions(), box, 1);
  const PairList& pairs = schedule.part(0).both;
  const GrainArrays grains = GrainArrays::of(p);
  const ContactModel model(silica(), ModelSettings{});
  const auto uniform = UniformPair::detect(p);
  ContactBlock in;
  BlockForces out;
  for (auto _ : state) {
    for (std::size_t next = 0; next < pairs.size();) {
      next = gather_contacts(grains, &*uniform, pairs.i.data(), pairs.j.data(), next, pairs.size(), in);
      evaluate_contacts(model, &*uniform, in, out);
      benchmark::DoNotOptimize(out);
    }
  }
  state.counters["pairs_per_second"] =
      benchmark::Counter(static_cast<double>(pairs.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ContactKernel)->Unit(benchmark::kMicrosecond);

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

void BM_SpatialOrder(benchmark::State& state) {
  const Particles& p = collision_state(2000);
  for (auto _ : state) benchmark::DoNotOptimize(spatial_order(p.position, Box{5e-4}, 1.72e-6));
  state.counters["grains_per_second"] =
      benchmark::Counter(static_cast<double>(p.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SpatialOrder)->Unit(benchmark::kMicrosecond);

void BM_FindFragments(benchmark::State& state) {
  const Particles& p = collision_state(2000);
  for (auto _ : state) benchmark::DoNotOptimize(find_fragments(p.size(), find_contacts(p, Box{5e-4})));
  state.counters["grains_per_second"] =
      benchmark::Counter(static_cast<double>(p.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_FindFragments)->Unit(benchmark::kMicrosecond);

void BM_LocalFillingFactors(benchmark::State& state) {
  const Particles& p = collision_state(2000);
  for (auto _ : state) benchmark::DoNotOptimize(local_filling_factors(p.position, p.radius, Box{5e-4}));
  state.counters["grains_per_second"] =
      benchmark::Counter(static_cast<double>(p.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_LocalFillingFactors)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dustsim

BENCHMARK_MAIN();
