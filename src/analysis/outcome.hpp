#pragma once
// The outcome of a collision (docs/collision.md, "Outcome analysis"), computable on any state.
#include <optional>
#include <string>
#include <vector>

#include "analysis/fragments.hpp"
#include "state/box.hpp"
#include "state/particles.hpp"

namespace dustsim {

inline constexpr std::size_t kLargeFragment = 10;  // fragments above this size get structure and temperature
inline constexpr double kStickingThreshold = 0.15; // outcome "sticking" if X > this
// The outcome of a run in which the two clusters never touched (a miss, or a
// run too short to meet): neither sticking nor fragmentation.
inline constexpr const char* kNoContact = "no contact";

struct FragmentSummary {
  std::size_t size = 0;
  std::vector<std::size_t> grains_from;  // grains from each original cluster (index = origin)
  Vec3 velocity;                         // centre-of-mass velocity [m/s]
  // Granular temperature: the mean square velocity about the fragment's own
  // centre-of-mass motion, per degree of freedom, T_g = <|v - V|^2> / 3 [m^2/s^2].
  double granular_temperature = 0.0;
  double filling_factor = 0.0;           // mean local filling factor of its grains (own grains only)
  double radius = 0.0;                   // bounding radius about its centre of mass [m]
  double radius_of_gyration = 0.0;       // [m]
};

// A fragment that left an open box (docs/collision.md, "Boundaries"): what it
// was when it left, kept in the census.
struct EscapedFragment {
  FragmentSummary summary;     // at the step it left (filling factor, radius: its own grains)
  std::size_t contacts = 0;    // its contacts then
  std::uint64_t step = 0;
  double time = 0.0;           // [s]
};

// What the largest fragment made of the two partners (docs/collision.md,
// "Unequal partners"), in grains: masses when the grains are alike (every
// grown cluster). The larger partner is the target, the smaller the
// projectile of Wada et al. (2013, A&A 559, A62).
struct PartnerGrowth {
  std::size_t grains_a = 0, grains_b = 0;  // N_a, N_b: the grains of cluster a and b (escaped ones included)
  std::size_t larger = 0, smaller = 1;     // 0: cluster a, 1: cluster b (smaller_partner)
  double largest_over_larger = 0.0;        // N1 / N_larger
  double growth_efficiency = 0.0;          // e = (N1 - N_larger) / N_smaller: 1 all of the smaller stuck, < 0 erosion
  // Grains of the smaller partner in the largest fragment, and those over
  // N_smaller: known when the largest fragment has more than kLargeFragment
  // grains (large_fragments[0]; smaller fragments are pooled).
  std::optional<std::size_t> transfer_grains;
  std::optional<double> transfer_fraction;
};

// The smaller partner (0: a, 1: b): the one with fewer grains; of equal
// partners, the one with fewer grains in the largest fragment
// (`largest_grains_from`, by origin; b if those tie too).
std::size_t smaller_partner(std::size_t n_a, std::size_t n_b, const std::vector<std::size_t>& largest_grains_from);

// The partners' growth for partners of n_a, n_b grains and a largest fragment
// of n1 grains, `largest_grains_from` its grains by origin where known (else
// empty: no transfer). Empty if either partner has no grain.
std::optional<PartnerGrowth> partner_growth(std::size_t n_a, std::size_t n_b, std::size_t n1,
                                            const std::vector<std::size_t>& largest_grains_from);

// The reference study's "global filling factor" is a mean of local filling
// factors over grains it does not name (Ringl et al. 2012, section 4.2); these
// are three readings of it, each the mean local filling factor (5 R_g spheres,
// each grain within its own fragment) over a set of grains (docs/collision.md,
// "Outcome analysis").
inline constexpr double kSignificantFragment = 0.01;  // the second reading's fragments: >= this fraction of 2N
struct FillingFactorReadings {
  double largest_fragment = 0.0;        // the grains of the largest fragment (CollisionOutcome::filling_factor)
  double significant_fragments = 0.0;   // the grains of every fragment of at least kSignificantFragment 2N grains
  std::size_t significant_grains = 0;   // how many grains that is
  double all_grains = 0.0;              // every grain, single grains (phi of one grain alone) included
};

struct CollisionOutcome {
  std::size_t grains = 0;          // 2N (with the escaped grains)
  std::size_t n1 = 0, n2 = 0;      // the two largest fragments
  double destruction = 0.0;        // N_s = 1 - (N1 + N2) / (2N)
  double asymmetry = 0.0;          // X = (N1 - N2) / (2N)
  // "sticking" if X > 0.15, else "fragmentation"; a collision job sets
  // kNoContact when the clusters never touched (its history, not this state, tells).
  std::string outcome;
  double filling_factor = 0.0;     // mean local filling factor of the largest fragment (any size)
  FillingFactorReadings filling_readings;  // the three readings of the reference's global phi
  std::vector<std::size_t> fragment_sizes;      // descending
  std::vector<FragmentSummary> large_fragments; // every fragment over kLargeFragment grains
  std::size_t small_fragments = 0;               // fragments of kLargeFragment grains or fewer
  std::vector<std::size_t> small_fragment_grains_from;  // their grains, by original cluster
  std::size_t contacts = 0;
  std::vector<double> local_filling_factor;  // per grain here (within its own fragment), for pictures
  std::vector<std::uint32_t> fragment_of;    // per grain here: its fragment among those here, by size
  std::size_t escaped_fragments = 0, escaped_grains = 0;  // taken out at an open boundary
  std::optional<PartnerGrowth> partners;                   // empty unless both clusters have grains
};

// The outcome of the grains here plus those that escaped an open box.
CollisionOutcome analyze_outcome(const Particles& particles, const Box& box, const ContactList& contacts,
                                 const std::vector<EscapedFragment>& escaped = {});

// Whether any contact joins grains of different original clusters.
bool clusters_touch(const Particles& particles, const ContactList& contacts);

// One fragment's summary; `local_phi` (if given) receives its grains' local
// filling factors, in `members` order. `origins`: how many original clusters.
FragmentSummary summarize_fragment(const Particles& p, const Box& box, const std::vector<std::uint32_t>& members,
                                   std::size_t origins, std::vector<double>* local_phi = nullptr);

}  // namespace dustsim
