#pragma once
// The engine's store of per-pair state for a contact law that keeps one
// (contact/contact_law.hpp): one slot per listed pair of the force schedule,
// each with a flag byte (kSlotFormed, kSlotLossPending: contact_kernel.hpp)
// and the law's PairState.
//
// Slots follow the schedule (force_schedule.hpp): part t's own_i pair k has
// slot first_cross + k (its cross slot: face pairs find theirs through
// ThreadFaces::slot), its pair k within the part slot both_first(t) + k, and
// each pair across the periodic boundary one slot (periodic_slot(t, k)) for
// both of its copies. Every pair is evaluated by one part, or before the
// sweep as a face or periodic pair by one thread: each slot has one writer
// per step, whatever the thread count.
//
// States are kept by the grains' stable ids (Particles::id): at each new
// schedule (a rebuild, a re-sort, grains taken out) the formed contacts are
// carried to the slots of the same two grains, oriented as the new list
// lists them (PairState::swapped when the order flips). A formed contact the
// new list lacks is returned to the caller (it broke in the drift, or its
// grains left the run), never silently lost.
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

#include "contact/contact_law.hpp"
#include "engine/contact_kernel.hpp"
#include "engine/force_schedule.hpp"
#include "state/particles.hpp"

namespace dustsim {

// A formed contact as a checkpoint keeps it: its grains' ids, lower first,
// and its state as that pair (lower id as i) sees it.
template <class State>
struct PairEntry {
  std::uint32_t id_lo, id_hi;
  State contact;
};

template <class State>
class PairHistory {
 public:
  using Entry = PairEntry<State>;

  // The slots of a new schedule over `p`, the formed contacts of the old
  // slots carried by id; returns those whose pair the new schedule lacks.
  std::vector<Entry> build(const ForceSchedule& s, const Particles& p) {
    const std::vector<Entry> carried = entries();
    lay_out(s, p);
    return place(carried);
  }

  unsigned char* flags() { return flags_.data(); }
  const unsigned char* flags() const { return flags_.data(); }
  State* states() { return states_.data(); }
  const State* states() const { return states_.data(); }
  std::size_t slots() const { return flags_.size(); }
  std::size_t both_first(int t) const { return both_first_[t]; }
  std::uint32_t periodic_slot(int t, std::size_t k) const { return periodic_slot_[t][k]; }
  // The first periodic pair's slot (they come last).
  std::size_t periodic_first() const { return periodic_first_; }
  // The grains (indices at the build) of slot k, as the list orders them.
  std::uint32_t grain_i(std::size_t k) const { return i_[k]; }
  std::uint32_t grain_j(std::size_t k) const { return j_[k]; }
  bool formed(std::size_t k) const { return (flags_[k] & kSlotFormed) != 0; }

  std::size_t formed_count() const {
    std::size_t n = 0;
    for (const unsigned char f : flags_) n += f & kSlotFormed;
    return n;
  }

  // The formed contacts by id (lower id first): what a checkpoint keeps.
  std::vector<Entry> entries() const {
    std::vector<Entry> out;
    for (std::size_t k = 0; k < flags_.size(); ++k)
      if (formed(k)) {
        const bool swap = id_i_[k] > id_j_[k];
        out.push_back({std::min(id_i_[k], id_j_[k]), std::max(id_i_[k], id_j_[k]),
                       swap ? states_[k].swapped() : states_[k]});
      }
    return out;
  }

  // Puts each entry into the slot of its pair; returns the entries whose
  // pair the schedule lacks.
  std::vector<Entry> place(const std::vector<Entry>& entries) {
    std::vector<Entry> unlisted;
    if (entries.empty()) return unlisted;
    std::unordered_map<std::uint64_t, std::size_t> slot;
    for (std::size_t k = 0; k < flags_.size(); ++k) slot.emplace(key_of(id_i_[k], id_j_[k]), k);
    for (const Entry& e : entries) {
      const auto it = slot.find(key_of(e.id_lo, e.id_hi));
      if (it == slot.end()) {
        unlisted.push_back(e);
        continue;
      }
      const std::size_t k = it->second;
      flags_[k] = kSlotFormed;
      states_[k] = id_i_[k] > id_j_[k] ? e.contact.swapped() : e.contact;
    }
    return unlisted;
  }

  // The state of the formed contact of the grains with ids a and b, or null
  // (as the current list orders the pair).
  const State* find(std::uint32_t id_a, std::uint32_t id_b) const {
    const std::uint64_t key = key_of(id_a, id_b);
    for (std::size_t k = 0; k < flags_.size(); ++k)
      if (formed(k) && key_of(id_i_[k], id_j_[k]) == key) return &states_[k];
    return nullptr;
  }

 private:
  static std::uint64_t key_of(std::uint32_t a, std::uint32_t b) {
    const std::uint32_t lo = a < b ? a : b, hi = a < b ? b : a;
    return (std::uint64_t{lo} << 32) | hi;
  }

  void add_slot(std::uint32_t i, std::uint32_t j, const Particles& p) {
    i_.push_back(i);
    j_.push_back(j);
    id_i_.push_back(p.id[i]);
    id_j_.push_back(p.id[j]);
  }

  void lay_out(const ForceSchedule& s, const Particles& p) {
    i_.clear();
    j_.clear();
    id_i_.clear();
    id_j_.clear();
    for (int t = 0; t < s.parts(); ++t) {  // own_i pairs first: slot = cross slot
      const PairList& own = s.part(t).own_i;
      for (std::size_t k = 0; k < own.size(); ++k) add_slot(own.i[k], own.j[k], p);
    }
    both_first_.assign(s.parts(), 0);
    for (int t = 0; t < s.parts(); ++t) {
      both_first_[t] = i_.size();
      const PairList& both = s.part(t).both;
      for (std::size_t k = 0; k < both.size(); ++k) add_slot(both.i[k], both.j[k], p);
    }
    // A periodic pair has a copy in the part owning i (write_i) and, when
    // another part owns j, one there: both read the slot made for the first.
    std::unordered_map<std::uint64_t, std::uint32_t> periodic;
    periodic_first_ = i_.size();
    periodic_slot_.assign(s.parts(), {});
    for (int pass = 0; pass < 2; ++pass)
      for (int t = 0; t < s.parts(); ++t) {
        const std::vector<PeriodicPair>& list = s.part(t).periodic;
        periodic_slot_[t].resize(list.size());
        for (std::size_t k = 0; k < list.size(); ++k) {
          const PeriodicPair& q = list[k];
          if (q.write_i != (pass == 0)) continue;
          const std::uint64_t key = (std::uint64_t{q.i} << 32) | q.j;
          if (pass == 0) {
            periodic.emplace(key, static_cast<std::uint32_t>(i_.size()));
            add_slot(q.i, q.j, p);
          }
          periodic_slot_[t][k] = periodic.at(key);
        }
      }
    flags_.assign(i_.size(), 0);
    states_.assign(i_.size(), State{});
  }

  std::vector<unsigned char> flags_;
  std::vector<State> states_;
  std::vector<std::uint32_t> i_, j_, id_i_, id_j_;
  std::vector<std::size_t> both_first_;
  std::size_t periodic_first_ = 0;
  std::vector<std::vector<std::uint32_t>> periodic_slot_;
};

// A law without per-pair state: no slots, nothing to carry.
template <>
class PairHistory<NoPairState> {
 public:
  using Entry = PairEntry<NoPairState>;
  std::vector<Entry> build(const ForceSchedule&, const Particles&) { return {}; }
  std::vector<Entry> entries() const { return {}; }
  std::size_t formed_count() const { return 0; }
};

}  // namespace dustsim
