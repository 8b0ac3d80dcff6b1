// Outcome tables (docs/tables.md) on a small synthetic set of results: each
// row against the runs it came from (counts, means, standard deviations,
// sticking probability, mass fractions, growth efficiency, remnant and
// transfer), the area-weighted average over b, the exponent of a known power
// law, the CSV and JSON forms and the errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <sstream>
#include <tuple>

#include "core/error.hpp"
#include "support/temp_path.hpp"
#include "sweep/outcome_table.hpp"
#include "sweep/outcome_table_writer.hpp"

namespace dustsim {
namespace {

using nlohmann::json;

constexpr double kGrainRadius = 7.6e-7, kDensity = 2000.0;  // [m], [kg/m^3]
const double kGrainMass = 4.0 / 3.0 * std::numbers::pi * std::pow(kGrainRadius, 3) * kDensity;  // [kg]

// The largest fragment's summary as results.json has it (large_fragments[0]).
struct Large {
  std::vector<std::size_t> grains_from;
  double filling_factor = 0.3, radius = 1e-5, radius_of_gyration = 6e-6;
};

// One synthetic run: partners of n_a and n_b grains at (v, b), its fragment
// sizes (descending, summing to n_a + n_b) and its largest fragment (if it
// has more than 10 grains).
struct SyntheticRun {
  std::size_t n_a = 100, n_b = 100;
  double v = 5.0, b = 0.0;
  std::uint64_t seed = 1;
  std::vector<std::size_t> sizes;
  std::optional<Large> large;
  bool settled = true;  // results.json `settled`
  std::optional<Large> second = std::nullopt;  // large_fragments[1], if the second-largest has more than 10 grains
};

constexpr double kSurfaceEnergy = 0.025, kRollingYield = 1e-10;  // [J/m^2], [m]

json results_json(const SyntheticRun& s) {
  std::vector<std::size_t> sizes = s.sizes;
  std::sort(sizes.begin(), sizes.end(), std::greater<>());
  const std::size_t grains = std::accumulate(sizes.begin(), sizes.end(), std::size_t{0});
  const std::size_t n1 = sizes.size() > 0 ? sizes[0] : 0, n2 = sizes.size() > 1 ? sizes[1] : 0;
  const double x = (static_cast<double>(n1) - static_cast<double>(n2)) / static_cast<double>(grains);
  const auto entry = [](std::size_t size, const Large& f) {
    return json{{"size", size},
                {"grains_from", f.grains_from},
                {"velocity", {0.0, 0.0, 0.0}},
                {"granular_temperature", 0.0},
                {"filling_factor", f.filling_factor},
                {"radius", f.radius},
                {"radius_of_gyration", f.radius_of_gyration}};
  };
  json large = json::array();
  if (s.large) large.push_back(entry(n1, *s.large));
  if (s.large && s.second) large.push_back(entry(n2, *s.second));
  return {{"grains", grains},
          {"n1", n1},
          {"n2", n2},
          {"x", x},
          {"outcome", x > 0.15 ? "sticking" : "fragmentation"},
          {"settled", s.settled},
          {"fragment_sizes", sizes},
          {"large_fragments", large},
          {"impact_offset", s.b * 1e-5},
          {"clusters",
           {{{"n", s.n_a}, {"filling_factor", 0.2}, {"radius", 1.0e-5}},
            {{"n", s.n_b}, {"filling_factor", 0.18}, {"radius", 0.8e-5}}}},
          {"config",
           {{"collision",
             {{"grains", s.n_a}, {"speed", s.v}, {"impact_parameter", s.b}, {"seed", s.seed},
              {"cluster_kind", "random"}, {"filling_factor", 0.205}}},
            {"material",
             {{"preset", "silica"}, {"grain_radius", kGrainRadius}, {"density", kDensity},
              {"youngs_modulus", 54e9}, {"poisson_ratio", 0.17}, {"surface_energy", kSurfaceEnergy},
              {"damping_time", 0.5e-9}, {"rolling_yield_distance", kRollingYield}}}}}};
}

// A study of these runs, as load_study_results gives it; `points` the
// manifest's varied values per job (default v, b, n and seed).
StudyResults study_of(const std::vector<SyntheticRun>& runs, const std::vector<json>& points = {}) {
  StudyResults s;
  s.manifest = {{"name", "synthetic"}, {"jobs", json::array()}};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SyntheticRun& r = runs[i];
    const std::string id = "job" + std::to_string(i);
    const json point = i < points.size() ? points[i] : json{{"v", r.v}, {"b", r.b}, {"n", r.n_a}, {"seed", r.seed}};
    s.manifest["jobs"].push_back({{"id", id}, {"point", point}});
    s.runs.push_back({id, "", r.n_a, r.v, r.b, r.seed, 0, results_json(r)});
  }
  s.jobs = runs.size();
  return s;
}

double sample_sd(const std::vector<double>& x) {
  const double m = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size() - 1));
}

