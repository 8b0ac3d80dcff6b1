#include "generate/collision_setup.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "contact/derived_constants.hpp"
#include "contact/jkr_dt_model.hpp"
#include "core/error.hpp"
#include "core/random.hpp"
#include "core/validate.hpp"
#include "generate/aggregate.hpp"
#include "generate/cluster_growth.hpp"
#include "generate/grain_radii.hpp"
#include "io/config_keys.hpp"
#include "io/grain_file.hpp"

namespace dustsim {

CollisionSeeds CollisionSeeds::from(std::uint64_t master, std::uint64_t rotation_seed) {
  Random rng(master);
  CollisionSeeds s{rng.next(), rng.next(), rng.next()};
  if (rotation_seed != 0) s.rotation = Random(rotation_seed).next();
  return s;
}

CentreOfMassSplit centre_of_mass_split(double d, double m_a, double m_b) {
  return {d * m_b / (m_a + m_b), -d * m_a / (m_a + m_b)};
}

double room_to_collide(double r_a, double r_b, double s) { return 2.0 * (r_a + r_b) + s; }

Box collision_box(const CollisionSpec& spec, double r_a, double r_b, double s) {
  const double room = room_to_collide(r_a, r_b, s);
  const bool periodic = spec.boundary == "periodic";
  if (room < spec.box) return Box{spec.box, periodic};
  if (!periodic) return Box{room, false};
  throw InputError("collision.box", format_value(spec.box),
                   "must be larger than 2 (r_a + r_b) + s = " + format_value(room) +
                       " m, the room these partners need to collide (bounding radii r_a = " + format_value(r_a) +
                       " m, r_b = " + format_value(r_b) + " m, centres s = " + format_value(s) +
                       " m apart along x; docs/collision.md, \"Room to collide\"); or set collision.boundary = "
                       "\"open\", which enlarges the box to it");
}

double separation_for_contact(const Particles& a, const Particles& b, double gap) {
  // Bin b's grains by (y, z) in cells no smaller than the largest contact
  // distance, then for each grain of a the pairs that can touch when slid along x.
  double rmax = 0;
  for (double r : a.radius) rmax = std::max(rmax, r);
  for (double r : b.radius) rmax = std::max(rmax, r);
  const double cell = 2.0 * rmax + gap;
  auto key = [&](double y, double z) {
    return (static_cast<std::int64_t>(std::floor(y / cell)) << 32) ^ (static_cast<std::int64_t>(std::floor(z / cell)) & 0xffffffff);
  };
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> bins;
  for (std::uint32_t j = 0; j < b.size(); ++j) bins[key(b.position[j].y, b.position[j].z)].push_back(j);
  double shift = -1e300;  // the largest shift any laterally overlapping pair needs
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec3& xa = a.position[i];
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const auto it = bins.find(key(xa.y + dy * cell, xa.z + dz * cell));
        if (it == bins.end()) continue;
        for (std::uint32_t j : it->second) {
          const double reach = a.radius[i] + b.radius[j] + gap;
          const double lateral2 = std::pow(xa.y - b.position[j].y, 2) + std::pow(xa.z - b.position[j].z, 2);
          if (lateral2 >= reach * reach) continue;
          // b's grain must sit at x >= xa.x + sqrt(reach^2 - lateral^2).
          shift = std::max(shift, xa.x - b.position[j].x + std::sqrt(reach * reach - lateral2));
        }
      }
  }
  if (shift > -1e300) return shift;
  // No grain of b can ever meet one of a (the clusters pass each other): place b
  // just beyond a's extent in x.
  double a_max = -1e300, b_min = 1e300;
  for (std::size_t i = 0; i < a.size(); ++i) a_max = std::max(a_max, a.position[i].x + a.radius[i]);
  for (std::size_t j = 0; j < b.size(); ++j) b_min = std::min(b_min, b.position[j].x - b.radius[j]);
  return a_max - b_min + gap;
}

