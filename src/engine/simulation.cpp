#include "engine/simulation.hpp"

namespace dustsim {

namespace {

PairInertia pair_inertia(const Particles& p, std::size_t i, std::size_t j) {
  // 2 m_i m_j / (m_i + m_j) = 2 / (1/m_i + 1/m_j); the same for moments of inertia.
  return {2.0 / (p.inv_mass[i] + p.inv_mass[j]), 2.0 / (p.inv_inertia[i] + p.inv_inertia[j])};
}

}  // namespace

Simulation::Simulation(Particles particles, Box box, ContactModel model, SimulationSettings settings)
    : particles_(std::move(particles)), box_(box), model_(model), settings_(settings), neighbors_(settings.skin) {
  refresh();
}

void Simulation::refresh() {
  neighbors_.build(particles_, box_);
  compute_forces();
}

void Simulation::run(std::uint64_t steps) {
  for (std::uint64_t s = 0; s < steps; ++s) step();
}

void Simulation::half_kick() {
  const double half_dt = 0.5 * settings_.time_step;
  Particles& p = particles_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.velocity[i] += (half_dt * p.inv_mass[i]) * p.force[i];
    p.spin[i] += (half_dt * p.inv_inertia[i]) * p.torque[i];
  }
}

void Simulation::step() {
  half_kick();
  const double dt = settings_.time_step;
  Particles& p = particles_;
  for (std::size_t i = 0; i < p.size(); ++i) p.position[i] += dt * p.velocity[i];
  if (neighbors_.needs_rebuild(p)) neighbors_.build(p, box_);
  compute_forces();
  half_kick();
  ++steps_;
}

void Simulation::compute_forces() {
  Particles& p = particles_;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    p.force[i] = {};
    p.torque[i] = {};
  }
  std::size_t contacts = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = p.position[i];
    const double ri = p.radius[i];
    for (const std::uint32_t j : neighbors_.neighbors_of(i)) {
      const Vec3 d = box_.minimum_image(xi - p.position[j]);
      const double reach = ri + p.radius[j];
      const double d2 = norm2(d);
      if (d2 >= reach * reach) continue;
      ++contacts;
      const ContactGeometry g = make_contact_geometry(d, std::sqrt(d2), ri, p.radius[j], p.velocity[i],
                                                      p.velocity[j], p.spin[i], p.spin[j]);
      const ContactForces f = model_.evaluate(g, pair_inertia(p, i, j));
      p.force[i] += f.force_i;
      p.force[j] -= f.force_i;
      p.torque[i] += f.torque_i;
      p.torque[j] += f.torque_j;
    }
  }
  contacts_ = contacts;
}

Energies Simulation::energies() const {
  const Particles& p = particles_;
  Energies e;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e.translational += 0.5 * p.mass[i] * norm2(p.velocity[i]);
    e.rotational += 0.5 / p.inv_inertia[i] * norm2(p.spin[i]);
    for (const std::uint32_t j : neighbors_.neighbors_of(i)) {
      const double reach = p.radius[i] + p.radius[j];
      const double d = norm(box_.minimum_image(p.position[i] - p.position[j]));
      if (d >= reach) continue;
      const double r_red = p.radius[i] * p.radius[j] / reach;
      e.contact += model_.contact_energy(reach - d, r_red);
    }
  }
  return e;
}

}  // namespace dustsim