// Three seeds of 2 x 100 grains at 5 m/s, b = 0: two stick, one fragments;
// the last one's largest fragment has 10 grains (no remnant).
std::vector<SyntheticRun> three_seeds(double b = 0.0) {
  return {{100, 100, 5.0, b, 1, {150, 40, 10}, Large{{100, 50}, 0.30, 1.2e-5, 7e-6}, true,
           Large{{0, 40}, 0.25, 6e-6, 4e-6}},
          {100, 100, 5.0, b, 2, {120, 60, 20}, Large{{40, 80}, 0.26, 1.0e-5, 6e-6}, true,
           Large{{60, 0}, 0.22, 7e-6, 5e-6}},
          {100, 100, 5.0, b, 3, std::vector<std::size_t>(20, 10), std::nullopt}};
}

const OutcomeRow& row_at(const OutcomeTable& t, double b) {
  for (const OutcomeRow& r : t.rows)
    if (r.b && *r.b == b) return r;
  throw std::runtime_error("no row");
}

const OutcomeRow& average_row(const OutcomeTable& t) {
  for (const OutcomeRow& r : t.rows)
    if (!r.b) return r;
  throw std::runtime_error("no average row");
}

TEST(OutcomeTable, ARowOfOneBHoldsTheStatisticsOfItsRuns) {
  const OutcomeTable t = outcome_table(study_of(three_seeds()), "synthetic");
  ASSERT_EQ(t.rows.size(), 2u);  // b = 0 and its average
  const OutcomeRow& r = row_at(t, 0.0);
  EXPECT_EQ(r.partners.n_a, 100u);
  EXPECT_EQ(r.partners.n_b, 100u);
  EXPECT_DOUBLE_EQ(r.partners.mass_ratio(), 1.0);
  EXPECT_EQ(r.partners.cluster_kind, "random");
  EXPECT_EQ(r.partners.material, "silica");
  EXPECT_DOUBLE_EQ(r.partners.filling_factor, 0.205);
  EXPECT_EQ(r.partners.conditions, "");
  EXPECT_DOUBLE_EQ(r.v, 5.0);
  EXPECT_EQ(r.runs, 3u);
  // X = 0.55, 0.30, 0: two of three stick.
  EXPECT_NEAR(r.sticking_probability, 2.0 / 3.0, 1e-12);
  // N1 / 2N and N2 / 2N.
  EXPECT_NEAR(r.m1.mean, (0.75 + 0.60 + 0.05) / 3.0, 1e-12);
  EXPECT_NEAR(r.m1.stdev, sample_sd({0.75, 0.60, 0.05}), 1e-12);
  EXPECT_NEAR(r.m2.mean, (0.20 + 0.30 + 0.05) / 3.0, 1e-12);
  EXPECT_NEAR(r.m2.stdev, sample_sd({0.20, 0.30, 0.05}), 1e-12);
  // Masses in kg.
  EXPECT_NEAR(r.grain_mass / kGrainMass, 1.0, 1e-12);
  EXPECT_NEAR(r.total_mass / (200 * kGrainMass), 1.0, 1e-12);
  EXPECT_NEAR(r.filling_factor_a, 0.2, 1e-12);
  EXPECT_NEAR(r.radius_b, 0.8e-5, 1e-18);
}

