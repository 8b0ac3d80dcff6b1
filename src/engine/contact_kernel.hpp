#pragma once
// The contact law of SPEC 2 for a block of listed pairs at once: the engine's
// hot loop, written so the compiler vectorizes it (no branches: every lane
// computes, a pair that does not overlap contributes exactly zero).
//
// ContactModel::evaluate (src/contact/) is the readable one-contact reference;
// this kernel computes the same law term by term and is tested against it to
// round-off (tests/unit/test_contact_kernel.cpp). Where it differs in form:
//   - it multiplies by 1/d instead of dividing three times;
//   - a capped resistance -min(eta |u|, cap) u/|u| is written -min(eta, cap/|u|) u,
//     with |u| floored at the smallest normal double so u = 0 gives 0, not 0/0;
//   - like grains (one radius, mass, inertia: the usual case) use pair constants
//     computed once instead of per pair (UniformPair).
#include <cstddef>
#include <cstdint>
#include <optional>

#include "contact/contact_model.hpp"
#include "engine/particles.hpp"

namespace dustsim {

// Pairs per block: a multiple of every vector width, small enough that a
// block's inputs and results stay in L1.
inline constexpr int kPairBlock = 64;

// The per-grain arrays the kernel reads. Positions, velocities and spins are
// Vec3 arrays read as x0 y0 z0 x1 ... (Vec3 is three packed doubles).
struct GrainArrays {
  const double* position;
  const double* velocity;
  const double* spin;
  const double* radius;
  const double* inv_mass;
  const double* inv_inertia;

  static GrainArrays of(const Particles& p);
};

// ContactModel's parameters, flattened to the factors the kernel multiplies by.
struct KernelConstants {
  double hertz;            // 4/3 M [Pa]
  double damping_time;     // A [s]
  double repulsion_floor;  // f_rep = max(f_rep, this): 0 to clip at zero, else -infinity
  double adhesion_per_radius;  // f_adh / R_red = 4 pi gamma [N/m]
  double adhesion_on;      // 1 or 0: f_adh enters the normal force
  double friction_on;      // 1 or 0: sliding, rolling, twisting
  double sliding_cap_per_area;  // f_slide / a^2 = 1/2 G pi [Pa]
  double sliding_rate;     // eta_t / m_pair [1/s]
  double rolling_cap_per_adhesion;  // D_r / f_adh = 2 xi [m]
  double rolling_rate;     // eta_r / I_pair [1/s]
  double twisting_cap_per_volume;   // D_t / a^3 = G / (3 pi) [Pa]
  double twisting_rate;    // eta_tw / I_pair [1/s]

  static KernelConstants of(const ContactModel& model);
};

// Pair constants shared by every pair when all grains are alike.
struct UniformPair {
  double radius;          // R [m]
  double reach;           // 2R: contact when d < reach [m]
  double reduced_radius;  // R/2 [m]
  double mass;            // 2 m_i m_j / (m_i + m_j) = m [kg]
  double inertia;         // I [kg m^2]

  // The constants if every grain has the same radius, mass and inertia.
  static std::optional<UniformPair> detect(const Particles& p);
};

// What the pairs of one block do to their grains, one lane per pair (structure
// of arrays): the force on i (on j it is minus that) and the torques on i and j.
struct BlockForces {
  alignas(64) double fx[kPairBlock], fy[kPairBlock], fz[kPairBlock];
  alignas(64) double tix[kPairBlock], tiy[kPairBlock], tiz[kPairBlock];
  alignas(64) double tjx[kPairBlock], tjy[kPairBlock], tjz[kPairBlock];
  int contacts;  // real lanes that overlap
};

// Evaluates kPairBlock pairs (pair_i[k], pair_j[k]): every lane is computed (pad
// unused ones with a valid pair); out.contacts counts overlapping pairs among the
// first `lanes`. `uniform` may be null (grains differ: per-pair constants).
void evaluate_pair_block(const GrainArrays& grains, const KernelConstants& constants, const UniformPair* uniform,
                         const std::uint32_t* pair_i, const std::uint32_t* pair_j, int lanes, BlockForces& out);

}  // namespace dustsim
