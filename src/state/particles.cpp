#include "state/particles.hpp"

#include "core/sphere.hpp"

namespace dustsim {

std::size_t Particles::add(const Vec3& pos, const Vec3& vel, double grain_radius, double density,
                           std::uint8_t origin_cluster, const Vec3& w) {
  const double m = sphere_mass(grain_radius, density);
  const std::size_t index = size();
  position.push_back(pos);
  velocity.push_back(vel);
  spin.push_back(w);
  force.push_back({});
  torque.push_back({});
  radius.push_back(grain_radius);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / sphere_moment_of_inertia(m, grain_radius));
  id.push_back(static_cast<std::uint32_t>(index));
  origin.push_back(origin_cluster);
  return index;
}

void Particles::reserve(std::size_t n) {
  position.reserve(n);
  velocity.reserve(n);
  spin.reserve(n);
  force.reserve(n);
  torque.reserve(n);
  radius.reserve(n);
  mass.reserve(n);
  inv_mass.reserve(n);
  inv_inertia.reserve(n);
  id.reserve(n);
  origin.reserve(n);
}

}  // namespace dustsim