TEST(OutcomeTable, TheMassDistributionIsTheMeanFractionOfTheMassPerLog2Bin) {
  const OutcomeTable t = outcome_table(study_of(three_seeds()), "synthetic");
  // 200 grains: bins [1], [2,3], [4,7], [8,15], [16,31], [32,63], [64,127], [128,255].
  ASSERT_EQ(t.bins.count(), 8u);
  EXPECT_EQ(t.bins.low[3], 8u);
  EXPECT_EQ(t.bins.high[3], 15u);
  const OutcomeRow& r = row_at(t, 0.0);
  ASSERT_EQ(r.mass_fraction.size(), 8u);
  // Run 1: 150 in [128,255], 40 in [32,63], 10 in [8,15]; run 2: 120 in
  // [64,127], 60 in [32,63], 20 in [16,31]; run 3: everything in [8,15].
  EXPECT_NEAR(r.mass_fraction[7], 0.75 / 3, 1e-12);
  EXPECT_NEAR(r.mass_fraction[6], 0.60 / 3, 1e-12);
  EXPECT_NEAR(r.mass_fraction[5], (0.20 + 0.30) / 3, 1e-12);
  EXPECT_NEAR(r.mass_fraction[4], 0.10 / 3, 1e-12);
  EXPECT_NEAR(r.mass_fraction[3], (0.05 + 1.0) / 3, 1e-12);
  EXPECT_NEAR(std::accumulate(r.mass_fraction.begin(), r.mass_fraction.end(), 0.0), 1.0, 1e-12);
}

TEST(OutcomeTable, TheRemnantAndTransferAreOverRunsWithALargestFragmentOfMoreThanTenGrains) {
  const OutcomeTable t = outcome_table(study_of(three_seeds()), "synthetic");
  const OutcomeRow& r = row_at(t, 0.0);
  EXPECT_EQ(r.remnant_runs, 2u);
  EXPECT_NEAR(r.remnant_filling_factor.mean, 0.28, 1e-12);
  EXPECT_NEAR(r.remnant_filling_factor.stdev, sample_sd({0.30, 0.26}), 1e-12);
  EXPECT_NEAR(r.remnant_radius.mean, 1.1e-5, 1e-18);
  EXPECT_NEAR(r.remnant_radius_of_gyration.mean, 6.5e-6, 1e-18);
  // Equal partners: the smaller is the one with fewer grains in the largest
  // fragment, b's 50 of 100 in run 1, a's 40 in run 2.
  EXPECT_NEAR(r.transfer_fraction.mean, 0.45, 1e-12);
  EXPECT_NEAR(r.transfer_fraction.stdev, sample_sd({0.5, 0.4}), 1e-12);
  EXPECT_NEAR(r.transfer_mass.mean / kGrainMass, 45.0, 1e-9);
}

TEST(OutcomeTable, UnequalPartnersTransferFromTheSmallerOne) {
  // 200 + 50 grains: the largest fragment holds 190 of a and 30 of b.
  const std::vector<SyntheticRun> runs = {{200, 50, 5.0, 0.0, 1, {220, 20, 10}, Large{{190, 30}}}};
  const OutcomeTable t = outcome_table(study_of(runs), "synthetic");
  const OutcomeRow& r = row_at(t, 0.0);
  EXPECT_DOUBLE_EQ(r.partners.mass_ratio(), 0.25);
  EXPECT_NEAR(r.transfer_fraction.mean, 30.0 / 50.0, 1e-12);
  EXPECT_NEAR(r.transfer_mass.mean / kGrainMass, 30.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.transfer_fraction.stdev, 0.0);  // one run
  EXPECT_NEAR(r.m1.mean, 220.0 / 250.0, 1e-12);
  EXPECT_NEAR(r.total_mass / (250 * kGrainMass), 1.0, 1e-12);
  // N1 / N_larger and the growth efficiency (N1 - N_larger) / N_smaller.
  EXPECT_NEAR(r.largest_over_larger.mean, 220.0 / 200.0, 1e-12);
  EXPECT_NEAR(r.growth_efficiency.mean, (220.0 - 200.0) / 50.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.growth_efficiency.stdev, 0.0);
}

TEST(OutcomeTable, GrowthEfficiencyIsOverEveryRunRemnantOrNot) {
  // The three seeds of 2 x 100: N1 = 150, 120 and 10 (no remnant), so
  // e = 0.5, 0.2, -0.9 and N1 / N_larger = 1.5, 1.2, 0.1.
  const OutcomeTable t = outcome_table(study_of(three_seeds()), "synthetic");
  const OutcomeRow& r = row_at(t, 0.0);
  EXPECT_NEAR(r.growth_efficiency.mean, (0.5 + 0.2 - 0.9) / 3.0, 1e-12);
  EXPECT_NEAR(r.growth_efficiency.stdev, sample_sd({0.5, 0.2, -0.9}), 1e-12);
  EXPECT_NEAR(r.largest_over_larger.mean, (1.5 + 1.2 + 0.1) / 3.0, 1e-12);
  // Equal partners: e = N1/N - 1, i.e. 2 m1 - 1.
  EXPECT_NEAR(r.growth_efficiency.mean, 2.0 * r.m1.mean - 1.0, 1e-12);
  const json row = outcome_table_json(t)["rows"][0];
  EXPECT_NEAR(row["growth_efficiency_mean"].get<double>(), r.growth_efficiency.mean, 1e-12);
  EXPECT_NEAR(row["largest_over_larger_std"].get<double>(), sample_sd({1.5, 1.2, 0.1}), 1e-12);
}

