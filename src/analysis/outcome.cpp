#include "analysis/outcome.hpp"

#include <algorithm>

#include "analysis/filling_factor.hpp"
#include "core/interrupt.hpp"

namespace dustsim {

FragmentSummary summarize_fragment(const Particles& p, const Box& box, const std::vector<std::uint32_t>& members,
                                   std::size_t origins, std::vector<double>* local_phi) {
  FragmentSummary s;
  s.size = members.size();
  s.grains_from.assign(origins, 0);
  double mass = 0;
  Vec3 momentum;
  for (auto i : members) {
    ++s.grains_from[p.origin[i]];
    mass += p.mass[i];
    momentum += p.mass[i] * p.velocity[i];
  }
  s.velocity = momentum / mass;
  double spread = 0;
  for (auto i : members) spread += norm2(p.velocity[i] - s.velocity);
  s.granular_temperature = spread / (3.0 * static_cast<double>(members.size()));
  const ClusterStructure st = measure_structure(p.position, p.radius, box, members, local_phi);
  s.filling_factor = st.filling_factor;
  s.radius = st.radius;
  s.radius_of_gyration = st.radius_of_gyration;
  return s;
}

std::size_t smaller_partner(std::size_t n_a, std::size_t n_b, const std::vector<std::size_t>& largest_grains_from) {
  if (n_a != n_b) return n_a < n_b ? 0 : 1;
  const std::size_t from_a = largest_grains_from.size() > 0 ? largest_grains_from[0] : 0;
  const std::size_t from_b = largest_grains_from.size() > 1 ? largest_grains_from[1] : 0;
  return from_a < from_b ? 0 : 1;
}

std::optional<PartnerGrowth> partner_growth(std::size_t n_a, std::size_t n_b, std::size_t n1,
                                            const std::vector<std::size_t>& largest_grains_from) {
  if (n_a == 0 || n_b == 0) return std::nullopt;
  PartnerGrowth g;
  g.grains_a = n_a;
  g.grains_b = n_b;
  g.smaller = smaller_partner(n_a, n_b, largest_grains_from);
  g.larger = 1 - g.smaller;
  const double larger = static_cast<double>(g.larger == 0 ? n_a : n_b);
  const double smaller = static_cast<double>(g.smaller == 0 ? n_a : n_b);
  const double largest = static_cast<double>(n1);
  g.largest_over_larger = largest / larger;
  g.growth_efficiency = (largest - larger) / smaller;
  if (!largest_grains_from.empty()) {
    g.transfer_grains = g.smaller < largest_grains_from.size() ? largest_grains_from[g.smaller] : 0;
    g.transfer_fraction = static_cast<double>(*g.transfer_grains) / smaller;
  }
  return g;
}

namespace {

// The grains of each original cluster over every fragment, escaped ones included.
std::vector<std::size_t> grains_by_origin(const CollisionOutcome& o) {
  std::vector<std::size_t> n = o.small_fragment_grains_from;
  for (const FragmentSummary& f : o.large_fragments) {
    if (f.grains_from.size() > n.size()) n.resize(f.grains_from.size(), 0);
    for (std::size_t k = 0; k < f.grains_from.size(); ++k) n[k] += f.grains_from[k];
  }
  return n;
}

}  // namespace

// The readings from each fragment's size and mean local filling factor:
// means over grains are size-weighted means over fragments.
struct FragmentFilling {
  std::size_t size;
  double filling_factor;
};
FillingFactorReadings filling_readings(const std::vector<FragmentFilling>& fragments, double largest,
                                       std::size_t grains) {
  FillingFactorReadings r;
  r.largest_fragment = largest;
  double all = 0.0, significant = 0.0;
  for (const FragmentFilling& f : fragments) {
    const double grains_phi = static_cast<double>(f.size) * f.filling_factor;
    all += grains_phi;
    if (static_cast<double>(f.size) >= kSignificantFragment * static_cast<double>(grains)) {
      significant += grains_phi;
      r.significant_grains += f.size;
    }
  }
  if (grains > 0) r.all_grains = all / static_cast<double>(grains);
  if (r.significant_grains > 0) r.significant_fragments = significant / static_cast<double>(r.significant_grains);
  return r;
}

std::size_t origin_count(const Particles& p) {
  std::size_t origins = 2;  // the two clusters, even if one left no grain here
  for (auto o : p.origin) origins = std::max<std::size_t>(origins, o + 1u);
  return origins;
}

CollisionOutcome analyze_outcome(const Particles& p, const Box& box, const ContactList& contacts,
                                 const std::vector<EscapedFragment>& escaped) {
  CollisionOutcome out;
  out.grains = p.size();
  out.contacts = contacts.size();
  const Fragments frags = find_fragments(p.size(), contacts, p.id);
  out.fragment_sizes = frags.sizes;
  out.fragment_of = frags.label;
  const std::size_t origins = origin_count(p);
  out.small_fragment_grains_from.assign(origins, 0);
  out.local_filling_factor.assign(p.size(), 0.0);

  const auto members = frags.members();
  double largest_filling = 0.0;  // of the largest fragment here, whatever its size
  std::vector<FragmentFilling> filling;  // every fragment's, escaped ones included
  for (std::size_t f = 0; f < members.size(); ++f) {
    throw_if_interrupted("analysing a state");  // about a second for 2 x 250,000 grains
    const auto& m = members[f];
    std::vector<double> phi;
    if (m.size() <= kLargeFragment) {
      phi = local_filling_factors(p.position, p.radius, box, m);
      ++out.small_fragments;
      for (auto i : m) ++out.small_fragment_grains_from[p.origin[i]];
      if (f == 0) largest_filling = measure_structure(p.position, p.radius, box, m).filling_factor;
    } else {
      out.large_fragments.push_back(summarize_fragment(p, box, m, origins, &phi));
      if (f == 0) largest_filling = out.large_fragments.back().filling_factor;
    }
    double phi_sum = 0.0;
    for (std::size_t k = 0; k < m.size(); ++k) {
      out.local_filling_factor[m[k]] = phi[k];
      phi_sum += phi[k];
    }
    filling.push_back({m.size(), m.empty() ? 0.0 : phi_sum / static_cast<double>(m.size())});
  }
  out.filling_factor = largest_filling;

  // Fragments that left an open box count as if they were still here.
  const EscapedFragment* largest_escaped = nullptr;
  for (const EscapedFragment& e : escaped) {
    out.grains += e.summary.size;
    out.contacts += e.contacts;
    out.fragment_sizes.push_back(e.summary.size);
    out.escaped_grains += e.summary.size;
    ++out.escaped_fragments;
    if (!largest_escaped || e.summary.size > largest_escaped->summary.size) largest_escaped = &e;
    filling.push_back({e.summary.size, e.summary.filling_factor});
    if (e.summary.size <= kLargeFragment) {
      ++out.small_fragments;
      for (std::size_t o = 0; o < e.summary.grains_from.size(); ++o) {
        if (o >= out.small_fragment_grains_from.size()) out.small_fragment_grains_from.resize(o + 1, 0);
        out.small_fragment_grains_from[o] += e.summary.grains_from[o];
      }
    } else {
      out.large_fragments.push_back(e.summary);
    }
  }
  // Descending; equal sizes keep the fragments here first.
  std::stable_sort(out.fragment_sizes.begin(), out.fragment_sizes.end(), std::greater<>());
  std::stable_sort(out.large_fragments.begin(), out.large_fragments.end(),
                   [](const FragmentSummary& a, const FragmentSummary& b) { return a.size > b.size; });
  if (largest_escaped && (frags.sizes.empty() || largest_escaped->summary.size > frags.sizes[0]))
    out.filling_factor = largest_escaped->summary.filling_factor;
  out.filling_readings = filling_readings(filling, out.filling_factor, out.grains);

  out.n1 = out.fragment_sizes.size() > 0 ? out.fragment_sizes[0] : 0;
  out.n2 = out.fragment_sizes.size() > 1 ? out.fragment_sizes[1] : 0;
  const double two_n = static_cast<double>(out.grains);
  if (two_n > 0) {
    out.destruction = 1.0 - static_cast<double>(out.n1 + out.n2) / two_n;
    out.asymmetry = static_cast<double>(out.n1 - out.n2) / two_n;
  }
  out.outcome = out.asymmetry > kStickingThreshold ? "sticking" : "fragmentation";
  const std::vector<std::size_t> by_origin = grains_by_origin(out);
  const bool described = out.n1 > kLargeFragment && !out.large_fragments.empty();
  out.partners = partner_growth(by_origin.size() > 0 ? by_origin[0] : 0, by_origin.size() > 1 ? by_origin[1] : 0,
                                out.n1, described ? out.large_fragments[0].grains_from : std::vector<std::size_t>{});
  return out;
}

bool clusters_touch(const Particles& p, const ContactList& contacts) {
  for (const auto& [i, j] : contacts)
    if (p.origin[i] != p.origin[j]) return true;
  return false;
}

}  // namespace dustsim
