#include "engine/contact_kernel.hpp"

#include <algorithm>

namespace dustsim {

GrainArrays GrainArrays::of(const Particles& p) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "the kernel reads Vec3 arrays as packed doubles");
  return {&p.position.data()->x, &p.velocity.data()->x, &p.spin.data()->x,
          p.radius.data(),       p.inv_mass.data(),       p.inv_inertia.data()};
}

std::optional<UniformPair> UniformPair::detect(const Particles& p) {
  if (p.size() == 0) return std::nullopt;
  const double r = p.radius[0], im = p.inv_mass[0], ii = p.inv_inertia[0];
  for (std::size_t k = 1; k < p.size(); ++k)
    if (p.radius[k] != r || p.inv_mass[k] != im || p.inv_inertia[k] != ii) return std::nullopt;
  // The same expressions as for unlike grains, so both paths give the same bits.
  return UniformPair{PairRadii::of(r, r), PairInertia::of(im, im, ii, ii)};
}

namespace {

// Pairs between a prefetch and its use: about a memory latency of gather work
// (chosen by measurement at 2 x 250,000 grains: docs/performance.md).
constexpr std::size_t kPrefetchAhead = 32;

// With `History` (a law with pair state), a pair also counts while its slot's
// contact is formed, and its slot goes with it.
template <bool Uniform, bool History>
std::size_t gather(const GrainArrays& g, const UniformPair& u, const std::uint32_t* __restrict pair_i,
                   const std::uint32_t* __restrict pair_j, std::size_t next, std::size_t end,
                   [[maybe_unused]] const PairSlots& slots, ContactBlock& __restrict in) {
  const double* __restrict x = g.position;
  const double* __restrict v = g.velocity;
  const double* __restrict w = g.spin;
  int m = 0;
  // Every pair is written to slot m; only a touching one advances m (no branch).
  for (; next < end && m < kPairBlock; ++next) {
    const std::uint32_t a = pair_i[next], b = pair_j[next];
    // Partner j of a pair kPrefetchAhead places on: in a large cluster it is often
    // far away in memory (where the space-filling curve jumps); ask for its lines now.
    // A 24-byte record straddles two 64-byte lines for one grain in four (offsets
    // 48 and 56 mod 64): its first and its last double, both asked for
    // (docs/performance.md).
    const std::size_t ahead = 3 * std::size_t{pair_j[std::min(next + kPrefetchAhead, end - 1)]};
    for (const double* array : {x, v, w}) {
      __builtin_prefetch(array + ahead);
      __builtin_prefetch(array + ahead + 2);
    }
    const std::size_t i = 3 * std::size_t{a}, j = 3 * std::size_t{b};
    const double dx = x[i] - x[j], dy = x[i + 1] - x[j + 1], dz = x[i + 2] - x[j + 2];
    double reach;
    if constexpr (Uniform) {
      reach = u.radii.reach;
    } else {
      in.ri[m] = g.radius[a];
      in.rj[m] = g.radius[b];
      reach = in.ri[m] + in.rj[m];
      const PairInertia pair = PairInertia::of(g.inv_mass[a], g.inv_mass[b], g.inv_inertia[a], g.inv_inertia[b]);
      in.mass[m] = pair.mass;
      in.inertia[m] = pair.inertia;
    }
    in.i[m] = a;
    in.j[m] = b;
    in.pair[m] = static_cast<std::uint32_t>(next);
    in.dx[m] = dx;
    in.dy[m] = dy;
    in.dz[m] = dz;
    in.dvx[m] = v[i] - v[j];
    in.dvy[m] = v[i + 1] - v[j + 1];
    in.dvz[m] = v[i + 2] - v[j + 2];
    in.wix[m] = w[i];
    in.wiy[m] = w[i + 1];
    in.wiz[m] = w[i + 2];
    in.wjx[m] = w[j];
    in.wjy[m] = w[j + 1];
    in.wjz[m] = w[j + 2];
    if constexpr (History) {
      const std::uint32_t slot = slots.of(next);
      in.slot[m] = slot;
      m += dx * dx + dy * dy + dz * dz < reach * reach || (slots.flags[slot] & kSlotFormed) ? 1 : 0;
    } else {
      m += dx * dx + dy * dy + dz * dz < reach * reach ? 1 : 0;
    }
  }
  in.count = m;
  return next;
}

// Copies lane `from` of every input array the law reads to lane `to`.
template <bool Uniform>
void copy_lane(ContactBlock& in, int from, int to) {
  for (double* a : {in.dx, in.dy, in.dz, in.dvx, in.dvy, in.dvz, in.wix, in.wiy, in.wiz, in.wjx, in.wjy, in.wjz})
    a[to] = a[from];
  if constexpr (!Uniform)
    for (double* a : {in.ri, in.rj, in.mass, in.inertia}) a[to] = a[from];
}

// The law for lane k of the block. Its own function, so that its aggregates
// (geometry, forces) are ordinary locals that the compiler splits into scalars
// once inlined; declared inside the simd loop they would become per-lane arrays.
template <bool Uniform>
inline void evaluate_lane(const ContactModel& law, const UniformPair& u, ContactBlock& __restrict in,
                          BlockForces& __restrict out, int k) {
  const ContactGeometry g = block_geometry(in, in, lane_radii<Uniform>(u, in, k), k);
  store_lane(out, k, law.evaluate(g, lane_inertia<Uniform>(u, in, k)));
}

template <bool Uniform>
void evaluate(const ContactModel& model, const UniformPair& uniform, ContactBlock& __restrict in,
              BlockForces& __restrict out) {
  if (in.count == 0) return;
  // Whole vectors: the lanes up to the next multiple of 8 repeat lane 0.
  const int lanes = (in.count + 7) / 8 * 8;
  for (int k = in.count; k < lanes; ++k) copy_lane<Uniform>(in, 0, k);
  // The law's constants in locals: the compiler then knows the stores to `out`
  // cannot change them, and vectorizes.
  const ContactModel law = model;
  const UniformPair u = uniform;
#pragma omp simd
  for (int k = 0; k < lanes; ++k) evaluate_lane<Uniform>(law, u, in, out, k);
}

template <bool Uniform>
inline void loss_lane(const ContactModel& law, const UniformPair& u, ContactBlock& __restrict half,
                      ContactBlock& __restrict full, BlockLosses& __restrict out, int k) {
  const PairRadii radii = lane_radii<Uniform>(u, half, k);
  const ContactModel::LossRates r = law.loss_rates(block_geometry(half, half, radii, k),
                                                   lane_inertia<Uniform>(u, half, k), block_geometry(half, full, radii, k));
  out.damping[k] = r.damping;
  out.sliding[k] = r.sliding;
  out.rolling[k] = r.rolling;
  out.twisting[k] = r.twisting;
}

template <bool Uniform>
void losses(const ContactModel& model, const UniformPair& uniform, ContactBlock& __restrict half,
            ContactBlock& __restrict full, BlockLosses& __restrict out) {
  if (half.count == 0) return;
  const int lanes = (half.count + 7) / 8 * 8;
  for (int k = half.count; k < lanes; ++k) {
    copy_lane<Uniform>(half, 0, k);
    copy_lane<Uniform>(full, 0, k);
  }
  const ContactModel law = model;
  const UniformPair u = uniform;
#pragma omp simd
  for (int k = 0; k < lanes; ++k) loss_lane<Uniform>(law, u, half, full, out, k);
}

}  // namespace