// The Wilson score interval against its published values (5 of 10: [0.2366,
// 0.7634]; 0 of 10: [0, 0.2775]; 1 of 1: [0.2065, 1]), and on the rows: over
// a row's runs, and on the average over b over Kish's effective count.
TEST(OutcomeTable, TheStickingProbabilityHasItsWilsonInterval) {
  EXPECT_NEAR(wilson_interval(0.5, 10).low, 0.2366, 5e-5);
  EXPECT_NEAR(wilson_interval(0.5, 10).high, 0.7634, 5e-5);
  EXPECT_EQ(wilson_interval(0.0, 10).low, 0.0);
  EXPECT_NEAR(wilson_interval(0.0, 10).high, 0.2775, 5e-5);
  EXPECT_NEAR(wilson_interval(1.0, 1).low, 0.2065, 5e-5);
  EXPECT_EQ(wilson_interval(1.0, 1).high, 1.0);
  std::vector<SyntheticRun> runs = three_seeds(0.2);  // two of three stick
  runs.push_back({100, 100, 5.0, 0.5, 1, {190, 10}, Large{{100, 90}}});
  runs.push_back({100, 100, 5.0, 0.8, 1, {100, 100}, Large{{100, 0}}});
  const OutcomeTable t = outcome_table(study_of(runs), "synthetic");
  const Interval r2 = row_at(t, 0.2).sticking_interval, expected = wilson_interval(2.0 / 3.0, 3);
  EXPECT_DOUBLE_EQ(r2.low, expected.low);
  EXPECT_DOUBLE_EQ(r2.high, expected.high);
  // Weights 0.1, 0.5, 0.4 over 3, 1 and 1 runs: n_eff = 1 / (0.01/3 + 0.25 + 0.16).
  const OutcomeRow& avg = average_row(t);
  const Interval a = wilson_interval(avg.sticking_probability, 1.0 / (0.01 / 3.0 + 0.25 + 0.16));
  EXPECT_NEAR(avg.sticking_interval.low, a.low, 1e-12);
  EXPECT_NEAR(avg.sticking_interval.high, a.high, 1e-12);
  EXPECT_LT(avg.sticking_interval.low, avg.sticking_probability);
  EXPECT_GT(avg.sticking_interval.high, avg.sticking_probability);
}

// A row says how many of its verdicts settled: the fraction, area-weighted
// on the average over b, and a flag that is false as soon as one did not.
TEST(OutcomeTable, RowsSayWhetherTheirVerdictsSettled) {
  std::vector<SyntheticRun> runs = three_seeds(0.2);  // all settled
  runs.push_back({100, 100, 5.0, 0.5, 1, {190, 10}, Large{{100, 90}}, false});
  runs.push_back({100, 100, 5.0, 0.5, 2, {180, 20}, Large{{100, 80}}});
  runs.push_back({100, 100, 5.0, 0.8, 1, {100, 100}, Large{{100, 0}}});
  const OutcomeTable t = outcome_table(study_of(runs), "synthetic");
  EXPECT_DOUBLE_EQ(row_at(t, 0.2).settled_fraction, 1.0);
  EXPECT_EQ(row_at(t, 0.2).unsettled_runs, 0u);
  EXPECT_DOUBLE_EQ(row_at(t, 0.5).settled_fraction, 0.5);
  EXPECT_EQ(row_at(t, 0.5).unsettled_runs, 1u);
  // Weights 0.1, 0.5, 0.4 (TheAverageOverBIsAreaWeightedAsTheReports).
  EXPECT_NEAR(average_row(t).settled_fraction, 0.1 + 0.5 * 0.5 + 0.4, 1e-12);
  EXPECT_EQ(average_row(t).unsettled_runs, 1u);
  const json j = outcome_table_json(t);
  std::vector<bool> flags;
  for (const json& row : j.at("rows")) flags.push_back(row.at("all_settled").get<bool>());
  EXPECT_EQ(flags, (std::vector<bool>{true, false, true, false}));  // b = 0.2, 0.5, 0.8, the average
}

