#include "generate/compaction.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include <fmt/format.h>

#include "analysis/aggregate_shape.hpp"
#include "analysis/fragments.hpp"
#include "contact/contact_model.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/validate.hpp"
#include "engine/simulation.hpp"
#include "generate/particle_cluster.hpp"
#include "io/config_keys.hpp"

namespace dustsim {

namespace {

double filling_factor_of(const std::vector<Vec3>& x, double grain_radius) {
  const double rc = kCharacteristicRadiusFactor * radius_of_gyration(x, 0, x.size());
  return static_cast<double>(x.size()) * std::pow(grain_radius / rc, 3);
}

// The fastest grain: max(|v|, |w| R) [m/s].
double fastest(const Particles& p) {
  double v2 = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    v2 = std::max({v2, norm2(p.velocity[i]), norm2(p.spin[i]) * p.radius[i] * p.radius[i]});
  return std::sqrt(v2);
}

// The centre of mass of the grains.
Vec3 centre_of(const std::vector<Vec3>& x) {
  return std::accumulate(x.begin(), x.end(), Vec3{}) / static_cast<double>(x.size());
}

// Removes the aggregate's rigid motion: its centre-of-mass velocity V and the
// rigid rotation Omega = J^-1 L (L the angular momentum about the centre of
// mass, J the inertia tensor, grains' own moments included), from every
// grain's velocity and spin, and scales what is left (the internal motion) by
// `keep`.
void remove_rigid_motion(Particles& p, double keep) {
  double mass = 0.0;
  Vec3 momentum, c;
  for (std::size_t i = 0; i < p.size(); ++i) {
    mass += p.mass[i];
    momentum += p.mass[i] * p.velocity[i];
    c += p.mass[i] * p.position[i];
  }
  const Vec3 v = momentum / mass;
  c = c / mass;
  Vec3 l;
  double j[3][3] = {};
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 r = p.position[i] - c;
    const double own = 1.0 / p.inv_inertia[i];
    l += p.mass[i] * cross(r, p.velocity[i] - v) + own * p.spin[i];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) j[a][b] += p.mass[i] * ((a == b ? norm2(r) : 0.0) - r[a] * r[b]) + (a == b ? own : 0.0);
  }
  // Omega = J^-1 L by Cramer's rule (J is symmetric positive definite).
  const auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double det = det3(j);
  double omega[3];
  for (int k = 0; k < 3; ++k) {
    double m[3][3];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) m[a][b] = b == k ? l[a] : j[a][b];
    omega[k] = det3(m) / det;
  }
  const Vec3 w{omega[0], omega[1], omega[2]};
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.velocity[i] = keep * (p.velocity[i] - v - cross(w, p.position[i] - c));
    p.spin[i] = keep * (p.spin[i] - w);
  }
}

// A spherical wall of radius `wall` about the centre of mass: every grain that
// reaches past it (|x - c| + R > wall) is put back against it and loses its
// outward velocity.
void hold_inside(Particles& p, double wall) {
  const Vec3 c = centre_of(p.position);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 r = p.position[i] - c;
    const double at = norm(r), limit = wall - p.radius[i];
    if (at <= limit) continue;
    const Vec3 out = r / at;
    p.position[i] = c + limit * out;
    const double radial = dot(p.velocity[i], out);
    if (radial > 0.0) p.velocity[i] -= radial * out;
  }
}

class Compactor {
 public:
  Compactor(const Material& m, const ModelSettings& law, const CompactionSpec& spec, Simulation& sim,
            CompactedCluster& out)
      : m_(m), law_(law), spec_(spec), sim_(sim), out_(out) {}

  double filling_factor() const { return filling_factor_of(sim_.particles().position, m_.grain_radius); }

