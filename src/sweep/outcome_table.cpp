#include "sweep/outcome_table.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "analysis/outcome.hpp"
#include "contact/derived_constants.hpp"
#include "core/error.hpp"
#include "core/sphere.hpp"
#include "io/config_keys.hpp"

namespace dustsim {

double Partners::mass_ratio() const {
  const auto lo = static_cast<double>(std::min(n_a, n_b)), hi = static_cast<double>(std::max(n_a, n_b));
  return hi > 0 ? lo / hi : 0.0;
}

namespace {

// The largest fragment of a run, where results.json describes it
// (large_fragments[0]: more than kLargeFragment grains).
struct Remnant {
  double filling_factor = 0.0, radius = 0.0, radius_of_gyration = 0.0;  // [-], [m], [m]
  double transfer_grains = 0.0;    // grains of the smaller partner in it
  double transfer_fraction = 0.0;  // those over the smaller partner's grains
};

// The second-largest fragment of a run, where results.json describes it
// (large_fragments[1]: more than kLargeFragment grains).
struct Second {
  double filling_factor = 0.0, radius = 0.0;  // [-], [m]
};

// What the table takes from one run's results.json.
struct RunOutcome {
  Partners partners;
  double v = 0.0, b = 0.0;           // [m/s], b/R
  double impact_offset = 0.0;        // b [m]
  std::size_t grains = 0;            // 2N: both partners, escaped grains included
  double grain_mass = 0.0;           // [kg]
  double filling_factor_a = 0.0, filling_factor_b = 0.0, radius_a = 0.0, radius_b = 0.0;
  bool sticking = false;             // outcome "sticking": X = (N1 - N2) / 2N > kStickingThreshold
  bool no_contact = false;           // outcome "no contact": the clusters never touched
  bool settled = false;              // results.json `settled`: the outcome settled before the run ended
  double m1 = 0.0, m2 = 0.0;         // N1 / 2N, N2 / 2N: equal grains, so mass fractions
  double largest_over_larger = 0.0;  // N1 / N_larger
  double growth_efficiency = 0.0;    // (N1 - N_larger) / N_smaller (analysis/outcome.hpp, partner_growth)
  const nlohmann::json* fragment_sizes = nullptr;
  std::optional<Remnant> remnant;
  std::optional<Second> second;
  double impact_energy = 0.0;        // E_imp [J]
  double rolling_energy = 0.0;       // E_roll of the run's material [J]
  std::optional<double> break_energy;  // E_break of its material and law [J], where measured
};

// Configuration keys a row's partners, v, b and seeds stand for: not conditions.
bool is_partner_or_point_key(const std::string& key) {
  static const char* const keys[] = {"collision.speed",         "collision.impact_parameter",
                                     "collision.seed",          "collision.rotation_seed",
                                     "collision.grains",        "collision.grains_b",
                                     "collision.cluster_kind",  "collision.cluster_kind_b",
                                     "collision.filling_factor", "material.preset"};
  return std::find(std::begin(keys), std::end(keys), key) != std::end(keys);
}

// "key=value;..." of a job's varied keys other than the partners, v, b and seeds.
std::string conditions_of(const nlohmann::json& point) {
  std::string text;
  for (const auto& [key, value] : point.items()) {
    const std::string full = full_key_of(key);
    if (is_partner_or_point_key(full)) continue;
    if (!text.empty()) text += ';';
    text += full + "=" + (value.is_string() ? value.get<std::string>() : value.dump());
  }
  return text;
}

// Job id -> conditions, from the manifest.
std::map<std::string, std::string> conditions_by_job(const nlohmann::json& manifest) {
  std::map<std::string, std::string> out;
  for (const auto& job : manifest["jobs"])
    out[job["id"].get<std::string>()] = conditions_of(job.value("point", nlohmann::json::object()));
  return out;
}

std::optional<Remnant> remnant_of(const nlohmann::json& r, const Partners& partners) {
  const auto n1 = r.at("n1").get<std::size_t>();
  const auto& large = r.at("large_fragments");
  if (n1 <= kLargeFragment || large.empty()) return std::nullopt;
  const auto& f = large.at(0);
  if (f.at("size").get<std::size_t>() != n1) throw std::runtime_error("large_fragments[0].size is not n1");
  const auto grains_from = f.at("grains_from").get<std::vector<std::size_t>>();
  // The transfer as results.json's `partners` defines it (analysis/outcome.hpp).
  const std::optional<PartnerGrowth> growth = partner_growth(partners.n_a, partners.n_b, n1, grains_from);
  const bool known = growth && growth->transfer_grains;
  return Remnant{f.at("filling_factor").get<double>(), f.at("radius").get<double>(),
                 f.at("radius_of_gyration").get<double>(),
                 known ? static_cast<double>(*growth->transfer_grains) : 0.0,
                 known ? *growth->transfer_fraction : 0.0};
}

std::optional<Second> second_of(const nlohmann::json& r) {
  const auto n2 = r.at("n2").get<std::size_t>();
  const auto& large = r.at("large_fragments");
  if (n2 <= kLargeFragment || large.size() < 2) return std::nullopt;
  const auto& f = large.at(1);
  if (f.at("size").get<std::size_t>() != n2) throw std::runtime_error("large_fragments[1].size is not n2");
  return Second{f.at("filling_factor").get<double>(), f.at("radius").get<double>()};
}

// The material of a run's results.json `config.material` (the keys the
// derived constants read; the others as the defaults).
Material material_of(const nlohmann::json& m) {
  Material out;
  out.grain_radius = m.at("grain_radius").get<double>();
  out.density = m.at("density").get<double>();
  out.youngs_modulus = m.at("youngs_modulus").get<double>();
  out.poisson_ratio = m.at("poisson_ratio").get<double>();
  out.surface_energy = m.at("surface_energy").get<double>();
  out.damping_time = m.at("damping_time").get<double>();
  out.rolling_yield_distance = m.at("rolling_yield_distance").get<double>();
  return out;
}

// m_0 = (4/3) pi r^3 rho of the run's material [kg].
double grain_mass_of(const nlohmann::json& material) {
  const double r = material.at("grain_radius").get<double>(), rho = material.at("density").get<double>();
  return sphere_mass(r, rho);
}

// The partners' kinds: "bpca", or "bpca/random" for cluster a's and b's when
// they differ (collision.cluster_kind_b; results.json of older runs lack it).
std::string partner_kinds(const nlohmann::json& collision) {
  const std::string a = collision.at("cluster_kind").get<std::string>();
  const std::string b = collision.value("cluster_kind_b", std::string());
  return b.empty() || b == a ? a : a + "/" + b;
}

RunOutcome run_outcome(const StudyRun& run, const std::string& conditions) {
  const nlohmann::json& r = run.result;
  const auto& config = r.at("config");
  const auto& clusters = r.at("clusters");
  RunOutcome o;
  o.partners = {clusters.at(0).at("n").get<std::size_t>(), clusters.at(1).at("n").get<std::size_t>(),
                partner_kinds(config.at("collision")),
                config.at("material").at("preset").get<std::string>(),
                config.at("collision").at("filling_factor").get<double>(), conditions};
  o.v = run.v;
  o.b = run.b;
  o.impact_offset = r.at("impact_offset").get<double>();
  o.grains = r.at("grains").get<std::size_t>();
  o.grain_mass = grain_mass_of(config.at("material"));
  o.filling_factor_a = clusters.at(0).at("filling_factor").get<double>();
  o.filling_factor_b = clusters.at(1).at("filling_factor").get<double>();
  o.radius_a = clusters.at(0).at("radius").get<double>();
  o.radius_b = clusters.at(1).at("radius").get<double>();
  const std::string outcome = r.at("outcome").get<std::string>();
  if (outcome != "sticking" && outcome != "fragmentation" && outcome != kNoContact)
    throw std::invalid_argument("outcome \"" + outcome + "\" is none of \"sticking\", \"fragmentation\", \"" +
                                kNoContact + "\"");
  o.sticking = outcome == "sticking";
  o.no_contact = outcome == kNoContact;
  o.settled = r.at("settled").get<bool>();
  const double two_n = static_cast<double>(std::max<std::size_t>(o.grains, 1));
  o.m1 = static_cast<double>(r.at("n1").get<std::size_t>()) / two_n;
  o.m2 = static_cast<double>(r.at("n2").get<std::size_t>()) / two_n;
  // The partners' growth as results.json's `partners` defines it; defined for every run.
  if (const auto g = partner_growth(o.partners.n_a, o.partners.n_b, r.at("n1").get<std::size_t>(), {})) {
    o.largest_over_larger = g->largest_over_larger;
    o.growth_efficiency = g->growth_efficiency;
  }
  o.fragment_sizes = &r.at("fragment_sizes");
  o.remnant = remnant_of(r, o.partners);
  o.second = second_of(r);
  o.impact_energy = impact_energy(o.grain_mass, o.partners.n_a, o.partners.n_b, o.v);
  o.rolling_energy = derive(material_of(config.at("material"))).rolling_energy;
  return o;
}

// Every finished run's outcome; a results.json without the keys the table
// reads is an InputError naming it.
std::vector<RunOutcome> run_outcomes(const StudyResults& study, const std::string& study_dir,
                                     const BreakEnergyOf& break_energy_of) {
  const auto conditions = conditions_by_job(study.manifest);
  std::vector<RunOutcome> out;
  for (const StudyRun& run : study.runs) {
    try {
      const auto c = conditions.find(run.job);
      out.push_back(run_outcome(run, c == conditions.end() ? std::string() : c->second));
    } catch (const std::exception& e) {
      throw InputError("study folder", study_dir,
                       "jobs/" + run.job + "/results.json is not a collision's results (" + e.what() + ")");
    }
    if (break_energy_of) out.back().break_energy = break_energy_of(run);
  }
  return out;
}

MeanStdev mean_stdev(const std::vector<double>& x) { return {mean(x), sample_stdev(x)}; }

// The per-bin mean over runs of a per-run distribution.
template <typename PerRun>
std::vector<double> mean_distribution(const std::vector<const RunOutcome*>& runs, std::size_t bins, PerRun per_run) {
  std::vector<double> sum(bins, 0.0);
  for (const RunOutcome* r : runs) {
    const std::vector<double> d = per_run(*r);
    for (std::size_t k = 0; k < bins; ++k) sum[k] += d[k];
  }
  for (double& v : sum) v /= static_cast<double>(runs.size());
  return sum;
}

// The remnant and transfer statistics over the runs that have a remnant.
void remnant_statistics(const std::vector<const RunOutcome*>& runs, OutcomeRow& row) {
  std::vector<double> phi, radius, gyration, transfer, fraction;
  for (const RunOutcome* r : runs)
    if (r->remnant) {
      phi.push_back(r->remnant->filling_factor);
      radius.push_back(r->remnant->radius);
      gyration.push_back(r->remnant->radius_of_gyration);
      transfer.push_back(r->remnant->transfer_grains * r->grain_mass);
      fraction.push_back(r->remnant->transfer_fraction);
    }
  row.remnant_runs = phi.size();
  row.remnant_filling_factor = mean_stdev(phi);
  row.remnant_radius = mean_stdev(radius);
  row.remnant_radius_of_gyration = mean_stdev(gyration);
  row.transfer_mass = mean_stdev(transfer);
  row.transfer_fraction = mean_stdev(fraction);
}

// The second-largest fragment's statistics over the runs that have one.
void second_statistics(const std::vector<const RunOutcome*>& runs, OutcomeRow& row) {
  std::vector<double> phi, radius;
  for (const RunOutcome* r : runs)
    if (r->second) {
      phi.push_back(r->second->filling_factor);
      radius.push_back(r->second->radius);
    }
  row.second_runs = phi.size();
  row.second_filling_factor = mean_stdev(phi);
  row.second_radius = mean_stdev(radius);
}

// The mean over runs of one of their numbers.
template <typename Field>
double mean_of(const std::vector<const RunOutcome*>& runs, Field field) {
  std::vector<double> x;
  for (const RunOutcome* r : runs) x.push_back(field(*r));
  return mean(x);
}

// The row of one (partners, v, b): statistics over its runs (seeds).
OutcomeRow row_of_b(const std::vector<const RunOutcome*>& runs, const SizeBins& bins) {
  OutcomeRow row;
  const RunOutcome& first = *runs.front();
  row.partners = first.partners;
  row.v = first.v;
  row.b = first.b;
  row.b_values = {first.b};
  row.runs = runs.size();
  row.impact_offset = mean_of(runs, [](const RunOutcome& r) { return r.impact_offset; });
  row.grain_mass = mean_of(runs, [](const RunOutcome& r) { return r.grain_mass; });
  row.total_mass = mean_of(runs, [](const RunOutcome& r) { return static_cast<double>(r.grains) * r.grain_mass; });
  row.filling_factor_a = mean_of(runs, [](const RunOutcome& r) { return r.filling_factor_a; });
  row.filling_factor_b = mean_of(runs, [](const RunOutcome& r) { return r.filling_factor_b; });
  row.radius_a = mean_of(runs, [](const RunOutcome& r) { return r.radius_a; });
  row.radius_b = mean_of(runs, [](const RunOutcome& r) { return r.radius_b; });
  row.sticking_probability = mean_of(runs, [](const RunOutcome& r) { return r.sticking ? 1.0 : 0.0; });
  row.sticking_interval = wilson_interval(row.sticking_probability, static_cast<double>(runs.size()));
  row.no_contact_probability = mean_of(runs, [](const RunOutcome& r) { return r.no_contact ? 1.0 : 0.0; });
  row.settled_fraction = mean_of(runs, [](const RunOutcome& r) { return r.settled ? 1.0 : 0.0; });
  row.unsettled_runs = static_cast<std::size_t>(
      std::count_if(runs.begin(), runs.end(), [](const RunOutcome* r) { return !r->settled; }));
  std::vector<double> m1, m2, over_larger, efficiency;
  for (const RunOutcome* r : runs) {
    m1.push_back(r->m1);
    m2.push_back(r->m2);
    over_larger.push_back(r->largest_over_larger);
    efficiency.push_back(r->growth_efficiency);
  }
  row.m1 = mean_stdev(m1);
  row.m2 = mean_stdev(m2);
  row.largest_over_larger = mean_stdev(over_larger);
  row.growth_efficiency = mean_stdev(efficiency);
  row.number_per_unit_size = mean_distribution(
      runs, bins.count(), [&](const RunOutcome& r) { return number_per_unit_size(*r.fragment_sizes, bins); });
  row.mass_fraction = mean_distribution(
      runs, bins.count(), [&](const RunOutcome& r) { return mass_fraction_per_bin(*r.fragment_sizes, r.grains, bins); });
  row.mass_fraction_rest = mean_distribution(runs, bins.count(), [&](const RunOutcome& r) {
    return mass_fraction_per_bin(*r.fragment_sizes, r.grains, bins, 2);
  });
  row.fit = fit_power_law(bins.centres(), row.number_per_unit_size);
  remnant_statistics(runs, row);
  second_statistics(runs, row);
  std::vector<double> energy, per_rolling;
  for (const RunOutcome* r : runs) {
    energy.push_back(r->impact_energy);
    per_rolling.push_back(r->impact_energy /
                          (static_cast<double>(r->partners.n_a + r->partners.n_b) * r->rolling_energy));
  }
  row.impact_energy = mean_stdev(energy);
  row.impact_energy_per_rolling = mean_stdev(per_rolling);
  row.has_break_energy = std::all_of(runs.begin(), runs.end(), [](const RunOutcome* r) { return r->break_energy; });
  if (row.has_break_energy) {
    std::vector<double> per_breaking;
    for (const RunOutcome* r : runs)
      per_breaking.push_back(r->impact_energy /
                             (static_cast<double>(r->partners.n_a + r->partners.n_b) * *r->break_energy));
    row.break_energy = mean_of(runs, [](const RunOutcome& r) { return *r.break_energy; });
    row.impact_energy_per_breaking = mean_stdev(per_breaking);
  }
  return row;
}

// sum w_i x_i / sum w_i.
double weighted_mean(const std::vector<double>& x, const std::vector<double>& w) {
  double sum = 0, wsum = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sum += w[i] * x[i];
    wsum += w[i];
  }
  return wsum > 0 ? sum / wsum : 0.0;
}

// The mixture of per-b means and standard deviations with weights w.
MeanStdev mixture(const std::vector<MeanStdev>& s, const std::vector<double>& w) {
  std::vector<double> means, second_moments;
  for (const MeanStdev& x : s) means.push_back(x.mean);
  const double m = weighted_mean(means, w);
  for (const MeanStdev& x : s) second_moments.push_back(x.stdev * x.stdev + (x.mean - m) * (x.mean - m));
  return {m, std::sqrt(weighted_mean(second_moments, w))};
}

template <typename Field>
MeanStdev mixture_of(const std::vector<const OutcomeRow*>& rows, const std::vector<double>& w, Field field) {
  std::vector<MeanStdev> s;
  for (const OutcomeRow* r : rows) s.push_back(field(*r));
  return mixture(s, w);
}

template <typename Field>
double weighted_mean_of(const std::vector<OutcomeRow>& rows, const std::vector<double>& w, Field field) {
  std::vector<double> x;
  for (const OutcomeRow& r : rows) x.push_back(field(r));
  return weighted_mean(x, w);
}

// The per-bin weighted mean of the rows' distributions.
std::vector<double> weighted_distribution(const std::vector<OutcomeRow>& rows, const std::vector<double>& w,
                                          std::vector<double> OutcomeRow::*field) {
  std::vector<double> out((rows.front().*field).size(), 0.0);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t k = 0; k < out.size(); ++k) out[k] += w[i] * (rows[i].*field)[k];
  return out;
}

