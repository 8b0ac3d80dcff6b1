#pragma once
// Collision set-up (docs/collision.md, "Collision set-up"; Ringl et al. 2012,
// section 2): two clusters, equal or not ("Unequal partners"), each randomly
// rotated about its centre of mass, approach along x at relative speed v in the
// centre-of-mass frame (+-v/2 for equal clusters), their centres offset in y by
// b = (b/R) (R_a + R_b) / 2 with R_a, R_b the clusters' radii (the fixed radius
// of "random" clusters, R_c = sqrt(5/3) R_gyr of the other kinds; b = (b/R) R
// for equal clusters), starting just out of contact, centred in the cubic box,
// which must leave them room to collide ("Room to collide").
#include <array>
#include <cstdint>
#include <string>

#include "analysis/filling_factor.hpp"
#include "generate/grown_particles.hpp"
#include "core/collision_spec.hpp"
#include "core/material.hpp"
#include "state/box.hpp"
#include "state/particles.hpp"

namespace dustsim {


// Seeds of the random pieces, derived from the master seed (recorded in results);
// a non-zero rotation_seed replaces the derived rotation seed, so that a study
// can vary the rotations of one pair of clusters alone.
struct CollisionSeeds {
  std::uint64_t cluster_a, cluster_b, rotation;
  static CollisionSeeds from(std::uint64_t master, std::uint64_t rotation_seed = 0);
};

struct ClusterInfo {
  ClusterStructure structure;  // as grown (or read), before rotation
  double cluster_radius = 0.0; // R: the fixed radius it grew in ("random"), R_c = sqrt(5/3) R_gyr (the
                               // other kinds), or its file's (read) [m]
  int max_probe_count = 0;     // growth cap used (0 if read from a file)
  std::string source;          // "grown" or the file name
};

struct CollisionSetup {
  Particles particles;               // cluster A (origin 0) then B (origin 1)
  Box box{5e-4};                     // collision.box, or for an open box the room needed if larger
  double room_needed = 0.0;          // 2 (r_a + r_b) + s: room_to_collide [m]
  std::array<ClusterInfo, 2> clusters;
  CollisionSeeds seeds{};
  double cluster_radius = 0.0;       // (R_a + R_b) / 2, the clusters' fixed radii [m]
  double impact_offset = 0.0;        // b = (b/R) cluster_radius [m]
};

// Clusters grown with bonds at `law`'s resting overlap (the reference law's by default).
CollisionSetup set_up_collision(const Material& mat, const CollisionSpec& spec,
                                const ModelSettings& law = ModelSettings{});

// Two partners of masses m_a, m_b [kg] whose difference a - b is d, placed
// about their centre of mass (m_a a + m_b b = 0): a = +d m_b / (m_a + m_b),
// b = -d m_a / (m_a + m_b); +-d/2 for equal masses. The velocities along x
// (d = v, the relative speed [m/s]: total momentum zero) and a's position
// along x (d = -s, the separation of the centres [m]).
struct CentreOfMassSplit {
  double a = 0.0, b = 0.0;
};
CentreOfMassSplit centre_of_mass_split(double d, double m_a, double m_b);

// The side a box needs to hold partners of bounding radii r_a, r_b [m] whose
// centres start s [m] apart along x: L > 2 (r_a + r_b) + s. The pair spans
// r_a + s + r_b along x, and the rest of the box, more than r_a + r_b, keeps
// either partner out of reach of the other's periodic image at the start
// (docs/collision.md, "Room to collide").
double room_to_collide(double r_a, double r_b, double s);

// The box of the collision: collision.box if it leaves the room needed. Else,
// periodic: an InputError naming collision.box, its value and the room needed;
// open: enlarged to the room needed (the box is then only the region kept).
Box collision_box(const CollisionSpec& spec, double r_a, double r_b, double s);

// The smallest shift s along +x such that cluster b, moved by s, is nowhere
// closer than `gap` to touching cluster a (surface to surface), given that b's
// grains are offset from a's in y and z as they are. Used to start "just out of contact".
double separation_for_contact(const Particles& a, const Particles& b, double gap);

}  // namespace dustsim