  // From the aggregate's bounding sphere, moves the wall in at wall_speed
  // until phi_c >= aim.
  void compress(double aim) {
    const std::vector<Vec3>& x = sim_.particles().position;
    wall_ = 0.0;
    Vec3 c = centre_of(x);
    for (const Vec3& p : x) wall_ = std::max(wall_, norm(p - c) + m_.grain_radius);
    // A sphere holding N grains at phi = aim has radius R_g (N / aim)^(1/3).
    const double closest = 0.5 * m_.grain_radius * std::cbrt(static_cast<double>(x.size()) / aim);
    const double step = spec_.wall_speed * static_cast<double>(spec_.stage_steps) * sim_.time_step();
    while (filling_factor() < aim) {
      throw_if_interrupted("compacting a cluster");
      if (wall_ < closest) fail("the wall cannot press it that far", filling_factor());
      c = centre_of(x);
      // Part of the step as a uniform shrink of every centre about the centre of mass.
      const double factor = 1.0 - spec_.uniform_shrink * step / wall_;
      for (Vec3& p : sim_.particles().position) p = c + factor * (p - c);
      wall_ -= step;
      hold_inside(sim_.particles(), wall_);
      run_stage(spec_.damping);
      out_.compression_steps += static_cast<std::uint64_t>(spec_.stage_steps);
    }
  }

  // The law alone until every grain is slower than rest_speed.
  void settle() {
    const int stages_per_check = 25;
    const std::uint64_t max_steps = 2000000;
    std::uint64_t steps = 0;
    do {
      if (steps >= max_steps) fail("it does not come to rest", filling_factor());
      throw_if_interrupted("letting a compacted cluster come to rest");
      for (int k = 0; k < stages_per_check; ++k) run_stage(spec_.damping);
      steps += static_cast<std::uint64_t>(stages_per_check * spec_.stage_steps);
    } while (fastest(sim_.particles()) >= spec_.rest_speed);
    out_.relaxation_steps += steps;
  }

  // The law alone for rest_check_steps; true if every grain is still slower
  // than rest_speed at the end.
  bool stays_at_rest() {
    sim_.refresh();
    sim_.run(spec_.rest_check_steps);
    out_.relaxation_steps += spec_.rest_check_steps;
    return fastest(sim_.particles()) < spec_.rest_speed;
  }

  // Grains that came out of the compression without a contact to the rest
  // (a few in some runs: knocked loose at the wall, left in a pore): each such
  // fragment is moved straight toward the largest one's centre of mass until
  // it touches it at d = 2 R_g - delta_equ, as a ballistic grain would. Returns
  // the grains moved.
  std::size_t attach_loose() {
    Particles& p = sim_.particles();
    const Box box = sim_.box();
    const Fragments f = find_fragments(p.size(), find_contacts(p, box));
    if (f.sizes.size() <= 1) return 0;
    const std::vector<std::vector<std::uint32_t>> members = f.members();
    std::vector<Vec3> main;
    for (const std::uint32_t i : members[0]) main.push_back(p.position[i]);
    const Vec3 target = centre_of(main);
    const double d = spec_.ballistic.contact_distance;
    std::size_t moved = 0;
    for (std::size_t k = 1; k < members.size(); ++k) {
      std::vector<Vec3> loose;
      for (const std::uint32_t i : members[k]) loose.push_back(p.position[i]);
      const Vec3 toward = target - centre_of(loose);
      const Vec3 u = toward / norm(toward);
      const std::optional<double> shift = first_contact_shift(main, loose, u, d);
      if (!shift) fail("a grain knocked loose could not be put back", filling_factor());
      for (const std::uint32_t i : members[k]) {
        p.position[i] += *shift * u;
        p.velocity[i] = {};
        p.spin[i] = {};
        main.push_back(p.position[i]);
      }
      moved += members[k].size();
    }
    return moved;
  }

  [[noreturn]] void fail_to_rest() const {
    fail(fmt::format("under the law with model.friction_regularization = {} and model.time_step = {} s it does not "
                     "stay at rest, grains with many contacts spinning up (docs/collision.md, \"Compacted "
                     "aggregates\"; a lower model.friction_regularization holds denser aggregates)",
                     law_.friction_regularization, law_.time_step),
         filling_factor());
  }

