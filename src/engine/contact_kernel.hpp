#pragma once
// The contact law for blocks of contacts at once: the engine's hot loop, in two
// passes per block: a scalar pass walks the listed pairs and gathers the
// touching ones with their inputs into contiguous arrays, then an arithmetic
// pass without branches evaluates the law of src/contact/ (ContactModel::evaluate,
// the same inline functions the one-contact path calls) lane by lane, vectorized
// by the compiler. The kernel only arranges data and lanes; its results match
// the one-contact path (tests/unit/test_contact_kernel.cpp). Like grains (one
// radius, mass, inertia: the usual case) use pair constants computed once
// instead of per pair (UniformPair).
#include <cstddef>
#include <cstdint>
#include <optional>

#include "contact/contact_law.hpp"
#include "contact/contact_model.hpp"
#include "contact/dissipation.hpp"
#include "state/particles.hpp"

namespace dustsim {

// Contacts per block: a multiple of every vector width, small enough that a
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

// Pair constants shared by every pair when all grains are alike.
struct UniformPair {
  PairRadii radii;      // R, R; reach 2R; R_red = R/2
  PairInertia inertia;  // m_pair = m, I_pair = I

  // The constants if every grain has the same radius, mass and inertia.
  static std::optional<UniformPair> detect(const Particles& p);
};

// Touching pairs gathered from a pair list, with the per-pair inputs of the
// contact law in contiguous arrays (structure of arrays): the arithmetic loop
// then reads only unit-stride data and vectorizes without gather instructions
// (which g++ 12 does not emit for it), and spends no lanes on pairs apart.
struct ContactBlock {
  int count = 0;  // touching pairs in the block
  alignas(64) std::uint32_t i[kPairBlock], j[kPairBlock];
  alignas(64) std::uint32_t pair[kPairBlock];  // each contact's index k in the pair list
  alignas(64) std::uint32_t slot[kPairBlock];  // its history slot (a law with pair state only)
  alignas(64) double dx[kPairBlock], dy[kPairBlock], dz[kPairBlock];     // x_i - x_j [m]
  alignas(64) double dvx[kPairBlock], dvy[kPairBlock], dvz[kPairBlock];  // v_i - v_j [m/s]
  alignas(64) double wix[kPairBlock], wiy[kPairBlock], wiz[kPairBlock];  // w_i [rad/s]
  alignas(64) double wjx[kPairBlock], wjy[kPairBlock], wjz[kPairBlock];  // w_j [rad/s]
  // Unlike grains only: the radii and the pair's m_pair, I_pair (PairInertia).
  alignas(64) double ri[kPairBlock], rj[kPairBlock], mass[kPairBlock], inertia[kPairBlock];
};

// What the contacts of one block do to their grains, one lane per contact: the
// force on i (on j it is minus that) and the torques on i and j.
struct BlockForces {
  alignas(64) double fx[kPairBlock], fy[kPairBlock], fz[kPairBlock];
  alignas(64) double tix[kPairBlock], tiy[kPairBlock], tiz[kPairBlock];
  alignas(64) double tjx[kPairBlock], tjy[kPairBlock], tjz[kPairBlock];
};

// The loss rates (ContactModel::LossRates) of one block's contacts [W].
struct BlockLosses {
  alignas(64) double damping[kPairBlock], sliding[kPairBlock], rolling[kPairBlock], twisting[kPairBlock];
};

// Examines pairs (pair_i[k], pair_j[k]) for k = next, next + 1, ... < end and
// gathers those that overlap (centre distance < R_i + R_j) into `block` until it
// holds kPairBlock of them or the pairs run out; returns the first k not examined.
// `uniform` may be null (grains differ: per-pair constants).
std::size_t gather_contacts(const GrainArrays& grains, const UniformPair* uniform, const std::uint32_t* pair_i,
                            const std::uint32_t* pair_j, std::size_t next, std::size_t end, ContactBlock& block);

// A history slot's flag bits: the contact is formed; its evaluation this step
// left losses for the step's booking.
inline constexpr unsigned char kSlotFormed = 1, kSlotLossPending = 2;

// The history slots of a pair list, for a law with per-pair state
// (engine/pair_history.hpp): pair k's slot is index[k], or base + k when
// index is null; flags[slot] & kSlotFormed says its contact is formed.
struct PairSlots {
  const unsigned char* flags;
  const std::uint32_t* index;
  std::size_t base;

