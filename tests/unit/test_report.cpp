// The study report (docs/sweeps.md): v / v_frag in the reference's unit,
// report.v_frag = 0.17 m/s, with the measured dimer break-up speed beside
// it; a report per variant; tau fitted to each seed beside the pooled fit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "support/temp_path.hpp"
#include "sweep/fragment_statistics.hpp"
#include "sweep/report.hpp"

namespace dustsim {
namespace {

// A finished job's results.json with the keys the report reads (v = 3.4 m/s).
void write_result(const test::ScratchDir& dir, const std::string& id, double filling_factor = 0.3,
                  const nlohmann::json& fragment_sizes = {150, 40, 10}) {
  std::filesystem::create_directories(dir / ("jobs/" + id));
  const nlohmann::json result = {
      {"n1", 150}, {"n2", 40}, {"n_s", 0.05}, {"x", 0.55}, {"outcome", "sticking"}, {"filling_factor", filling_factor},
      {"fragment_count", fragment_sizes.size()}, {"fragment_sizes", fragment_sizes},
      {"clusters", {{{"contacts", 100}, {"filling_factor", 0.2}}, {{"contacts", 100}, {"filling_factor", 0.2}}}},
      {"config", {{"collision", {{"grains", 100}, {"speed", 3.4}, {"impact_parameter", 0.0}, {"seed", 1}}}}}};
  std::ofstream(dir / ("jobs/" + id + "/results.json")) << result.dump();
}

// A study folder with one finished job at v = 3.4 m/s.
void write_study(const test::ScratchDir& dir, const std::string& config_toml) {
  const nlohmann::json manifest = {{"name", "unit"}, {"jobs", {{{"id", "a"}}}}, {"config_toml", config_toml}};
  std::ofstream(dir / "manifest.json") << manifest.dump();
  write_result(dir, "a");
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The report with the default law's measured dimer break-up beside the unit.
void write_dimer_report(const test::ScratchDir& dir) {
  const StudyResults study = load_study_results(dir.path());
  write_report(study, dir.path(),
               [](const Config& c) { return find_fragmentation_velocity(c.material, c.model, 1e-4); });
}

// The v_over_vfrag cell of tau.csv's first row.
double v_over_vfrag(const test::ScratchDir& dir) {
  std::istringstream csv(read(dir / "report/tau.csv"));
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  for (int comma = 0; comma < 3; ++comma) row = row.substr(row.find(',') + 1);
  return std::stod(row.substr(0, row.find(',')));
}

// The unit is the measured relative v_frag of the study's material (silica
// as run: 0.1717 m/s, docs/model.md), with the reference's 0.17 m/s beside it.
TEST(Report, VelocitiesAreInTheMeasuredDimerUnitWithTheReferencesBeside) {
  const test::ScratchDir dir("report-unit");
  write_study(dir, "");
  write_dimer_report(dir);
  const nlohmann::json constants = nlohmann::json::parse(read(dir / "report/constants.json"));
  const double unit = constants["v_frag"].get<double>();
  EXPECT_DOUBLE_EQ(unit, constants["v_frag_dimer_relative"].get<double>());
  EXPECT_NEAR(unit, 0.1717, 0.0005);  // the bisection's bracket is 1e-4 m/s
  EXPECT_NEAR(constants["v_frag_dimer_per_grain"].get<double>(), unit / 2, 1e-12);
  EXPECT_DOUBLE_EQ(constants["v_frag_reference"].get<double>(), 0.17);
  EXPECT_EQ(constants["material_reading"], "as run");
  EXPECT_NEAR(v_over_vfrag(dir), 3.4 / unit, 1e-4);  // 19.8 v_frag
  const std::string summary = read(dir / "report/summary.md");
  EXPECT_NE(summary.find("v_frag = 0.1717 m/s (the measured relative v_frag"), std::string::npos) << summary;
  EXPECT_NE(summary.find("the reference's unit: 0.17 m/s"), std::string::npos) << summary;
  EXPECT_NE(summary.find("silica as run"), std::string::npos) << summary;
}

TEST(Report, AnotherUnitIsTakenFromTheStudysConfiguration) {
  const test::ScratchDir dir("report-other-unit");
  write_study(dir, "[report]\nv_frag = 0.31\n");
  write_dimer_report(dir);
  EXPECT_NEAR(v_over_vfrag(dir), 3.4 / 0.31, 1e-4);
}

// Jobs that differ in a key besides v, b, n and the seed (here the contact
// law) are variants, not seeds of one point: each gets its own report in
// report/<variant>/ with its own runs and its own law's dimer break-up
// (ringl2012 0.310 m/s, jkr-dt 0.360 m/s relative: docs/model.md), and
// report/summary.md lists them. Pooled, the two filling factors would have
// made one point of two runs.
TEST(Report, VariantsOfAStudyGetAReportEach) {
  const test::ScratchDir dir("report-variants");
  nlohmann::json jobs = nlohmann::json::array();
  for (const char* law : {"ringl2012", "jkr-dt"})
    jobs.push_back({{"id", std::string(law) + "_s1"},
                    {"overrides", {std::string("model.contact='") + law + "'", "v=3.4", "seed=1"}},
                    {"point", {{"model.contact", law}, {"v", 3.4}, {"seed", 1}}}});
  std::ofstream(dir / "manifest.json") << nlohmann::json{{"name", "laws"}, {"jobs", jobs}, {"config_toml", ""}}.dump();
  write_result(dir, "ringl2012_s1", 0.30);
  write_result(dir, "jkr-dt_s1", 0.26);
  const StudyResults study = load_study_results(dir.path());
  ASSERT_EQ(study.variants.size(), 2u);
  EXPECT_EQ(study.variants[1].label, "model.contact=jkr-dt");
  EXPECT_EQ(study.variants[1].base.model.contact, "jkr-dt");
  const ReportSummary r = write_report(
      study, dir.path(), [](const Config& c) { return find_fragmentation_velocity(c.material, c.model, 1e-4); });
  ASSERT_EQ(r.table_dirs.size(), 2u);
  const std::string summary = read(dir / "report/summary.md");
  EXPECT_NE(summary.find("model.contact=jkr-dt | 1 of 1"), std::string::npos) << summary;
  const std::string jkr_dir = "report/contact-jkr-dt";
  EXPECT_NE(read(dir / (jkr_dir + "/by_vb.csv")).find(",1,0.05,"), std::string::npos);  // one run at this point
  EXPECT_NE(read(dir / (jkr_dir + "/runs.csv")).find("jkr-dt_s1"), std::string::npos);
  EXPECT_EQ(read(dir / (jkr_dir + "/runs.csv")).find("ringl2012_s1"), std::string::npos);
  const nlohmann::json jkr = nlohmann::json::parse(read(dir / (jkr_dir + "/constants.json")));
  const nlohmann::json ringl = nlohmann::json::parse(read(dir / "report/contact-ringl2012/constants.json"));
  // At gamma = 0.025 J/m^2 (docs/model.md, "The jkr-dt law" and "The reference as run").
  EXPECT_NEAR(jkr["v_frag_dimer_relative"].get<double>(), 0.1976, 0.0005);
  EXPECT_NEAR(ringl["v_frag_dimer_relative"].get<double>(), 0.1717, 0.0005);
}

// The lines of a CSV table after its header, each split at commas.
std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream cell_in(line);
    std::string cell;
    while (std::getline(cell_in, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

// Two seeds of one point whose fragments fill only the bins [1] and [2, 3]
// (geometric centres 1 and sqrt 6): seed 1 four single grains and two dimers,
// F = (4, 1), seed 2 eight and two, F = (8, 1). Through two points the fit
// is exact, tau = ln(F(1) / F(2)) / ln(sqrt 6): ln 4 / ln sqrt 6 = 1.5474 and
// ln 8 / ln sqrt 6 = 2.3211 for the seeds' own fits (mean 1.9343, sample
// standard deviation ln 2 / ln sqrt 6 / sqrt 2 = 0.5471), and the pooled
// distribution F = (6, 1) gives exactly 2.
TEST(Report, TauIsFittedToEachSeedBesideThePooledDistribution) {
  const test::ScratchDir dir("report-seed-tau");
  nlohmann::json jobs = nlohmann::json::array();
  for (int seed : {1, 2})
    jobs.push_back({{"id", fmt::format("s{}", seed)},
                    {"overrides", {"v=3.4", fmt::format("seed={}", seed)}},
                    {"point", {{"v", 3.4}, {"seed", seed}}}});
  std::ofstream(dir / "manifest.json") << nlohmann::json{{"name", "seeds"}, {"jobs", jobs}, {"config_toml", ""}}.dump();
  write_result(dir, "s1", 0.3, {1, 1, 1, 1, 2, 2});
  write_result(dir, "s2", 0.3, {1, 1, 1, 1, 1, 1, 1, 1, 2, 2});
  write_dimer_report(dir);
  const double log_centre = std::log(std::sqrt(6.0));
  const auto tau_rows = csv_rows(read(dir / "report/tau.csv"));
  ASSERT_EQ(tau_rows.size(), 2u);  // b = 0 and the average over b
  const auto& pooled = tau_rows[0];
  ASSERT_EQ(pooled.size(), 14u);
  EXPECT_EQ(pooled[2], "0");
  EXPECT_NEAR(std::stod(pooled[4]), 2.0, 1e-5);  // 6 significant digits written
  EXPECT_EQ(pooled[8], "2");                     // both seeds fitted
  EXPECT_NEAR(std::stod(pooled[9]), 0.5 * (std::log(4.0) + std::log(8.0)) / log_centre, 1e-5);
  EXPECT_NEAR(std::stod(pooled[10]), std::log(2.0) / log_centre / std::sqrt(2.0), 1e-3);  // 3 digits written
  EXPECT_EQ(tau_rows[1][2], "avg");
  EXPECT_EQ(tau_rows[1][8], "0");  // no seed fits for the average over b
  const auto run_rows = csv_rows(read(dir / "report/tau_runs.csv"));
  ASSERT_EQ(run_rows.size(), 2u);
  EXPECT_EQ(run_rows[0][0], "s1");
  EXPECT_NEAR(std::stod(run_rows[0][5]), std::log(4.0) / log_centre, 1e-5);
  EXPECT_EQ(run_rows[0][6], "");   // no error from two points
  EXPECT_EQ(run_rows[0][7], "2");  // bins fitted
  EXPECT_EQ(run_rows[1][0], "s2");
  EXPECT_NEAR(std::stod(run_rows[1][5]), std::log(8.0) / log_centre, 1e-5);
  // The literal reading, the number of fragments of each size: seed 1 has
  // F(1) = 4, F(2) = 2 (tau = ln 2 / ln 2 = 1), seed 2 F(1) = 8, F(2) = 2
  // (tau = 2); pooled, F(1) = 6, F(2) = 2 (tau = ln 3 / ln 2).
  ASSERT_EQ(run_rows[0].size(), 11u);
  EXPECT_NEAR(std::stod(run_rows[0][8]), 1.0, 1e-5);
  EXPECT_EQ(run_rows[0][10], "2");
  EXPECT_NEAR(std::stod(run_rows[1][8]), 2.0, 1e-5);
  EXPECT_NEAR(std::stod(pooled[11]), std::log(3.0) / std::log(2.0), 1e-5);
  EXPECT_EQ(pooled[13], "2");
}

// The literal reading fits the number of fragments of each size n <= 100 with
// sizes that hold none left out: 3600 / n^2 fragments of each size n that
// divides 60 (12 sizes, none of the others) is a power law of tau = 2 exactly,
// while the log2 bins, which average the empty sizes in, give another slope.
TEST(Report, LiteralTauFitsEachSizeLeavingOutSizesWithoutFragments) {
  nlohmann::json sizes = nlohmann::json::array();
  for (int n = 1; n <= 60; ++n)
    if (60 % n == 0)
      for (int k = 0; k < 3600 / (n * n); ++k) sizes.push_back(n);
  const std::vector<double> literal = number_per_size(sizes);
  ASSERT_EQ(literal.size(), 100u);
  EXPECT_EQ(literal[0], 3600.0);
  EXPECT_EQ(literal[6], 0.0);  // n = 7
  EXPECT_EQ(literal[59], 1.0);  // n = 60
  std::vector<double> normalised(literal.size());
  for (std::size_t k = 0; k < literal.size(); ++k) normalised[k] = literal[k] / literal[0];
  const PowerLawFit fit = fit_power_law(literal_sizes(), normalised);
  EXPECT_EQ(fit.points, 12);
  EXPECT_NEAR(fit.tau, 2.0, 1e-12);
  EXPECT_NEAR(fit.tau_err, 0.0, 1e-9);
  const SizeBins bins(120);
  const PowerLawFit binned = fit_power_law(bins.centres(), number_per_unit_size(sizes, bins));
  EXPECT_GT(std::abs(binned.tau - 2.0), 0.1);
}

}  // namespace
}  // namespace dustsim