TEST(OutcomeTable, TheAverageOverBIsAreaWeightedAsTheReports) {
  // b/R = 0.2, 0.5, 0.8: trapezoid weights of 2x, 2x (dx_left + dx_right)/2 =
  // 0.06, 0.30, 0.24, normalised 0.1, 0.5, 0.4.
  const std::vector<double> w = area_weights({0.2, 0.5, 0.8});
  EXPECT_NEAR(w[0], 0.1, 1e-12);
  EXPECT_NEAR(w[1], 0.5, 1e-12);
  EXPECT_NEAR(w[2], 0.4, 1e-12);
  std::vector<SyntheticRun> runs = three_seeds(0.2);
  runs.push_back({100, 100, 5.0, 0.5, 1, {190, 10}, Large{{100, 90}}});      // sticks, M1 = 0.95
  runs.push_back({100, 100, 5.0, 0.5, 2, {180, 20}, Large{{100, 80}}});      // sticks, M1 = 0.90
  runs.push_back({100, 100, 5.0, 0.8, 1, {100, 100}, Large{{100, 0}}});      // bounces: X = 0
  const OutcomeTable t = outcome_table(study_of(runs), "synthetic");
  ASSERT_EQ(t.rows.size(), 4u);
  const OutcomeRow& avg = average_row(t);
  EXPECT_EQ(t.rows.back().b, std::nullopt);  // the average follows its b rows
  EXPECT_EQ(avg.runs, 6u);
  EXPECT_EQ(avg.b_values, (std::vector<double>{0.2, 0.5, 0.8}));
  EXPECT_FALSE(avg.impact_offset.has_value());
  const OutcomeRow &r2 = row_at(t, 0.2), &r5 = row_at(t, 0.5), &r8 = row_at(t, 0.8);
  EXPECT_NEAR(avg.sticking_probability, 0.1 * (2.0 / 3.0) + 0.5 * 1.0 + 0.4 * 0.0, 1e-12);
  const double m1 = 0.1 * r2.m1.mean + 0.5 * 0.925 + 0.4 * 0.5;
  EXPECT_NEAR(avg.m1.mean, m1, 1e-12);
  // The mixture's standard deviation.
  const double var = 0.1 * (std::pow(r2.m1.stdev, 2) + std::pow(r2.m1.mean - m1, 2)) +
                     0.5 * (std::pow(r5.m1.stdev, 2) + std::pow(0.925 - m1, 2)) +
                     0.4 * (0.0 + std::pow(0.5 - m1, 2));
  EXPECT_NEAR(avg.m1.stdev, std::sqrt(var), 1e-12);
  // The growth efficiency averages alike: equal partners, e = 2 m1 - 1 at every b.
  EXPECT_NEAR(avg.growth_efficiency.mean, 2.0 * m1 - 1.0, 1e-12);
  EXPECT_NEAR(avg.growth_efficiency.stdev, 2.0 * std::sqrt(var), 1e-12);
  for (std::size_t k = 0; k < t.bins.count(); ++k)
    EXPECT_NEAR(avg.mass_fraction[k],
                0.1 * r2.mass_fraction[k] + 0.5 * r5.mass_fraction[k] + 0.4 * r8.mass_fraction[k], 1e-12);
  // Remnants at every b: 2 + 2 + 1 runs.
  EXPECT_EQ(avg.remnant_runs, 5u);
  EXPECT_NEAR(avg.transfer_fraction.mean, 0.1 * 0.45 + 0.5 * 0.85 + 0.4 * 0.0, 1e-12);
}

TEST(OutcomeTable, RemnantsMissingAtOneBLeaveItOutOfTheirAverage) {
  std::vector<SyntheticRun> runs = {{100, 100, 5.0, 0.2, 1, std::vector<std::size_t>(40, 5), std::nullopt},
                                    {100, 100, 5.0, 0.5, 1, {190, 10}, Large{{100, 90}, 0.4}},
                                    {100, 100, 5.0, 0.8, 1, {100, 100}, Large{{100, 0}, 0.2}}};
  const OutcomeTable table = outcome_table(study_of(runs), "synthetic");
  const OutcomeRow& avg = average_row(table);
  EXPECT_EQ(avg.remnant_runs, 2u);
  // Weights 0.5 and 0.4 renormalised to 5/9 and 4/9.
  EXPECT_NEAR(avg.remnant_filling_factor.mean, (0.5 * 0.4 + 0.4 * 0.2) / 0.9, 1e-12);
}