  std::uint32_t of(std::size_t k) const { return index ? index[k] : static_cast<std::uint32_t>(base + k); }
};

// The same for a law with per-pair state: a pair is gathered while its
// grains overlap or its contact is formed (it may hold apart), with its slot.
std::size_t gather_contacts(const GrainArrays& grains, const UniformPair* uniform, const std::uint32_t* pair_i,
                            const std::uint32_t* pair_j, std::size_t next, std::size_t end, const PairSlots& slots,
                            ContactBlock& block);

// Lane k's geometry: the separation and radii of `in`, the relative velocity
// and spins of `motion` (the same block, or the same pairs gathered from
// other velocities).
inline ContactGeometry block_geometry(const ContactBlock& in, const ContactBlock& motion, const PairRadii& radii,
                                      int k) {
  const Vec3 d{in.dx[k], in.dy[k], in.dz[k]};
  return make_contact_geometry(d, norm(d), radii, {motion.dvx[k], motion.dvy[k], motion.dvz[k]},
                               {motion.wix[k], motion.wiy[k], motion.wiz[k]},
                               {motion.wjx[k], motion.wjy[k], motion.wjz[k]});
}

// Lane k's pair constants: those of like grains, or the block's.
template <bool Uniform>
inline PairRadii lane_radii(const UniformPair& u, const ContactBlock& in, int k) {
  return Uniform ? u.radii : PairRadii::of(in.ri[k], in.rj[k]);
}

template <bool Uniform>
inline PairInertia lane_inertia(const UniformPair& u, const ContactBlock& in, int k) {
  return Uniform ? u.inertia : PairInertia{in.mass[k], in.inertia[k]};
}

// Lane k's results.
inline void store_lane(BlockForces& out, int k, const ContactForces& f) {
  out.fx[k] = f.force_i.x;
  out.fy[k] = f.force_i.y;
  out.fz[k] = f.force_i.z;
  out.tix[k] = f.torque_i.x;
  out.tiy[k] = f.torque_i.y;
  out.tiz[k] = f.torque_i.z;
  out.tjx[k] = f.torque_j.x;
  out.tjy[k] = f.torque_j.y;
  out.tjz[k] = f.torque_j.z;
}

// Pads the block's inputs to whole vectors: lanes count .. the next multiple
// of 8 repeat lane 0 (computed, not meaningful); returns that multiple.
int pad_block(ContactBlock& block, bool uniform);

// Lane k of a law with per-pair state, in its own function so that the
// law's aggregates (geometry, forces) are ordinary locals that the compiler
// splits into scalars once inlined (declared inside the simd loop they would
// become per-lane arrays).
template <bool Uniform, class Law, class Lanes, class Constants>
inline void evaluate_state_lane(const Law& law, const UniformPair& u, const Constants& uniform_constants,
                                const ContactBlock& __restrict in, Lanes& __restrict lanes, double dt,
                                BlockForces& __restrict out, int k) {
  const PairRadii radii = lane_radii<Uniform>(u, in, k);
  const ContactGeometry g = block_geometry(in, in, radii, k);
  if constexpr (Uniform) {
    store_lane(out, k, law.evaluate_lane(g, uniform_constants, dt, lanes, k));
  } else {
    store_lane(out, k, law.evaluate_lane(g, law.pair_constants(radii.reduced_radius), dt, lanes, k));
  }
}

// Flattened: every call inside (the law's lane and the inline functions it
// calls) is inlined, which the simd loop needs to vectorize.
template <bool Uniform, class Law, class Lanes>
[[gnu::flatten]] void evaluate_state_lanes(const Law& model, const UniformPair& uniform, const ContactBlock& in, Lanes& lanes,
                          int count, double dt, BlockForces& out) {
  // The law's constants in locals: the compiler then knows the stores to the
  // lanes and to `out` cannot change them, and vectorizes.
  const Law law = model;
  const UniformPair u = uniform;
  const auto constants = law.pair_constants(u.radii.reduced_radius);
#pragma omp simd
  for (int k = 0; k < count; ++k) evaluate_state_lane<Uniform>(law, u, constants, in, lanes, dt, out, k);
}

// Loads each of the block's contacts from its slot into a lane (formed as
// its flag says, or every one where flags is null) and pads the block and
// the lanes to whole vectors (pad_block); returns the lanes to evaluate.
template <class State, class Lanes>
int load_lanes(ContactBlock& in, const State* states, const unsigned char* flags, bool uniform, Lanes& lanes) {
  for (int k = 0; k < in.count; ++k)
    lanes.load(k, states[in.slot[k]], flags == nullptr || (flags[in.slot[k]] & kSlotFormed) != 0);
  const int padded = pad_block(in, uniform);
  for (int k = in.count; k < padded; ++k) lanes.copy(0, k);
  return padded;
}

// A law with per-pair state for the block's contacts: each contact's slot
// (its flag and state; `flags`, `states` indexed by slot; one writer per
// slot: the pair's evaluator) loaded into a lane of `lanes` (the law's
// structure of arrays), every lane evaluated without branches
// (Law::evaluate_lane, vectorized), the lanes stored back. With
// `books_losses` the slots also keep what the step's booking reads (the
// evaluation's losses and damping force) and get kSlotLossPending in their
// flags (the booking clears it); without, the motion is the same, bit for bit.
// Returns the contacts still formed after the evaluation. `dt`: the time
// since the last evaluation. Pads `in` (pad_block).
template <class Law>
int evaluate_with_state(const Law& law, const UniformPair* uniform, ContactBlock& in, unsigned char* flags,
                        typename Law::PairState* states, double dt, typename Law::template Lanes<kPairBlock>& lanes,
                        BlockForces& out, bool books_losses = true) {
  if (in.count == 0) return 0;
  const int padded = load_lanes(in, states, flags, uniform != nullptr, lanes);
  if (uniform) evaluate_state_lanes<true>(law, *uniform, in, lanes, padded, dt, out);
  else evaluate_state_lanes<false>(law, UniformPair{}, in, lanes, padded, dt, out);
  int held = 0;
  const unsigned char pending = books_losses ? kSlotLossPending : 0;
  for (int k = 0; k < in.count; ++k) {
    const std::uint32_t s = in.slot[k];
    const bool formed = lanes.store(k, states[s], books_losses);
    flags[s] = static_cast<unsigned char>((formed ? kSlotFormed : 0) | pending);
    held += formed ? 1 : 0;
  }
  return held;
}

template <bool Uniform, class Law, class Lanes, class Constants>
inline void work_lost_lane(const Law& law, const UniformPair& u, const Constants& uniform_constants,
                           const ContactBlock& __restrict in, const Lanes& __restrict lanes, double dt,
                           BlockLosses& __restrict out, int k) {
  const PairRadii radii = lane_radii<Uniform>(u, in, k);
  const ContactGeometry g = block_geometry(in, in, radii, k);
  Dissipation lost;
  if constexpr (Uniform) lost = law.work_lost_lane(g, uniform_constants, dt, lanes, k);
  else lost = law.work_lost_lane(g, law.pair_constants(radii.reduced_radius), dt, lanes, k);
  out.damping[k] = lost.damping;
  out.sliding[k] = lost.sliding;
  out.rolling[k] = lost.rolling;
  out.twisting[k] = lost.twisting;
}

// Flattened, as evaluate_state_lanes.
template <bool Uniform, class Law, class Lanes>
[[gnu::flatten]] void work_lost_lanes(const Law& model, const UniformPair& uniform, const ContactBlock& in,
                                      const Lanes& lanes, int count, double dt, BlockLosses& out) {
  const Law law = model;
  const UniformPair u = uniform;
  const auto constants = law.pair_constants(u.radii.reduced_radius);
#pragma omp simd
  for (int k = 0; k < count; ++k) work_lost_lane<Uniform>(law, u, constants, in, lanes, dt, out, k);
}

// The rest of a step's losses (Law::work_lost_lane) of the block's formed
// contacts, gathered at the full-step velocities with their slots: each
// slot's state loaded into a lane, every lane evaluated (vectorized), their
// sum in lane order. Pads `in` (pad_block).
template <class Law>
Dissipation work_lost_with_state(const Law& law, const UniformPair* uniform, ContactBlock& in,
                                 const typename Law::PairState* states, double dt,
                                 typename Law::template Lanes<kPairBlock>& lanes) {
  if (in.count == 0) return {};
  const int padded = load_lanes(in, states, static_cast<const unsigned char*>(nullptr), uniform != nullptr, lanes);
  BlockLosses out;
  if (uniform) work_lost_lanes<true>(law, *uniform, in, lanes, padded, dt, out);
  else work_lost_lanes<false>(law, UniformPair{}, in, lanes, padded, dt, out);
  Dissipation sum;
  for (int k = 0; k < in.count; ++k) {
    sum.damping += out.damping[k];
    sum.sliding += out.sliding[k];
    sum.rolling += out.rolling[k];
    sum.twisting += out.twisting[k];
  }
  return sum;
}

// The contact law for the block's block.count contacts (lanes up to the next
// multiple of 8 are padded in `block` and computed, not meaningful).
void evaluate_contacts(const ContactModel& model, const UniformPair* uniform, ContactBlock& block, BlockForces& out);

// The loss rates of a block's contacts: `half` gathered from the step's
// velocities (those the forces saw), `full` the same pairs gathered from the
// full-step velocities (docs/model.md, "Energy by mechanism").
void evaluate_losses(const ContactModel& model, const UniformPair* uniform, ContactBlock& half,
                     ContactBlock& full, BlockLosses& out);

}  // namespace dustsim
