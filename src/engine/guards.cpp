#include "engine/guards.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/interrupt.hpp"

namespace dustsim {

namespace {
bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// A step that moves the fastest grain more than this fraction of the smallest
// radius is the likely cause of a tripped guard: twice the reference's
// fastest collision (85 m/s at dt = 5e-11 s moves 0.56 % of R_g = 0.76 um).
constexpr double kLargeStepFraction = 0.01;
// Positions that resolve less than this fraction of the smallest radius at
// the box's far side (box x 2^-52) are the likely cause: the configuration's
// box bound (io/config.hpp) keeps them to 1e-4 of delta_equ, ~4e-8 R_g.
constexpr double kCoarsePositionFraction = 1e-6;

// What the guard can see of the usual causes, the likely one named.
std::string likely_cause(const Simulation& sim) {
  const Particles& p = sim.particles();
  double fastest = 0.0, smallest = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i) {
    fastest = std::max(fastest, norm(p.velocity[i]));
    smallest = std::min(smallest, p.radius[i]);
  }
  const double step = fastest * sim.time_step() / smallest;
  const double resolution = sim.box().side * 0x1p-52 / smallest;
  std::string out = fmt::format("; the fastest grain, at {:.3g} m/s, moves {:.2g} of the smallest radius per step "
                                "(dt = {:.3g} s); positions at the box's far side resolve {:.2g} of it",
                                fastest, step, sim.time_step(), resolution);
  if (step > kLargeStepFraction)
    out += fmt::format(": likely a time step too large for this speed (a step should move a grain less than {:g} "
                       "of its radius)",
                       kLargeStepFraction);
  else if (resolution > kCoarsePositionFraction)
    out += ": likely a box too large for the positions to resolve the contacts";
  else
    out += ": neither is the cause; look at the input (grains placed overlapping, a wrong material)";
  return out;
}
}  // namespace

void check_health(const Simulation& sim, double initial_total, double initial_kinetic, const GuardLimits& limits) {
  const Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!finite(p.position[i]) || !finite(p.velocity[i]) || !finite(p.spin[i]))
      throw SimulationError(fmt::format("step {}: grain {} has non-finite values: x = ({}, {}, {}), v = ({}, {}, {}), "
                                        "w = ({}, {}, {})",
                                        sim.steps(), p.id[i], p.position[i].x, p.position[i].y, p.position[i].z,
                                        p.velocity[i].x, p.velocity[i].y, p.velocity[i].z, p.spin[i].x, p.spin[i].y,
                                        p.spin[i].z));
  for (const auto& [i, j] : sim.contact_pairs()) {
    const double d = norm(sim.box().minimum_image(p.position[i] - p.position[j]));
    const double overlap = p.radius[i] + p.radius[j] - d;
    const double bound = limits.max_overlap_fraction * std::min(p.radius[i], p.radius[j]);
    if (overlap > bound)
      throw SimulationError(fmt::format("step {}: grains {} and {} overlap by {:.3g} m, beyond the physical bound "
                                        "{:.3g} m ({} of the smaller radius){}",
                                        sim.steps(), p.id[i], p.id[j], overlap, bound, limits.max_overlap_fraction,
                                        likely_cause(sim)));
  }
  const double e = sim.energies().total();
  const double allowed = initial_total + limits.energy_growth_fraction * std::abs(initial_kinetic);
  if (!(e <= allowed))
    throw SimulationError(fmt::format("step {}: total energy {:.6g} J exceeds its initial {:.6g} J by more than {} of "
                                      "the initial kinetic energy: the integration is unstable{}",
                                      sim.steps(), e, initial_total, limits.energy_growth_fraction,
                                      likely_cause(sim)));
}

}  // namespace dustsim