namespace {

// A cluster file's grains, and its fixed radius: the file's "cluster_radius"
// (written by `dustsim grow`), else its bounding radius about the centre of mass.
Particles load_cluster(const Material& mat, const std::string& path, double& cluster_radius) {
  GrainFile f = read_grain_file(path);
  cluster_radius = f.metadata.value("cluster_radius", 0.0);
  // Recentre on the centre of mass, at rest, with this material's density.
  Particles p;
  Vec3 com;
  double mass = 0;
  for (std::size_t i = 0; i < f.particles.size(); ++i) {
    com += f.particles.mass[i] * f.particles.position[i];
    mass += f.particles.mass[i];
  }
  com = com / mass;
  for (std::size_t i = 0; i < f.particles.size(); ++i)
    p.add(f.particles.position[i] - com, {}, f.particles.radius[i], mat.density, 0);
  if (!(cluster_radius > 0.0))
    cluster_radius = measure_structure(p.position, p.radius, Box{1.0}).radius;
  return p;
}

// Partner k grown (k: 0 a, 1 b); errors of b's growth name b's own keys where
// b has them (collision.grains_b, collision.cluster_kind_b).
Aggregate grow_partner(const Material& mat, const CollisionSpec& spec, const ModelSettings& law, int k,
                       std::uint64_t seed) {
  try {
    // Compacted clusters come to rest under the law's default settings (see
    // compaction.hpp); of the run's settings only the contact law, whose
    // resting overlap the bonds take.
    ModelSettings bonds;
    bonds.contact = law.contact;
    return grow_aggregate(mat, bonds, partner_spec(spec, k), seed);
  } catch (const InputError& e) {
    if (k == 0) throw;
    std::string key = e.key();
    if (key == "collision.grains" && spec.grains_b != 0) key = "collision.grains_b";
    if (key == "collision.cluster_kind" && !spec.cluster_kind_b.empty()) key = "collision.cluster_kind_b";
    if (key == e.key()) throw;
    throw InputError(key, e.value(), e.allowed());
  }
}

}  // namespace

CollisionSetup set_up_collision(const Material& mat, const CollisionSpec& spec, const ModelSettings& law) {
  check_key_limits(spec);
  check_partner_keys(spec);
  CollisionSetup s;
  s.seeds = CollisionSeeds::from(spec.seed, spec.rotation_seed);
  std::array<Particles, 2> cl;
  if (spec.cluster_a.empty()) {
    const std::uint64_t seeds[2] = {s.seeds.cluster_a, s.seeds.cluster_b};
    for (int k = 0; k < 2; ++k) {
      Aggregate g = grow_partner(mat, spec, law, k, seeds[k]);
      cl[k] = std::move(g.grown.particles);
      s.clusters[k].max_probe_count = g.grown.max_probe_count;
      s.clusters[k].cluster_radius = g.cluster_radius;
      s.clusters[k].source = "grown";
    }
  } else {
    cl[0] = load_cluster(mat, spec.cluster_a, s.clusters[0].cluster_radius);
    cl[1] = load_cluster(mat, spec.cluster_b, s.clusters[1].cluster_radius);
    s.clusters[0].source = spec.cluster_a;
    s.clusters[1].source = spec.cluster_b;
  }
  const Box free_space{1.0};  // far larger than a cluster: no images
  for (int k = 0; k < 2; ++k) s.clusters[k].structure = measure_structure(cl[k].position, cl[k].radius, free_space);
  // b against the clusters' fixed radii: (b/R) R for equal clusters; for unequal
  // ones the mean radius, so that b/R = 2 is a grazing contact of the spheres.
  s.cluster_radius = 0.5 * (s.clusters[0].cluster_radius + s.clusters[1].cluster_radius);
  s.impact_offset = spec.impact_parameter * s.cluster_radius;

  // Random rotations about the centres of mass (at the origin), then the offset in y.
  Random rng(s.seeds.rotation);
  for (int k = 0; k < 2; ++k) {
    const Mat3 rot = rng.rotation();
    const double y = (k == 0 ? 0.5 : -0.5) * s.impact_offset;
    for (Vec3& x : cl[k].position) x = rot * x + Vec3{0, y, 0};
  }
  // Just out of contact: a gap of 1 % of a grain radius between the nearest surfaces.
  const double gap = 0.01 * mat.grain_radius;
  const double shift = separation_for_contact(cl[0], cl[1], gap);
  const double r_a = s.clusters[0].structure.radius, r_b = s.clusters[1].structure.radius;
  s.room_needed = room_to_collide(r_a, r_b, shift);
  s.box = collision_box(spec, r_a, r_b, shift);

  double mass[2] = {0, 0};
  for (int k = 0; k < 2; ++k)
    for (double m : cl[k].mass) mass[k] += m;
  // Relative speed v in the centre-of-mass frame: v_a = +v m_b/(m_a + m_b), v_b = -v m_a/(m_a + m_b).
  const CentreOfMassSplit v = centre_of_mass_split(spec.speed, mass[0], mass[1]);
  // Cluster a on the left, b exactly s further (the gap as computed); the
  // pair's centre of mass at the box centre along x: a at -s m_b/(m_a + m_b).
  const double xa = centre_of_mass_split(-shift, mass[0], mass[1]).a;
  const double half = s.box.side / 2;
  const Vec3 centre{half, half, half};
  s.particles.reserve(cl[0].size() + cl[1].size());
  for (int k = 0; k < 2; ++k) {
    const Vec3 offset = centre + Vec3{k == 0 ? xa : xa + shift, 0, 0};
    const Vec3 velocity{k == 0 ? v.a : v.b, 0, 0};
    for (std::size_t i = 0; i < cl[k].size(); ++i)
      s.particles.add(cl[k].position[i] + offset, velocity, cl[k].radius[i], mat.density,
                      static_cast<std::uint8_t>(k));
  }
  return s;
}

}  // namespace dustsim
