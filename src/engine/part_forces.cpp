#include "engine/part_forces.hpp"

#include <algorithm>
#include <cmath>

#include "contact/contact_laws.hpp"

namespace dustsim {

namespace {

// The slots of pair list `pairs` for a law with per-pair state: pair k's is
// index[k], or base + k.
template <class Law>
PairSlots slots_of(const LawStep<Law>& law, const std::uint32_t* index, std::size_t base) {
  if constexpr (keeps_pair_state<Law>) return {law.history.flags(), index, base};
  else return {nullptr, index, base};
}

// A law's per-pair state for a block's lanes (none for a law without state).
template <class Law, bool = keeps_pair_state<Law>>
struct LawLanesOf {
  using type = NoPairState;
};
template <class Law>
struct LawLanesOf<Law, true> {
  using type = typename Law::template Lanes<kPairBlock>;
};
template <class Law>
using LawLanes = typename LawLanesOf<Law>::type;

// Evaluates the touching pairs among (i[k], j[k]), k in [begin, end), block by
// block and hands each to write(block, forces, lane); returns the contacts
// after the evaluation (for a law without state, the pairs that touch; with
// state, the formed contacts that still hold). A law with state gathers the
// formed contacts too, and advances each one's slot (`slots`).
template <class Law, class Write>
std::size_t each_contact(const GrainArrays& grains, const UniformPair* uniform, const LawStep<Law>& law,
                         const std::uint32_t* i, const std::uint32_t* j, std::size_t begin, std::size_t end,
                         [[maybe_unused]] const PairSlots& slots, Write&& write) {
  ContactBlock in;
  BlockForces b;
  std::size_t contacts = 0;
  [[maybe_unused]] LawLanes<Law> lanes;
  for (std::size_t next = begin; next < end;) {
    if constexpr (keeps_pair_state<Law>) {
      next = gather_contacts(grains, uniform, i, j, next, end, slots, in);
      contacts += static_cast<std::size_t>(evaluate_with_state(law.law, uniform, in, law.history.flags(),
                                                               law.history.states(), law.dt, lanes, b,
                                                               law.books_losses));
    } else {
      next = gather_contacts(grains, uniform, i, j, next, end, in);
      evaluate_contacts(law.law, uniform, in, b);
      contacts += static_cast<std::size_t>(in.count);
    }
    for (int k = 0; k < in.count; ++k) write(in, b, k);
  }
  return contacts;
}

// The geometry of a pair across the periodic boundary, d = x_i - x_j - shift,
// with velocities and spins from `v`, `w`.
ContactGeometry periodic_geometry(const Particles& p, const PeriodicPair& q, const Vec3& d, double distance,
                                  const Vec3* v, const Vec3* w) {
  return make_contact_geometry(d, distance, p.radius[q.i], p.radius[q.j], v[q.i], v[q.j], w[q.i], w[q.j]);
}

PairInertia inertia_of(const Particles& p, std::uint32_t i, std::uint32_t j) {
  return PairInertia::of(p.inv_mass[i], p.inv_mass[j], p.inv_inertia[i], p.inv_inertia[j]);
}

// Appends grains i and j with separation d (x_i - x_j, shifted across the
// periodic boundary) and velocities and spins from v, w to the block as
// gather_contacts would (the radii and pair inertia for grains that differ).
void add_lane(ContactBlock& in, const Particles& p, const Vec3* v, const Vec3* w, std::uint32_t i, std::uint32_t j,
              const Vec3& d, bool unlike) {
  const int m = in.count++;
  in.i[m] = i;
  in.j[m] = j;
  in.dx[m] = d.x;
  in.dy[m] = d.y;
  in.dz[m] = d.z;
  const Vec3 dv = v[i] - v[j];
  in.dvx[m] = dv.x;
  in.dvy[m] = dv.y;
  in.dvz[m] = dv.z;
  in.wix[m] = w[i].x;
  in.wiy[m] = w[i].y;
  in.wiz[m] = w[i].z;
  in.wjx[m] = w[j].x;
  in.wjy[m] = w[j].y;
  in.wjz[m] = w[j].z;
  if (unlike) {
    in.ri[m] = p.radius[i];
    in.rj[m] = p.radius[j];
    const PairInertia pair = inertia_of(p, i, j);
    in.mass[m] = pair.mass;
    in.inertia[m] = pair.inertia;
  }
}

}  // namespace

void PartForces::build(const VerletList& list, const Box& box, const Particles& p, int threads) {
  schedule_.build(list, list.reference_positions(), box);
  cross_.assign(schedule_.cross_slots(), CrossShare{});
  std::size_t largest_part = 0;
  periodic_pairs_ = 0;
  for (int t = 0; t < schedule_.parts(); ++t) {
    largest_part = std::max(largest_part, schedule_.part(t).last_grain - schedule_.part(t).first_grain);
    for (const PeriodicPair& q : schedule_.part(t).periodic) periodic_pairs_ += q.write_i ? 1 : 0;
  }
  // One part's worth for each thread.
  scratch_stride_ = largest_part;
  const std::size_t slices = static_cast<std::size_t>(std::max(threads, 1));
  scratch_force_.assign(slices * largest_part, Vec3{});
  scratch_torque_.assign(slices * largest_part, Vec3{});
  uniform_ = UniformPair::detect(p);
  full_velocity_.resize(p.size());
  full_spin_.resize(p.size());
  periodic_result_.assign(periodic_pairs_, ContactForces{});
  periodic_contact_.assign(periodic_pairs_, 0);
}

void PartForces::prepare_full_step(int t, const Particles& p, double dt) {
  const ForcePart& part = schedule_.part(t);
  const double half_dt = 0.5 * dt;
  for (std::size_t g = part.first_grain; g < part.last_grain; ++g) {
    full_velocity_[g] = p.velocity[g] + (half_dt * p.inv_mass[g]) * p.force[g];
    full_spin_[g] = p.spin[g] + (half_dt * p.inv_inertia[g]) * p.torque[g];
  }
}

template <class Law>
void PartForces::book_losses(int t, const Particles& p, const LawStep<Law>& law, Dissipation& lost) const {
  if constexpr (keeps_pair_state<Law>) {
    book_stateful(t, p, law, lost);
    return;
  } else {
    const ForcePart& part = schedule_.part(t);
    const UniformPair* uniform = uniform_ ? &*uniform_ : nullptr;
    const GrainArrays half = GrainArrays::of(p);
    GrainArrays full = half;
    full.velocity = &full_velocity_.data()->x;
    full.spin = &full_spin_.data()->x;
    typename Law::LossRates sum;
    const auto add = [&](const typename Law::LossRates& r) {
      sum.damping += r.damping;
      sum.sliding += r.sliding;
      sum.rolling += r.rolling;
      sum.twisting += r.twisting;
    };
    // In list order, block by block: the same pairs gathered twice, with the
    // step's and with the full-step velocities (the positions, and so the
    // touching pairs, are the same).
    ContactBlock a, b;
    BlockLosses out;
    for (const PairList* list : {&part.both, &part.own_i})
      for (std::size_t next = 0; next < list->size();) {
        const std::size_t after =
            gather_contacts(half, uniform, list->i.data(), list->j.data(), next, list->size(), a);
        gather_contacts(full, uniform, list->i.data(), list->j.data(), next, list->size(), b);
        next = after;
        evaluate_losses(law.law, uniform, a, b, out);
        for (int k = 0; k < a.count; ++k) add({out.damping[k], out.sliding[k], out.rolling[k], out.twisting[k]});
      }
    for (const PeriodicPair& q : part.periodic) {
      if (!q.write_i) continue;  // booked by the part owning i
      const Vec3 d = p.position[q.i] - p.position[q.j] - q.shift;
      const PairRadii radii = PairRadii::of(p.radius[q.i], p.radius[q.j]);
      const double d2 = norm2(d);
      if (!(d2 < radii.reach * radii.reach)) continue;
      const double distance = std::sqrt(d2);
      const ContactGeometry g = make_contact_geometry(d, distance, radii, p.velocity[q.i] - p.velocity[q.j],
                                                      p.spin[q.i], p.spin[q.j]);
      const ContactGeometry f = make_contact_geometry(d, distance, radii, full_velocity_[q.i] - full_velocity_[q.j],
                                                      full_spin_[q.i], full_spin_[q.j]);
      add(law.law.loss_rates(g, inertia_of(p, q.i, q.j), f));
    }
    const double dt = law.dt;
    lost.damping += dt * sum.damping;
    lost.sliding += dt * sum.sliding;
    lost.rolling += dt * sum.rolling;
    lost.twisting += dt * sum.twisting;
  }
}

template <class Law>
void PartForces::book_stateful(int t, const Particles& p, const LawStep<Law>& law, Dissipation& lost) const {
  const ForcePart& part = schedule_.part(t);
  unsigned char* flags = law.history.flags();
  typename Law::PairState* states = law.history.states();
  const UniformPair* uniform = uniform_ ? &*uniform_ : nullptr;
  // Slot s of pair (i, j) with separation d: what its evaluation lost, and
  // for a contact still formed the work of its loads at the full-step
  // velocities, kPairBlock contacts at a time.
  ContactBlock formed;
  formed.count = 0;
  LawLanes<Law> lanes;
  const auto work = [&] {
    lost += work_lost_with_state(law.law, uniform, formed, states, law.dt, lanes);
    formed.count = 0;
  };
  const auto book = [&](std::uint32_t s, std::uint32_t i, std::uint32_t j, const Vec3& d) {
    if (!(flags[s] & kSlotLossPending)) return;
    flags[s] = static_cast<unsigned char>(flags[s] & kSlotFormed);
    lost += states[s].lost;
    if (!(flags[s] & kSlotFormed)) return;
    add_lane(formed, p, full_velocity_.data(), full_spin_.data(), i, j, d, uniform == nullptr);
    formed.slot[formed.count - 1] = s;
    if (formed.count == kPairBlock) work();
  };
  const std::size_t both = law.history.both_first(t);
  for (std::size_t k = 0; k < part.both.size(); ++k)
    book(static_cast<std::uint32_t>(both + k), part.both.i[k], part.both.j[k],
         p.position[part.both.i[k]] - p.position[part.both.j[k]]);
  for (std::size_t k = 0; k < part.own_i.size(); ++k)
    book(static_cast<std::uint32_t>(part.first_cross + k), part.own_i.i[k], part.own_i.j[k],
         p.position[part.own_i.i[k]] - p.position[part.own_i.j[k]]);
  for (std::size_t k = 0; k < part.periodic.size(); ++k) {
    const PeriodicPair& q = part.periodic[k];
    if (q.write_i) book(law.history.periodic_slot(t, k), q.i, q.j, p.position[q.i] - p.position[q.j] - q.shift);
  }
  work();
}

void PartForces::complete(int t, ForceSlice out) const {
  const ForcePart& part = schedule_.part(t);
  for (std::size_t k = 0; k < part.incoming_grain.size(); ++k) {
    const CrossShare& share = cross_[part.incoming_slot[k]];
    const std::size_t g = part.incoming_grain[k] - part.first_grain;
    out.force[g] += share.force;
    out.torque[g] += share.torque;
  }
}

void PartForces::find_faces(const std::vector<int>& split) {
  if (split.size() <= 2) {  // one thread's run: no pairs between runs
    faces_.pairs.clear();
    faces_.slot.clear();
    return;
  }
  schedule_.find_faces(split, faces_);
  face_share_.resize(faces_.size());
  face_touching_.resize(faces_.size());
}

template <class Law>
void PartForces::evaluate_faces(std::size_t begin, std::size_t end, const Particles& p, const LawStep<Law>& law) {
  for (std::size_t f = begin; f < end; ++f) {
    face_touching_[f] = 0;
    cross_[faces_.slot[f]] = CrossShare{};  // pairs apart leave nothing
  }
  const UniformPair* uniform = uniform_ ? &*uniform_ : nullptr;
  // The same arithmetic as the sweep's own_i pairs (evaluate_listed): the same
  // bits. A face pair's history slot is its cross slot (pair_history.hpp).
  const auto write = [&](const ContactBlock& in, const BlockForces& b, int k) {
    const Vec3 force{b.fx[k], b.fy[k], b.fz[k]};
    // Evaluated (bit 0); a contact after (bit 1: a law with state sets it below).
    face_touching_[in.pair[k]] = keeps_pair_state<Law> ? 1 : 3;
    face_share_[in.pair[k]] = {force, Vec3{b.tix[k], b.tiy[k], b.tiz[k]}};
    cross_[faces_.slot[in.pair[k]]] = {-force, Vec3{b.tjx[k], b.tjy[k], b.tjz[k]}};
  };
  each_contact(GrainArrays::of(p), uniform, law, faces_.pairs.i.data(), faces_.pairs.j.data(), begin, end,
               slots_of(law, faces_.slot.data(), 0), write);
  if constexpr (keeps_pair_state<Law>)
    for (std::size_t f = begin; f < end; ++f)
      if (face_touching_[f] && law.history.formed(faces_.slot[f])) face_touching_[f] |= 2;
}

template <class Law>
void PartForces::evaluate_periodic_ahead(int t, const Particles& p, const LawStep<Law>& law) {
  if constexpr (keeps_pair_state<Law>) {
    // Through the same block evaluation as the listed pairs (the same bits
    // for the same pair): the part's periodic pairs that touch or are formed,
    // gathered with their shifted separations, kPairBlock at a time.
    const ForcePart& part = schedule_.part(t);
    unsigned char* flags = law.history.flags();
    const UniformPair* uniform = uniform_ ? &*uniform_ : nullptr;
    ContactBlock in;
    BlockForces b;
    LawLanes<Law> lanes;
    for (std::size_t k = 0; k < part.periodic.size();) {
      in.count = 0;
      for (; k < part.periodic.size() && in.count < kPairBlock; ++k) {
        const PeriodicPair& q = part.periodic[k];
        if (!q.write_i) continue;
        const std::uint32_t s = law.history.periodic_slot(t, k);
        const std::size_t r = s - law.history.periodic_first();
        periodic_result_[r] = ContactForces{};
        periodic_contact_[r] = 0;
        const Vec3 d = p.position[q.i] - p.position[q.j] - q.shift;
        const double reach = p.radius[q.i] + p.radius[q.j];
        if (!(norm2(d) < reach * reach) && !(flags[s] & kSlotFormed)) continue;
        add_lane(in, p, p.velocity.data(), p.spin.data(), q.i, q.j, d, uniform == nullptr);
        in.slot[in.count - 1] = s;
        in.pair[in.count - 1] = static_cast<std::uint32_t>(r);
      }
      evaluate_with_state(law.law, uniform, in, flags, law.history.states(), law.dt, lanes, b, law.books_losses);
      for (int m = 0; m < in.count; ++m) {
        periodic_result_[in.pair[m]] = {Vec3{b.fx[m], b.fy[m], b.fz[m]}, Vec3{b.tix[m], b.tiy[m], b.tiz[m]},
                                        Vec3{b.tjx[m], b.tjy[m], b.tjz[m]}};
        periodic_contact_[in.pair[m]] = (flags[in.slot[m]] & kSlotFormed) ? 1 : 0;
      }
    }
  }
}

// The additions to each grain come in a fixed order: pairs within the part,
// pairs into later parts (the face pairs' shares last among them, as the whole
// list would give them), then periodic pairs.
template <class Law>
std::size_t PartForces::evaluate(int t, const Particles& p, const LawStep<Law>& law, ForceSlice out,
                                 bool with_faces) {
  const ForcePart& part = schedule_.part(t);
  const std::size_t count = part.last_grain - part.first_grain;
  std::fill(out.force, out.force + count, Vec3{});
  std::fill(out.torque, out.torque + count, Vec3{});
  // own_i pairs from `cut` on are face pairs, evaluated before (evaluate_faces).
  const bool faces = with_faces && faces_.size() > 0;
  const std::size_t cut = faces ? faces_.cut[t] : part.own_i.size();
  std::size_t contacts = evaluate_listed(t, p, law, out, cut);
  if (faces) contacts += add_face_shares(t, out, cut);
  return contacts + evaluate_periodic(t, p, law, out);
}

template <class Law>
std::size_t PartForces::evaluate_listed(int t, const Particles& p, const LawStep<Law>& law, ForceSlice out,
                                        std::size_t cut) {
  const ForcePart& part = schedule_.part(t);
  const std::size_t first = part.first_grain;
  // Grain g of the part is entry g - first of `out`.
  Vec3* __restrict force = out.force;
  Vec3* __restrict torque = out.torque;
  CrossShare* cross = cross_.data() + part.first_cross;
  std::fill(cross, cross + cut, CrossShare{});  // pairs apart leave nothing
  const GrainArrays grains = GrainArrays::of(p);
  const UniformPair* uniform = uniform_ ? &*uniform_ : nullptr;
  std::size_t both_first = 0;
  if constexpr (keeps_pair_state<Law>) both_first = law.history.both_first(t);
  std::size_t contacts = each_contact(grains, uniform, law, part.both.i.data(), part.both.j.data(), 0,
                                      part.both.size(), slots_of(law, nullptr, both_first),
                                      [&](const ContactBlock& in, const BlockForces& b, int k) {
                                        const Vec3 f{b.fx[k], b.fy[k], b.fz[k]};
                                        force[in.i[k] - first] += f;
                                        force[in.j[k] - first] -= f;
                                        torque[in.i[k] - first] += Vec3{b.tix[k], b.tiy[k], b.tiz[k]};
                                        torque[in.j[k] - first] += Vec3{b.tjx[k], b.tjy[k], b.tjz[k]};
                                      });
  contacts += each_contact(grains, uniform, law, part.own_i.i.data(), part.own_i.j.data(), 0, cut,
                           slots_of(law, nullptr, part.first_cross),
                           [&](const ContactBlock& in, const BlockForces& b, int k) {
                             const Vec3 f{b.fx[k], b.fy[k], b.fz[k]};
                             force[in.i[k] - first] += f;
                             torque[in.i[k] - first] += Vec3{b.tix[k], b.tiy[k], b.tiz[k]};
                             cross[in.pair[k]] = {-f, Vec3{b.tjx[k], b.tjy[k], b.tjz[k]}};
                           });
  return contacts;
}

std::size_t PartForces::add_face_shares(int t, ForceSlice out, std::size_t cut) const {
  const ForcePart& part = schedule_.part(t);
  std::size_t contacts = 0;
  // In list order after the other own_i pairs: the additions the whole list
  // would make (a pair apart adds nothing, not even a zero).
  for (std::size_t k = cut; k < part.own_i.size(); ++k) {
    const std::size_t f = faces_.first[t] + (k - cut);
    if (!face_touching_[f]) continue;
    const CrossShare& share = face_share_[f];
    out.force[part.own_i.i[k] - part.first_grain] += share.force;
    out.torque[part.own_i.i[k] - part.first_grain] += share.torque;
    contacts += face_touching_[f] >> 1;
  }
  return contacts;
}

template <class Law>
std::size_t PartForces::evaluate_periodic(int t, const Particles& p, const LawStep<Law>& law,
                                          ForceSlice out) const {
  const ForcePart& part = schedule_.part(t);
  const std::size_t first = part.first_grain;
  std::size_t contacts = 0;
  for (std::size_t k = 0; k < part.periodic.size(); ++k) {
    const PeriodicPair& q = part.periodic[k];
    ContactForces f;
    if constexpr (keeps_pair_state<Law>) {
      // Evaluated before the sweep (evaluate_periodic_ahead).
      const std::size_t r = law.history.periodic_slot(t, k) - law.history.periodic_first();
      if (q.write_i) contacts += periodic_contact_[r];
      f = periodic_result_[r];
    } else {
      const Vec3 d = p.position[q.i] - p.position[q.j] - q.shift;
      const double reach = p.radius[q.i] + p.radius[q.j];
      const double d2 = norm2(d);
      if (d2 >= reach * reach) continue;
      if (q.write_i) ++contacts;
      f = law.law.evaluate(periodic_geometry(p, q, d, std::sqrt(d2), p.velocity.data(), p.spin.data()),
                           inertia_of(p, q.i, q.j));
    }
    if (q.write_i) {
      out.force[q.i - first] += f.force_i;
      out.torque[q.i - first] += f.torque_i;
    }
    if (q.write_j) {
      out.force[q.j - first] -= f.force_i;
      out.torque[q.j - first] += f.torque_j;
    }
  }
  return contacts;
}

// The pair path for every registered law.
#define DUSTSIM_PART_FORCES_FOR(Law)                                                                          \
  template std::size_t PartForces::evaluate<Law>(int, const Particles&, const LawStep<Law>&, ForceSlice, bool); \
  template void PartForces::evaluate_faces<Law>(std::size_t, std::size_t, const Particles&, const LawStep<Law>&); \
  template void PartForces::evaluate_periodic_ahead<Law>(int, const Particles&, const LawStep<Law>&);            \
  template void PartForces::book_losses<Law>(int, const Particles&, const LawStep<Law>&, Dissipation&) const;
DUSTSIM_CONTACT_LAWS(DUSTSIM_PART_FORCES_FOR)
#undef DUSTSIM_PART_FORCES_FOR

}  // namespace dustsim
