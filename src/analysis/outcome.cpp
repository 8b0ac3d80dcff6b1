#include "analysis/outcome.hpp"

#include <algorithm>

#include "analysis/filling_factor.hpp"

namespace dustsim {

CollisionOutcome analyze_outcome(const Particles& p, const Box& box, const ContactList& contacts) {
  CollisionOutcome out;
  out.grains = p.size();
  out.contacts = contacts.size();
  const Fragments frags = find_fragments(p.size(), contacts);
  out.fragment_sizes = frags.sizes;
  out.fragment_of = frags.label;
  out.n1 = frags.sizes.size() > 0 ? frags.sizes[0] : 0;
  out.n2 = frags.sizes.size() > 1 ? frags.sizes[1] : 0;
  const double two_n = static_cast<double>(p.size());
  if (two_n > 0) {
    out.destruction = 1.0 - static_cast<double>(out.n1 + out.n2) / two_n;
    out.asymmetry = static_cast<double>(out.n1 - out.n2) / two_n;
  }
  out.outcome = out.asymmetry > kStickingThreshold ? "sticking" : "fragmentation";

  std::size_t origins = 1;
  for (auto o : p.origin) origins = std::max<std::size_t>(origins, o + 1u);
  out.small_fragment_grains_from.assign(origins, 0);
  out.local_filling_factor.assign(p.size(), 0.0);

  const auto members = frags.members();
  for (std::size_t f = 0; f < members.size(); ++f) {
    const auto& m = members[f];
    if (m.size() <= kLargeFragment) {
      const std::vector<double> phi = local_filling_factors(p.position, p.radius, box, m);
      for (std::size_t k = 0; k < m.size(); ++k) out.local_filling_factor[m[k]] = phi[k];
      ++out.small_fragments;
      for (auto i : m) ++out.small_fragment_grains_from[p.origin[i]];
      continue;
    }
    FragmentSummary s;
    s.size = m.size();
    s.grains_from.assign(origins, 0);
    double mass = 0;
    Vec3 momentum;
    for (auto i : m) {
      ++s.grains_from[p.origin[i]];
      mass += p.mass[i];
      momentum += p.mass[i] * p.velocity[i];
    }
    s.velocity = momentum / mass;
    double spread = 0;
    for (auto i : m) spread += norm2(p.velocity[i] - s.velocity);
    s.granular_temperature = spread / (3.0 * static_cast<double>(m.size()));
    std::vector<double> phi;
    const ClusterStructure st = measure_structure(p.position, p.radius, box, m, &phi);
    for (std::size_t k = 0; k < m.size(); ++k) out.local_filling_factor[m[k]] = phi[k];
    s.filling_factor = st.filling_factor;
    s.radius = st.radius;
    s.radius_of_gyration = st.radius_of_gyration;
    out.large_fragments.push_back(std::move(s));
  }
  // The largest fragment's filling factor, whatever its size (after a total
  // disruption it may be a handful of grains).
  if (!members.empty())
    out.filling_factor = members[0].size() > kLargeFragment
                             ? out.large_fragments[0].filling_factor
                             : measure_structure(p.position, p.radius, box, members[0]).filling_factor;
  return out;
}

}  // namespace dustsim
