#include "engine/guards.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/interrupt.hpp"

namespace dustsim {

namespace {
bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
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
                                        "{:.3g} m ({} of the smaller radius): the time step is too large for these "
                                        "speeds, or the input is wrong",
                                        sim.steps(), p.id[i], p.id[j], overlap, bound, limits.max_overlap_fraction));
  }
  const double e = sim.energies().total();
  const double allowed = initial_total + limits.energy_growth_fraction * std::abs(initial_kinetic);
  if (!(e <= allowed))
    throw SimulationError(fmt::format("step {}: total energy {:.6g} J exceeds its initial {:.6g} J by more than {} of "
                                      "the initial kinetic energy: the integration is unstable (time step too large?)",
                                      sim.steps(), e, initial_total, limits.energy_growth_fraction));
}

}  // namespace dustsim