// The rows whose `count` of runs is not 0, with their weights (mixture
// renormalises them); the sum of those counts goes to `total`.
struct RowsWith {
  std::vector<const OutcomeRow*> rows;
  std::vector<double> weights;
};
RowsWith rows_with(const std::vector<OutcomeRow>& rows, const std::vector<double>& w, std::size_t OutcomeRow::*count,
                   std::size_t& total) {
  RowsWith out;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].*count > 0) {
      out.rows.push_back(&rows[i]);
      out.weights.push_back(w[i]);
      total += rows[i].*count;
    }
  return out;
}

// The remnant and transfer statistics of the average over b: the rows with
// remnant runs, their area weights renormalised.
void average_remnants(const std::vector<OutcomeRow>& rows, const std::vector<double>& w, OutcomeRow& avg) {
  const auto [with, wr] = rows_with(rows, w, &OutcomeRow::remnant_runs, avg.remnant_runs);
  avg.remnant_filling_factor = mixture_of(with, wr, [](const OutcomeRow& r) { return r.remnant_filling_factor; });
  avg.remnant_radius = mixture_of(with, wr, [](const OutcomeRow& r) { return r.remnant_radius; });
  avg.remnant_radius_of_gyration =
      mixture_of(with, wr, [](const OutcomeRow& r) { return r.remnant_radius_of_gyration; });
  avg.transfer_mass = mixture_of(with, wr, [](const OutcomeRow& r) { return r.transfer_mass; });
  avg.transfer_fraction = mixture_of(with, wr, [](const OutcomeRow& r) { return r.transfer_fraction; });
}