// Fragments whose number per unit size is F(s) = K / s^2 at the bins'
// geometric centres: bin [lo, 2 lo - 1] of width lo holds K lo / (lo (2 lo - 1))
// = K / (2 lo - 1) fragments, to the nearest one.
std::vector<std::size_t> inverse_square_fragments(double k) {
  std::vector<std::size_t> sizes;
  for (std::size_t lo = 1; lo <= 64; lo *= 2) {
    const auto count = static_cast<std::size_t>(std::llround(k / static_cast<double>(2 * lo - 1)));
    sizes.insert(sizes.end(), count, lo);
  }
  return sizes;
}

TEST(OutcomeTable, TheExponentIsTauOfTheNumberPerUnitSize) {
  const std::vector<std::size_t> sizes = inverse_square_fragments(20000.0);
  const std::size_t grains = std::accumulate(sizes.begin(), sizes.end(), std::size_t{0});
  const std::vector<SyntheticRun> runs = {{grains / 2, grains - grains / 2, 5.0, 0.0, 1, sizes, std::nullopt}};
  const OutcomeTable t = outcome_table(study_of(runs), "synthetic");
  const OutcomeRow& r = row_at(t, 0.0);
  // Bins up to s = 100: centres 1, 2.4, ..., 90.2 (7 bins).
  ASSERT_TRUE(r.fit.ok);
  ASSERT_TRUE(r.fit.has_err);
  EXPECT_EQ(r.fit.points, 7);
  EXPECT_NEAR(r.fit.tau, 2.0, 2e-3);
  EXPECT_LT(r.fit.tau_err, 2e-3);
  EXPECT_NEAR(r.number_per_unit_size[0], 20000.0, 1e-9);
  // One b: the average has weight 1 and the same exponent.
  const OutcomeRow& avg = average_row(t);
  EXPECT_DOUBLE_EQ(avg.fit.tau, r.fit.tau);
  EXPECT_DOUBLE_EQ(avg.m1.mean, r.m1.mean);
}

TEST(OutcomeTable, OtherVariedKeysKeepRowsApart) {
  std::vector<SyntheticRun> runs = three_seeds();
  runs.resize(2);
  runs.push_back(runs[0]);
  const std::vector<json> points = {{{"v", 5.0}, {"b", 0.0}, {"boundary", "open"}, {"seed", 1}},
                                    {{"v", 5.0}, {"b", 0.0}, {"boundary", "open"}, {"seed", 2}},
                                    {{"v", 5.0}, {"b", 0.0}, {"collision.boundary", "periodic"}, {"seed", 1}}};
  const OutcomeTable t = outcome_table(study_of(runs, points), "synthetic");
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[0].partners.conditions, "collision.boundary=open");
  EXPECT_EQ(t.rows[0].runs, 2u);
  EXPECT_EQ(t.rows[2].partners.conditions, "collision.boundary=periodic");
  EXPECT_EQ(t.rows[2].runs, 1u);
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, sep);) out.push_back(cell);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

