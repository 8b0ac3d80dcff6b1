#include "experiments/two_grain.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "contact/derived_constants.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/validate.hpp"
#include "engine/simulation.hpp"
#include "io/config.hpp"
#include "io/config_keys.hpp"

namespace dustsim {

namespace {

// A box far larger than the pair, so no periodic image interferes.
constexpr double kBoxSide = 1e-4;

Simulation make_pair(const Material& mat, const ModelSettings& settings, const Vec3& x0, const Vec3& x1,
                     const Vec3& v0, const Vec3& v1) {
  Particles p;
  p.add(x0, v0, mat.grain_radius, mat.density, 0);
  p.add(x1, v1, mat.grain_radius, mat.density, 1);
  SimulationSettings sim;
  sim.skin = 0.1 * mat.grain_radius;
  sim.sort_grains = false;  // grain 0 stays grain 0: the analysis below reads them by index
  sim.energy_by_mechanism = true;  // two grains: the bookkeeping costs nothing worth saving
  return Simulation(std::move(p), Box{kBoxSide}, make_contact_law(mat, settings), sim);
}

// The overlap at which a touching pair lets go: 0 under the ringl2012 law,
// -delta_c under jkr-dt (its contacts hold until pulled that far) [m].
double release_overlap(const Material& mat, const ModelSettings& settings) {
  return settings.contact == kJkrSpringsLaw ? -like_grain_scales(mat).critical_separation : 0.0;
}

// Whether the pair has not let go after the last step: its overlap not
// negative (ringl2012) or its contact formed (jkr-dt).
bool in_contact(const Simulation& sim, double overlap) {
  return sim.keeps_pair_state() ? sim.contact_count() > 0 : overlap >= 0.0;
}

struct PairState {
  double overlap;      // delta [m]
  double normal_rate;  // -d(delta)/dt = (v_0 - v_1) . n: > 0 when separating [m/s]
  double tangential;   // |v_t| of the contact point [m/s]
};

PairState pair_state(const Simulation& sim) {
  const Particles& p = sim.particles();
  const Vec3 d = sim.box().minimum_image(p.position[0] - p.position[1]);
  const double dist = norm(d);
  const ContactGeometry g = make_contact_geometry(d, dist, p.radius[0], p.radius[1], p.velocity[0],
                                                  p.velocity[1], p.spin[0], p.spin[1]);
  return {g.overlap, -g.overlap_rate, norm(g.tangential_velocity)};
}

double kinetic_energy(const Simulation& sim) {
  const Energies e = sim.energies();
  return e.translational + e.rotational;
}

// Refuses a two-grain experiment of more than kMaxRunSteps steps (at most
// `simulated` seconds at dt) unless allowed: a time step far below the
// contact's needs, such as 1e-30 s, would otherwise run for ever.
void check_steps(double simulated, double dt, const char* experiment, bool allowed) {
  const double steps = simulated / dt;
  if (allowed || steps <= kMaxRunSteps) return;
  throw InputError("model.time_step", format_value(dt),
                   fmt::format("gives {} up to {:.3g} steps ({} s simulated): above {:g} steps, set "
                               "run.allow_long_run = true, or use a larger time step",
                               experiment, steps, format_value(simulated), kMaxRunSteps));
}

// Time within the last step at which delta crossed zero, by linear interpolation.
double crossing_time(double t_now, double dt, double overlap_before, double overlap_now) {
  const double frac = overlap_before / (overlap_before - overlap_now);
  return t_now - dt + frac * dt;
}

}  // namespace

PairCollisionResult run_pair_collision(const Material& mat, const ModelSettings& settings,
                                       const PairCollisionSpec& spec) {
  check_key_limits(mat, settings);
  require_positive("v", spec.speed, "m/s");
  const double r = mat.grain_radius;
  if (!(spec.offset >= 0.0 && spec.offset < 2.0 * r))
    throw InputError("b", format_value(spec.offset), "impact offset must be in [0, 2 R) = [0, " +
                                                         format_value(2.0 * r) + ") m");
  require_positive("t_max", spec.max_time, "s");

  // Centres 2R + gap apart, lines of motion `offset` apart.
  const double start = 2.0 * r * (1.0 + 1e-3);
  const double along = std::sqrt(start * start - spec.offset * spec.offset);
  const Vec3 centre{kBoxSide / 2, kBoxSide / 2, kBoxSide / 2};
  Simulation sim = make_pair(mat, settings, centre + Vec3{-along / 2, spec.offset / 2, 0},
                             centre + Vec3{along / 2, -spec.offset / 2, 0}, {spec.speed / 2, 0, 0},
                             {-spec.speed / 2, 0, 0});

  PairCollisionResult res;
  res.time_step = settings.time_step;
  res.kinetic_energy_in = kinetic_energy(sim);
  const double dt = settings.time_step;
  // Free flight until contact: at most the gap over the approach speed, plus margin.
  const double approach_time = 2.0 * (start - 2.0 * r) / spec.speed + 10 * dt;
  check_steps(approach_time + spec.max_time, dt, "the pair collision", spec.allow_long_run);
  PairState prev = pair_state(sim);
  double t_touch = 0.0;
  while (!res.touched && sim.time() < approach_time) {
    throw_if_interrupted("running a two-grain experiment");
    sim.step();
    const PairState now = pair_state(sim);
    if (now.overlap > 0.0) {
      res.touched = true;
      res.normal_speed_in = -prev.normal_rate;
      t_touch = crossing_time(sim.time(), dt, prev.overlap, now.overlap);
    }
    prev = now;
  }
  if (!res.touched) return res;

  bool released = false;
  const double release = release_overlap(mat, settings);
  while (!released && sim.time() - t_touch < spec.max_time) {
    throw_if_interrupted("running a two-grain experiment");
    sim.step();
    const PairState now = pair_state(sim);
    res.max_overlap = std::max(res.max_overlap, now.overlap);
    if (!in_contact(sim, now.overlap)) {
      released = true;
      res.contact_time =
          crossing_time(sim.time(), dt, prev.overlap - release, now.overlap - release) - t_touch;
      res.normal_speed_out = now.normal_rate;
      res.tangential_speed_out = now.tangential;
    }
    prev = now;
  }
  res.stuck = !released;
  res.restitution = res.stuck ? 0.0 : res.normal_speed_out / res.normal_speed_in;
  if (res.stuck) res.contact_time = sim.time() - t_touch;
  res.kinetic_energy_out = kinetic_energy(sim);
  res.spin_out = norm(sim.particles().spin[0]);
  res.dissipated = sim.dissipated();
  return res;
}

bool dimer_splits(const Material& mat, const ModelSettings& settings, double relative_speed, double max_time) {
  const double dist = 2.0 * mat.grain_radius - resting_overlap(mat, settings);
  const Vec3 centre{kBoxSide / 2, kBoxSide / 2, kBoxSide / 2};
  Simulation sim = make_pair(mat, settings, centre - Vec3{dist / 2, 0, 0}, centre + Vec3{dist / 2, 0, 0},
                             {-relative_speed / 2, 0, 0}, {relative_speed / 2, 0, 0});
  while (sim.time() < max_time) {
    throw_if_interrupted("running a two-grain experiment");
    sim.step();
    if (!in_contact(sim, pair_state(sim).overlap)) return true;
  }
  return false;
}

FragmentationVelocity find_fragmentation_velocity(const Material& mat, const ModelSettings& settings,
                                                  double rel_tol, bool allow_long_run) {
  check_key_limits(mat, settings);
  // The runs that do not split last the whole kDimerRunTime: about four to
  // bracket v_frag from 0.1 m/s, then one per halving of the bracket.
  const double trials = 4.0 + std::ceil(std::log2(1.0 / rel_tol));
  check_steps(trials * kDimerRunTime, settings.time_step, "the v_frag search", allow_long_run);
  if (!settings.adhesion || mat.surface_energy == 0.0)
    throw InputError("adhesion", "off", "v_frag needs adhesion: without it a dimer is not bound");
  FragmentationVelocity out;
  double low = 0.0, high = 0.1;
  while (!dimer_splits(mat, settings, high)) {
    ++out.runs;
    low = high;
    high *= 2.0;
    if (high > 1e4) throw std::runtime_error("v_frag search: the dimer does not split below 1e4 m/s");
  }
  ++out.runs;
  while (high - low > rel_tol * high) {
    const double mid = 0.5 * (low + high);
    (dimer_splits(mat, settings, mid) ? high : low) = mid;
    ++out.runs;
  }
  out.low = low;
  out.high = high;
  out.relative = 0.5 * (low + high);
  out.per_grain = out.relative / 2.0;
  out.break_energy = derive(mat).grain_mass / 4.0 * out.relative * out.relative;
  return out;
}

}  // namespace dustsim