  [[noreturn]] void fail(const std::string& why, double phi) const {
    throw InputError("collision.filling_factor", format_value(spec_.filling_factor),
                     fmt::format("a compacted aggregate of {} grains could not be made at it: {} (filling factor "
                                 "{:.4f}); choose a lower collision.filling_factor",
                                 spec_.ballistic.grains, why, phi));
  }

 private:
  // stage_steps of the law from the state as the stage left it (neighbour list
  // and forces rebuilt), then the aggregate's rigid motion removed (the
  // spherical wall cannot stop a rotation, and none is wanted at rest).
  void run_stage(double keep) {
    sim_.refresh();
    sim_.run(static_cast<std::uint64_t>(spec_.stage_steps));
    remove_rigid_motion(sim_.particles(), keep);
  }

  const Material& m_;
  const ModelSettings& law_;
  const CompactionSpec& spec_;
  Simulation& sim_;
  CompactedCluster& out_;
  double wall_ = 0.0;  // the wall's radius about the centre of mass [m]
};

}  // namespace

CompactedCluster compact_cluster(const Material& material, const ModelSettings& given, const CompactionSpec& spec) {
  const ParticleCluster bpca = grow_particle_cluster(spec.ballistic, 0);
  const double r = spec.ballistic.grain_radius;
  CompactedCluster out;
  out.initial_filling_factor = filling_factor_of(bpca.positions, r);
  const double target = spec.filling_factor;
  if (!(target >= out.initial_filling_factor + spec.tolerance && target <= kMaxCompactFillingFactor))
    throw InputError("collision.filling_factor", format_value(target),
                     fmt::format("collision.cluster_kind = \"compact\" needs a filling factor N (R_g/R_c)^3 above the "
                                 "BPCA aggregate's {:.4f} (N = {}) by at least {} and at most {}",
                                 out.initial_filling_factor, spec.ballistic.grains, spec.tolerance,
                                 kMaxCompactFillingFactor));

  check_key_limits(material, given);
  ModelSettings law = given;
  law.friction_regularization = std::min(law.friction_regularization, kRestFrictionRegularization);
  out.time_step = law.time_step;
  SimulationSettings settings;
  settings.skin = 0.2 * r;
  settings.threads = 1;
  double extent = 0.0;
  for (const Vec3& x : bpca.positions) extent = std::max(extent, norm(x));
  const double side = 4.0 * extent + 40.0 * r;
  Particles p;
  p.reserve(bpca.positions.size());
  for (const Vec3& x : bpca.positions) p.add(x + Vec3{side / 2, side / 2, side / 2}, {}, r, material.density, 0);
  require_ringl2012(law, "collision.cluster_kind = \"compact\"");
  Simulation sim(std::move(p), Box{side}, ContactModel(material, law), settings);

  Compactor compactor(material, law, spec, sim, out);
  double aim = target;
  for (out.rounds = 1;; ++out.rounds) {
    compactor.compress(aim);
    int releases = 0;
    do {
      if (++releases > 5) compactor.fail_to_rest();
      compactor.settle();
    } while (!compactor.stays_at_rest());
    out.filling_factor = compactor.filling_factor();
    if (out.filling_factor >= target - spec.tolerance) break;
    if (out.rounds == spec.max_rounds) compactor.fail("it springs back below it at rest", out.filling_factor);
    aim += target - out.filling_factor;
  }
  out.reattached = compactor.attach_loose();
  if (out.reattached > 0) {
    if (!compactor.stays_at_rest()) compactor.fail_to_rest();
    out.filling_factor = compactor.filling_factor();
  }
  if (out.filling_factor > target + spec.tolerance)
    compactor.fail("the last compression overshot it", out.filling_factor);
  out.max_speed = fastest(sim.particles());

  // Back in growth order, centred on the centre of mass.
  const Particles& q = sim.particles();
  out.positions.assign(q.size(), Vec3{});
  for (std::size_t i = 0; i < q.size(); ++i) out.positions[q.id[i]] = q.position[i];
  const Vec3 c = std::accumulate(out.positions.begin(), out.positions.end(), Vec3{}) /
                 static_cast<double>(out.positions.size());
  for (Vec3& x : out.positions) x -= c;
  return out;
}

}  // namespace dustsim
