#include "engine/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <stdexcept>

namespace dustsim {

namespace {

PairInertia pair_inertia(const Particles& p, std::size_t i, std::size_t j) {
  // 2 m_i m_j / (m_i + m_j) = 2 / (1/m_i + 1/m_j); the same for moments of inertia.
  return {2.0 / (p.inv_mass[i] + p.inv_mass[j]), 2.0 / (p.inv_inertia[i] + p.inv_inertia[j])};
}

}  // namespace

Simulation::Simulation(Particles particles, Box box, ContactModel model, SimulationSettings settings)
    : particles_(std::move(particles)), box_(box), model_(model), settings_(settings), neighbors_(settings.skin) {
  if (settings_.threads <= 0) settings_.threads = omp_get_max_threads();
  refresh();
}

Simulation::Simulation(Particles particles, Box box, ContactModel model, SimulationSettings settings,
                       const Restart& restart)
    : particles_(std::move(particles)), box_(box), model_(model), settings_(settings), neighbors_(settings.skin),
      steps_(restart.steps) {
  if (settings_.threads <= 0) settings_.threads = omp_get_max_threads();
  if (restart.reference_positions.size() != particles_.size())
    throw std::invalid_argument("restart: reference positions do not match the grains");
  neighbors_.build(restart.reference_positions, particles_.radius, box_);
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
  for_each_grain([&](std::size_t i) {
    p.velocity[i] += (half_dt * p.inv_mass[i]) * p.force[i];
    p.spin[i] += (half_dt * p.inv_inertia[i]) * p.torque[i];
  });
}

void Simulation::step() {
  half_kick();
  const double dt = settings_.time_step;
  Particles& p = particles_;
  for_each_grain([&](std::size_t i) { p.position[i] += dt * p.velocity[i]; });
  if (neighbors_.needs_rebuild(p)) neighbors_.build(p, box_);
  compute_forces();
  half_kick();
  ++steps_;
}

std::size_t Simulation::accumulate_forces(std::size_t first, std::size_t last, Vec3* force, Vec3* torque) const {
  const Particles& p = particles_;
  std::size_t contacts = 0;
  for (std::size_t i = first; i < last; ++i) {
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
      force[i] += f.force_i;
      force[j] -= f.force_i;
      torque[i] += f.torque_i;
      torque[j] += f.torque_j;
    }
  }
  return contacts;
}

void Simulation::compute_forces() {
  Particles& p = particles_;
  const std::size_t n = p.size();
  const int threads = settings_.threads;
  if (threads <= 1) {
    std::fill(p.force.begin(), p.force.end(), Vec3{});
    std::fill(p.torque.begin(), p.torque.end(), Vec3{});
    contacts_ = accumulate_forces(0, n, p.force.data(), p.torque.data());
    return;
  }
  thread_force_.resize(threads);
  thread_torque_.resize(threads);
  std::size_t contacts = 0;
#pragma omp parallel num_threads(threads) reduction(+ : contacts)
  {
    const int t = omp_get_thread_num();
    std::vector<Vec3>& f = thread_force_[t];
    std::vector<Vec3>& tq = thread_torque_[t];
    f.assign(n, Vec3{});
    tq.assign(n, Vec3{});
    // Rows split so each thread gets about the same number of listed pairs.
    const std::size_t first = neighbors_.row_split(t, threads), last = neighbors_.row_split(t + 1, threads);
    contacts += accumulate_forces(first, last, f.data(), tq.data());
#pragma omp barrier
#pragma omp for schedule(static)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
      Vec3 fi, ti;
      for (int k = 0; k < threads; ++k) {
        fi += thread_force_[k][i];
        ti += thread_torque_[k][i];
      }
      p.force[i] = fi;
      p.torque[i] = ti;
    }
  }
  contacts_ = contacts;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> Simulation::contact_pairs() const {
  const Particles& p = particles_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (const std::uint32_t j : neighbors_.neighbors_of(i)) {
      const double reach = p.radius[i] + p.radius[j];
      if (norm2(box_.minimum_image(p.position[i] - p.position[j])) < reach * reach)
        pairs.emplace_back(static_cast<std::uint32_t>(i), j);
    }
  return pairs;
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