// What a coagulation code needs besides: the fragments without the two
// largest bodies, the second-largest's filling factor and radius, the impact
// energy and its ratio to N E_roll, against the runs they came from.
TEST(OutcomeTable, CoagulationColumnsFromTheRuns) {
  const OutcomeTable t = outcome_table(study_of(three_seeds()), "synthetic");
  const OutcomeRow& r = row_at(t, 0.0);
  // Without N1 and N2: run 1 keeps a 10-grain fragment (0.05 of M), run 2 a
  // 20-grain one (0.10), run 3 eighteen of 10 grains (0.90). Bins [8, 15], [16, 31].
  const std::size_t b10 = t.bins.of(10), b20 = t.bins.of(20);
  EXPECT_NEAR(r.mass_fraction_rest[b10], (0.05 + 0.0 + 0.90) / 3.0, 1e-12);
  EXPECT_NEAR(r.mass_fraction_rest[b20], 0.10 / 3.0, 1e-12);
  double rest = 0.0;
  for (double f : r.mass_fraction_rest) rest += f;
  EXPECT_NEAR(rest, 1.0 - r.m1.mean - r.m2.mean, 1e-12);
  // The second-largest fragment: runs 1 and 2 (40 and 60 grains); run 3's has 10.
  EXPECT_EQ(r.second_runs, 2u);
  EXPECT_NEAR(r.second_filling_factor.mean, 0.235, 1e-12);
  EXPECT_NEAR(r.second_filling_factor.stdev, sample_sd({0.25, 0.22}), 1e-12);
  EXPECT_NEAR(r.second_radius.mean, 6.5e-6, 1e-18);
  // E_imp = (1/2) (m0 100 x 100 / 200) (5 m/s)^2 = 625 m0; N E_roll with N = 200,
  // E_roll = 6 pi^2 gamma (R/2) xi.
  const double e_imp = 625.0 * kGrainMass;
  const double e_roll = 6.0 * std::numbers::pi * std::numbers::pi * kSurfaceEnergy * kGrainRadius / 2.0 * kRollingYield;
  EXPECT_NEAR(r.impact_energy.mean, e_imp, 1e-12 * e_imp);
  EXPECT_EQ(r.impact_energy.stdev, 0.0);
  EXPECT_NEAR(r.impact_energy_per_rolling.mean, e_imp / (200.0 * e_roll), 1e-12 * e_imp / (200.0 * e_roll));
  // The average over one b is that b's row.
  const OutcomeRow& avg = average_row(t);
  EXPECT_NEAR(avg.impact_energy_per_rolling.mean, r.impact_energy_per_rolling.mean, 1e-12 * e_imp / e_roll);
  EXPECT_EQ(avg.second_runs, 2u);
  EXPECT_NEAR(avg.mass_fraction_rest[b10], r.mass_fraction_rest[b10], 1e-15);
  // Without a measured E_break its columns are empty; with one, E_imp / (N E_break).
  EXPECT_FALSE(r.has_break_energy);
  EXPECT_FALSE(avg.has_break_energy);
  const double e_break = 2.7e-17;
  int asked = 0;
  const OutcomeTable with = outcome_table(study_of(three_seeds()), "synthetic", [&](const StudyRun&) {
    ++asked;
    return e_break;
  });
  EXPECT_EQ(asked, 3);
  const OutcomeRow& rb = row_at(with, 0.0);
  ASSERT_TRUE(rb.has_break_energy);
  EXPECT_DOUBLE_EQ(rb.break_energy, e_break);  // the mean of three equal values
  EXPECT_NEAR(rb.impact_energy_per_breaking.mean, e_imp / (200.0 * e_break), 1e-12 * e_imp / (200.0 * e_break));
  EXPECT_TRUE(average_row(with).has_break_energy);
  const json j = outcome_table_json(with);
  EXPECT_DOUBLE_EQ(j["rows"][0]["break_energy"].get<double>(), e_break);
  EXPECT_TRUE(outcome_table_json(t)["rows"][0]["impact_energy_per_breaking_mean"].is_null());
}

// CGS: lengths in cm, masses in g, energies in erg, speeds in cm/s; the
// dimensionless columns and the grain counts as in SI.
TEST(OutcomeTableWriter, CgsScalesTheDimensionalColumnsAndNamesTheirUnits) {
  const OutcomeTable t = outcome_table(study_of(three_seeds()), "synthetic");
  const json si = outcome_table_json(t), cgs = outcome_table_json(t, TableUnits::cgs);
  EXPECT_EQ(si["units"], "SI");
  EXPECT_EQ(cgs["units"], "CGS");
  const auto unit_of = [](const json& j, const std::string& name) {
    for (const auto& c : j["columns"])
      if (c["name"] == name) return c["unit"].get<std::string>();
    return std::string("?");
  };
  for (const auto& [name, unit, factor] :
       {std::tuple{"total_mass", "g", 1e3}, {"radius_a", "cm", 1e2}, {"remnant_radius_mean", "cm", 1e2},
        {"impact_energy_mean", "erg", 1e7}, {"speed", "cm/s", 1e2}, {"transfer_mass_mean", "g", 1e3},
        {"sticking_probability", "1", 1.0}, {"impact_energy_per_rolling_mean", "1", 1.0}, {"grains", "grains", 1.0}}) {
    EXPECT_EQ(unit_of(cgs, name), unit) << name;
    EXPECT_NEAR(cgs["rows"][0][name].get<double>(), factor * si["rows"][0][name].get<double>(),
                1e-12 * factor * std::fabs(si["rows"][0][name].get<double>()))
        << name;
  }
  EXPECT_EQ(unit_of(si, "total_mass"), "kg");
  EXPECT_NE(outcome_table_csv(t, TableUnits::cgs).find(" units=CGS\n"), std::string::npos);
  EXPECT_EQ(parse_table_units("cgs"), TableUnits::cgs);
  EXPECT_THROW(parse_table_units("furlong"), InputError);
}