std::size_t gather_contacts(const GrainArrays& grains, const UniformPair* uniform, const std::uint32_t* pair_i,
                            const std::uint32_t* pair_j, std::size_t next, std::size_t end, ContactBlock& block) {
  const PairSlots none{nullptr, nullptr, 0};
  return uniform ? gather<true, false>(grains, *uniform, pair_i, pair_j, next, end, none, block)
                 : gather<false, false>(grains, UniformPair{}, pair_i, pair_j, next, end, none, block);
}

std::size_t gather_contacts(const GrainArrays& grains, const UniformPair* uniform, const std::uint32_t* pair_i,
                            const std::uint32_t* pair_j, std::size_t next, std::size_t end, const PairSlots& slots,
                            ContactBlock& block) {
  return uniform ? gather<true, true>(grains, *uniform, pair_i, pair_j, next, end, slots, block)
                 : gather<false, true>(grains, UniformPair{}, pair_i, pair_j, next, end, slots, block);
}

int pad_block(ContactBlock& block, bool uniform) {
  const int lanes = (block.count + 7) / 8 * 8;
  for (int k = block.count; k < lanes; ++k) {
    if (uniform) copy_lane<true>(block, 0, k);
    else copy_lane<false>(block, 0, k);
  }
  return lanes;
}

void evaluate_losses(const ContactModel& model, const UniformPair* uniform, ContactBlock& half, ContactBlock& full,
                     BlockLosses& out) {
  if (uniform) losses<true>(model, *uniform, half, full, out);
  else losses<false>(model, UniformPair{}, half, full, out);
}

void evaluate_contacts(const ContactModel& model, const UniformPair* uniform, ContactBlock& block, BlockForces& out) {
  if (uniform) evaluate<true>(model, *uniform, block, out);
  else evaluate<false>(model, UniformPair{}, block, out);
}

}  // namespace dustsim