// The same for the second-largest fragment.
void average_seconds(const std::vector<OutcomeRow>& rows, const std::vector<double>& w, OutcomeRow& avg) {
  const auto [with, ws] = rows_with(rows, w, &OutcomeRow::second_runs, avg.second_runs);
  avg.second_filling_factor = mixture_of(with, ws, [](const OutcomeRow& r) { return r.second_filling_factor; });
  avg.second_radius = mixture_of(with, ws, [](const OutcomeRow& r) { return r.second_radius; });
}

// Key of the rows that share an average over b.
using PartnersV = std::pair<Partners, double>;

}  // namespace

double impact_energy(double grain_mass, std::size_t n_a, std::size_t n_b, double v) {
  const double a = static_cast<double>(n_a), b = static_cast<double>(n_b);
  return 0.5 * grain_mass * (a * b / (a + b)) * v * v;
}

Interval wilson_interval(double p, double n) {
  constexpr double z = 1.959963984540054;  // the normal distribution's 97.5 % quantile
  const double z2n = z * z / n;
  const double centre = (p + z2n / 2.0) / (1.0 + z2n);
  const double half = z / (1.0 + z2n) * std::sqrt(p * (1.0 - p) / n + z2n / (4.0 * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

OutcomeRow average_over_b(const std::vector<OutcomeRow>& rows, const SizeBins& bins) {
  OutcomeRow avg;
  avg.partners = rows.front().partners;
  avg.v = rows.front().v;
  std::vector<double> runs;
  for (const OutcomeRow& r : rows) {
    avg.b_values.push_back(*r.b);
    avg.runs += r.runs;
    runs.push_back(static_cast<double>(r.runs));
  }
  // The partners' own numbers: means over every run of the rows.
  avg.grain_mass = weighted_mean_of(rows, runs, [](const OutcomeRow& r) { return r.grain_mass; });
  avg.total_mass = weighted_mean_of(rows, runs, [](const OutcomeRow& r) { return r.total_mass; });
  avg.filling_factor_a = weighted_mean_of(rows, runs, [](const OutcomeRow& r) { return r.filling_factor_a; });
  avg.filling_factor_b = weighted_mean_of(rows, runs, [](const OutcomeRow& r) { return r.filling_factor_b; });
  avg.radius_a = weighted_mean_of(rows, runs, [](const OutcomeRow& r) { return r.radius_a; });
  avg.radius_b = weighted_mean_of(rows, runs, [](const OutcomeRow& r) { return r.radius_b; });
  // The outcome: area-weighted over b.
  const std::vector<double> w = area_weights(avg.b_values);
  std::vector<const OutcomeRow*> all;
  for (const OutcomeRow& r : rows) all.push_back(&r);
  avg.sticking_probability = weighted_mean_of(rows, w, [](const OutcomeRow& r) { return r.sticking_probability; });
  // The weighted mean of independent proportions: Kish's effective number of runs.
  double sum_w2_over_n = 0.0;
  for (std::size_t k = 0; k < rows.size(); ++k) sum_w2_over_n += w[k] * w[k] / static_cast<double>(rows[k].runs);
  avg.sticking_interval = wilson_interval(avg.sticking_probability, 1.0 / sum_w2_over_n);
  avg.no_contact_probability =
      weighted_mean_of(rows, w, [](const OutcomeRow& r) { return r.no_contact_probability; });
  avg.settled_fraction = weighted_mean_of(rows, w, [](const OutcomeRow& r) { return r.settled_fraction; });
  for (const OutcomeRow& r : rows) avg.unsettled_runs += r.unsettled_runs;
  avg.m1 = mixture_of(all, w, [](const OutcomeRow& r) { return r.m1; });
  avg.m2 = mixture_of(all, w, [](const OutcomeRow& r) { return r.m2; });
  avg.largest_over_larger = mixture_of(all, w, [](const OutcomeRow& r) { return r.largest_over_larger; });
  avg.growth_efficiency = mixture_of(all, w, [](const OutcomeRow& r) { return r.growth_efficiency; });
  avg.number_per_unit_size = weighted_distribution(rows, w, &OutcomeRow::number_per_unit_size);
  avg.mass_fraction = weighted_distribution(rows, w, &OutcomeRow::mass_fraction);
  avg.mass_fraction_rest = weighted_distribution(rows, w, &OutcomeRow::mass_fraction_rest);
  avg.fit = fit_power_law(bins.centres(), avg.number_per_unit_size);
  average_remnants(rows, w, avg);
  average_seconds(rows, w, avg);
  // The impact energy does not depend on b: the mixture over every run of the rows.
  avg.impact_energy = mixture_of(all, runs, [](const OutcomeRow& r) { return r.impact_energy; });
  avg.impact_energy_per_rolling = mixture_of(all, runs, [](const OutcomeRow& r) { return r.impact_energy_per_rolling; });
  avg.has_break_energy = std::all_of(rows.begin(), rows.end(), [](const OutcomeRow& r) { return r.has_break_energy; });
  if (avg.has_break_energy) {
    avg.break_energy = weighted_mean_of(rows, runs, [](const OutcomeRow& r) { return r.break_energy; });
    avg.impact_energy_per_breaking =
        mixture_of(all, runs, [](const OutcomeRow& r) { return r.impact_energy_per_breaking; });
  }
  return avg;
}

OutcomeTable outcome_table(const StudyResults& study, const std::string& study_dir,
                           const BreakEnergyOf& break_energy_of) {
  if (study.runs.empty())
    throw InputError("study folder", study_dir,
                     "has no finished jobs (no jobs/<id>/results.json): run `dustsim sweep` into it first");
  const std::vector<RunOutcome> outcomes = run_outcomes(study, study_dir, break_energy_of);
  OutcomeTable table;
  table.study = study.manifest.value("name", std::string());
  table.jobs = study.jobs;
  table.runs = outcomes.size();
  std::size_t max_grains = 1;
  for (const RunOutcome& o : outcomes) max_grains = std::max(max_grains, o.grains);
  table.bins = SizeBins(max_grains);

  std::map<PartnersV, std::map<double, std::vector<const RunOutcome*>>> groups;
  for (const RunOutcome& o : outcomes) groups[{o.partners, o.v}][o.b].push_back(&o);
  for (const auto& [key, by_b] : groups) {
    std::vector<OutcomeRow> rows;
    for (const auto& [b, runs] : by_b) rows.push_back(row_of_b(runs, table.bins));
    OutcomeRow avg = average_over_b(rows, table.bins);
    for (OutcomeRow& r : rows) table.rows.push_back(std::move(r));
    table.rows.push_back(std::move(avg));
  }
  return table;
}

}  // namespace dustsim