TEST(OutcomeTableWriter, CsvStartsWithTheSchemaVersionAndHasOneCellPerColumn) {
  const OutcomeTable t = outcome_table(study_of(three_seeds()), "synthetic");
  std::stringstream csv(outcome_table_csv(t));
  std::string schema, study, header, line;
  std::getline(csv, schema);
  std::getline(csv, study);
  std::getline(csv, header);
  EXPECT_EQ(schema, "# dustsim-outcome-table schema_version=5 (docs/tables.md)");
  EXPECT_EQ(study.rfind("# study=synthetic runs=3 jobs=3 dustsim=", 0), 0u) << study;
  const std::vector<std::string> columns = split(header, ',');
  EXPECT_EQ(columns.front(), "grains");
  EXPECT_EQ(columns.back(), "mass_fraction_rest_128_255");
  EXPECT_NE(std::find(columns.begin(), columns.end(), "mass_fraction_128_255"), columns.end());
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    const std::vector<std::string> cells = split(line, ',');
    ASSERT_EQ(cells.size(), columns.size()) << line;
    const auto at = [&](const std::string& name) {
      return cells[std::find(columns.begin(), columns.end(), name) - columns.begin()];
    };
    EXPECT_EQ(at("runs"), "3");
    EXPECT_EQ(at("averaged_over_b"), rows == 0 ? "false" : "true");
    EXPECT_EQ(at("impact_parameter"), rows == 0 ? "0" : "");
    EXPECT_NEAR(std::stod(at("sticking_probability")), 2.0 / 3.0, 1e-9);
    ++rows;
  }
  EXPECT_EQ(rows, 2u);
}

TEST(OutcomeTableWriter, JsonCarriesTheSchemaUnitsBinsAndRows) {
  const OutcomeTable t = outcome_table(study_of(three_seeds()), "synthetic");
  const json j = outcome_table_json(t);
  EXPECT_EQ(j["schema"], "dustsim-outcome-table");
  EXPECT_EQ(j["schema_version"], kOutcomeTableSchemaVersion);
  EXPECT_EQ(j["size_bins"].size(), 8u);
  EXPECT_EQ(j["size_bins"][1]["high"], 3);
  bool has_unit = false;
  for (const auto& c : j["columns"])
    if (c["name"] == "transfer_mass_mean") has_unit = c["unit"] == "kg";
  EXPECT_TRUE(has_unit);
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_EQ(j["rows"][0]["impact_parameter"], 0.0);
  EXPECT_TRUE(j["rows"][1]["impact_parameter"].is_null());
  EXPECT_EQ(j["rows"][0]["mass_fraction"].size(), 8u);
  EXPECT_NEAR(j["rows"][0]["m1_fraction_mean"].get<double>(), 1.4 / 3.0, 1e-12);
}

TEST(OutcomeTableWriter, RowsWithoutRemnantsLeaveTheirCellsEmpty) {
  const std::vector<SyntheticRun> runs = {{100, 100, 5.0, 0.0, 1, std::vector<std::size_t>(40, 5), std::nullopt}};
  const json row = outcome_table_json(outcome_table(study_of(runs), "synthetic"))["rows"][0];
  EXPECT_EQ(row["remnant_runs"], 0);
  EXPECT_TRUE(row["remnant_radius_mean"].is_null());
  EXPECT_TRUE(row["transfer_mass_mean"].is_null());
}

TEST(OutcomeTableErrors, AnUnknownFormatNamesTheOption) {
  EXPECT_EQ(parse_table_format("csv"), TableFormat::csv);
  EXPECT_EQ(parse_table_format("json"), TableFormat::json);
  try {
    parse_table_format("xml");
    FAIL() << "xml accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--format = xml: must be \"csv\" or \"json\"");
  }
}

TEST(OutcomeTableErrors, AStudyWithoutFinishedJobsIsAnInputError) {
  const test::ScratchDir dir("table-no-jobs");
  EXPECT_THROW(load_study_results(dir.path()), InputError);  // no manifest
  StudyResults empty;
  empty.manifest = {{"name", "x"}, {"jobs", json::array()}};
  try {
    outcome_table(empty, dir.path());
    FAIL() << "an empty study gave a table";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no finished jobs"), std::string::npos) << e.what();
  }
}

TEST(OutcomeTableErrors, AResultWithoutTheKeysNamesItsJob) {
  StudyResults s = study_of(three_seeds());
  s.runs[1].result.erase("clusters");
  try {
    outcome_table(s, "study");
    FAIL() << "a results.json without clusters was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("jobs/job1/results.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dustsim
