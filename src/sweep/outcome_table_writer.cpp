#include "sweep/outcome_table_writer.hpp"

#include <fmt/format.h>

#include <functional>
#include <vector>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/json_report.hpp"

namespace dustsim {

namespace {

using nlohmann::json;

// One column: its name, unit ("1" if dimensionless, "" for text and counts
// without one), definition (docs/tables.md) and value in a row (null: none).
struct Column {
  std::string name, unit, definition;
  std::function<json(const OutcomeRow&)> value;
};

json optional(const std::optional<double>& x) { return x ? json(*x) : json(nullptr); }

// Whether a row has a statistic: always, or only where some of its runs
// have what it describes (a remnant, a second-largest fragment, E_break).
using Present = bool (*)(const OutcomeRow&);
bool always(const OutcomeRow&) { return true; }
bool with_remnant(const OutcomeRow& r) { return r.remnant_runs > 0; }
bool with_second(const OutcomeRow& r) { return r.second_runs > 0; }
bool with_break_energy(const OutcomeRow& r) { return r.has_break_energy; }

// Mean and standard deviation columns of one statistic (null where the row lacks it).
void add_mean_stdev(std::vector<Column>& cols, const std::string& name, const std::string& unit,
                    const std::string& definition, MeanStdev OutcomeRow::*stat, Present present = always) {
  const auto get = [=](double MeanStdev::*part) -> std::function<json(const OutcomeRow&)> {
    return [=](const OutcomeRow& r) { return present(r) ? json((r.*stat).*part) : json(nullptr); };
  };
  cols.push_back({name + "_mean", unit, "mean over runs of " + definition, get(&MeanStdev::mean)});
  cols.push_back({name + "_std", unit, "standard deviation over runs of " + definition, get(&MeanStdev::stdev)});
}

// Every column but the size bins', in table order.
const std::vector<Column>& columns() {
  static const std::vector<Column> cols = [] {
    std::vector<Column> c = {
        {"grains", "grains", "collision.grains, cluster a's grains", [](const OutcomeRow& r) { return json(r.partners.n_a); }},
        {"grains_b", "grains", "collision.grains_b, cluster b's grains", [](const OutcomeRow& r) { return json(r.partners.n_b); }},
        {"mass_ratio", "1", "smaller partner's mass over the larger's",
         [](const OutcomeRow& r) { return json(r.partners.mass_ratio()); }},
        {"cluster_kind", "", "collision.cluster_kind; a/b: cluster a's and b's where collision.cluster_kind_b differs",
         [](const OutcomeRow& r) { return json(r.partners.cluster_kind); }},
        {"material", "", "material.preset", [](const OutcomeRow& r) { return json(r.partners.material); }},
        {"filling_factor_target", "1", "collision.filling_factor, the growth target",
         [](const OutcomeRow& r) { return json(r.partners.filling_factor); }},
        {"conditions", "", "the study's other varied keys, key=value joined by ';'",
         [](const OutcomeRow& r) { return json(r.partners.conditions); }},
        {"speed", "m/s", "collision.speed, the relative speed", [](const OutcomeRow& r) { return json(r.v); }},
        {"averaged_over_b", "", "true: the area-weighted average over impact_parameter_values",
         [](const OutcomeRow& r) { return json(!r.b.has_value()); }},
        {"impact_parameter", "1", "collision.impact_parameter, b/R (empty on averages)", [](const OutcomeRow& r) { return optional(r.b); }},
        {"impact_parameter_values", "1", "the b/R behind the row", [](const OutcomeRow& r) { return json(r.b_values); }},
        {"impact_offset", "m", "impact parameter b, mean over runs (empty on averages)",
         [](const OutcomeRow& r) { return optional(r.impact_offset); }},
        {"runs", "", "runs (seeds) behind the row", [](const OutcomeRow& r) { return json(r.runs); }},
        {"grain_mass", "kg", "m_0 = (4/3) pi r^3 rho", [](const OutcomeRow& r) { return json(r.grain_mass); }},
        {"total_mass", "kg", "M, both partners' mass", [](const OutcomeRow& r) { return json(r.total_mass); }},
        {"filling_factor_a", "1", "cluster a's initial mean local filling factor, mean over runs",
         [](const OutcomeRow& r) { return json(r.filling_factor_a); }},
        {"filling_factor_b", "1", "cluster b's initial mean local filling factor, mean over runs",
         [](const OutcomeRow& r) { return json(r.filling_factor_b); }},
        {"radius_a", "m", "cluster a's initial bounding radius, mean over runs",
         [](const OutcomeRow& r) { return json(r.radius_a); }},
        {"radius_b", "m", "cluster b's initial bounding radius, mean over runs",
         [](const OutcomeRow& r) { return json(r.radius_b); }},
        {"sticking_probability", "1", "fraction of runs with outcome sticking, X = (N1 - N2)/(2N) > 0.15",
         [](const OutcomeRow& r) { return json(r.sticking_probability); }},
        {"sticking_probability_low", "1", "lower end of its 95 % Wilson interval over the row's runs",
         [](const OutcomeRow& r) { return json(r.sticking_interval.low); }},
        {"sticking_probability_high", "1", "upper end of its 95 % Wilson interval over the row's runs",
         [](const OutcomeRow& r) { return json(r.sticking_interval.high); }},
        {"no_contact_probability", "1", "fraction of runs with outcome \"no contact\" (the clusters never touched)",
         [](const OutcomeRow& r) { return json(r.no_contact_probability); }},
        {"settled_fraction", "1",
         "fraction of runs whose outcome settled before the run ended (area-weighted on averages)",
         [](const OutcomeRow& r) { return json(r.settled_fraction); }},
        {"all_settled", "", "true: every run behind the row settled; false: some verdicts may still change",
         [](const OutcomeRow& r) { return json(r.unsettled_runs == 0); }},
    };
    add_mean_stdev(c, "m1_fraction", "1", "the largest fragment's mass over M", &OutcomeRow::m1);
    add_mean_stdev(c, "m2_fraction", "1", "the second-largest fragment's mass over M", &OutcomeRow::m2);
    add_mean_stdev(c, "largest_over_larger", "1",
                   "N1 / N_larger, the largest fragment's mass over the larger partner's",
                   &OutcomeRow::largest_over_larger);
    add_mean_stdev(c, "growth_efficiency", "1",
                   "the growth efficiency (N1 - N_larger) / N_smaller of Wada et al. (2013)",
                   &OutcomeRow::growth_efficiency);
    c.push_back({"tau", "1", "F(s) = C s^-tau fitted to fragments per unit size, log2 bins centred at s <= 100",
                 [](const OutcomeRow& r) { return r.fit.ok ? json(r.fit.tau) : json(nullptr); }});
    c.push_back({"tau_err", "1", "standard error of tau (3 or more bins)",
                 [](const OutcomeRow& r) { return r.fit.has_err ? json(r.fit.tau_err) : json(nullptr); }});
    c.push_back({"tau_points", "", "size bins in the fit", [](const OutcomeRow& r) { return json(r.fit.points); }});
    c.push_back({"remnant_runs", "", "runs whose largest fragment has more than 10 grains",
                 [](const OutcomeRow& r) { return json(r.remnant_runs); }});
    add_mean_stdev(c, "remnant_filling_factor", "1", "the largest fragment's mean local filling factor",
                   &OutcomeRow::remnant_filling_factor, with_remnant);
    add_mean_stdev(c, "remnant_radius", "m", "the largest fragment's bounding radius", &OutcomeRow::remnant_radius,
                   with_remnant);
    add_mean_stdev(c, "remnant_radius_of_gyration", "m", "the largest fragment's radius of gyration",
                   &OutcomeRow::remnant_radius_of_gyration, with_remnant);
    add_mean_stdev(c, "transfer_mass", "kg", "the smaller partner's mass in the largest fragment",
                   &OutcomeRow::transfer_mass, with_remnant);
    add_mean_stdev(c, "transfer_fraction", "1", "the smaller partner's mass in the largest fragment over its mass",
                   &OutcomeRow::transfer_fraction, with_remnant);
    c.push_back({"second_runs", "", "runs whose second-largest fragment has more than 10 grains",
                 [](const OutcomeRow& r) { return json(r.second_runs); }});
    add_mean_stdev(c, "second_filling_factor", "1", "the second-largest fragment's mean local filling factor",
                   &OutcomeRow::second_filling_factor, with_second);
    add_mean_stdev(c, "second_radius", "m", "the second-largest fragment's bounding radius",
                   &OutcomeRow::second_radius, with_second);
    add_mean_stdev(c, "impact_energy", "J", "E_imp = (1/2) mu v^2, mu = m_0 N_a N_b / (N_a + N_b), N_a = grains, N_b = grains_b",
                   &OutcomeRow::impact_energy);
    add_mean_stdev(c, "impact_energy_per_rolling", "1",
                   "E_imp / (N E_roll), N = N_a + N_b, E_roll = 6 pi^2 gamma R_red xi of the run's material",
                   &OutcomeRow::impact_energy_per_rolling);
    c.push_back({"break_energy", "J", "E_break = (m/4) v_frag^2 of the dimer of the runs' material and law",
                 [](const OutcomeRow& r) { return r.has_break_energy ? json(r.break_energy) : json(nullptr); }});
    add_mean_stdev(c, "impact_energy_per_breaking", "1", "E_imp / (N E_break), N = N_a + N_b",
                   &OutcomeRow::impact_energy_per_breaking, with_break_energy);
    return c;
  }();
  return cols;
}

// A column's unit in the table's units and the factor its SI values take.
struct UnitIn {
  std::string unit;
  double factor;
};

UnitIn unit_in(const std::string& si, TableUnits units) {
  if (units == TableUnits::si) return {si, 1.0};
  if (si == "m") return {"cm", 1e2};
  if (si == "kg") return {"g", 1e3};
  if (si == "J") return {"erg", 1e7};
  if (si == "m/s") return {"cm/s", 1e2};
  return {si, 1.0};  // dimensionless, grains, text
}

// A cell's value in the table's units (numbers and lists of numbers scaled).
json scaled(const json& v, double factor) {
  if (factor == 1.0 || v.is_null() || v.is_boolean() || v.is_string()) return v;
  if (v.is_array()) {
    json out = json::array();
    for (const auto& x : v) out.push_back(scaled(x, factor));
    return out;
  }
  return json(v.get<double>() * factor);
}

const char* units_name(TableUnits units) { return units == TableUnits::si ? "SI" : "CGS"; }

// The column name of size bin k of a distribution ("mass_fraction", "mass_fraction_rest").
std::string bin_column(const std::string& distribution, const SizeBins& bins, std::size_t k) {
  return fmt::format("{}_{}_{}", distribution, bins.low[k], bins.high[k]);
}

// The cells joined by `sep`.
std::string join(const std::vector<std::string>& cells, char sep) {
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) out += sep;
    out += cells[i];
  }
  return out;
}

// A CSV cell: numbers with 10 significant digits, text quoted if needed,
// lists joined by ';', null empty.
std::string csv_cell(const json& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_float()) return fmt::format("{:.10g}", v.get<double>());
  if (v.is_number()) return v.dump();
  if (v.is_array()) {
    std::vector<std::string> items;
    for (const auto& x : v) items.push_back(csv_cell(x));
    return join(items, ';');
  }
  const std::string s = v.get<std::string>();
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char ch : s) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

}  // namespace

TableFormat parse_table_format(const std::string& name) {
  if (name == "csv") return TableFormat::csv;
  if (name == "json") return TableFormat::json;
  throw InputError("--format", name, "must be \"csv\" or \"json\"");
}

std::string table_extension(TableFormat format) { return format == TableFormat::csv ? "csv" : "json"; }

TableUnits parse_table_units(const std::string& name) {
  if (name == "si") return TableUnits::si;
  if (name == "cgs") return TableUnits::cgs;
  throw InputError("--units", name, "must be \"si\" or \"cgs\"");
}

std::string outcome_table_csv(const OutcomeTable& table, TableUnits units) {
  const json code = version_json();
  std::string text = fmt::format("# dustsim-outcome-table schema_version={} (docs/tables.md)\n",
                                 kOutcomeTableSchemaVersion);
  text += fmt::format("# study={} runs={} jobs={} dustsim={} ({}) units={}\n", table.study, table.runs, table.jobs,
                      code["version"].get<std::string>(), code["git"].get<std::string>(), units_name(units));
  std::vector<std::string> header;
  for (const Column& c : columns()) header.push_back(c.name);
  for (const char* d : {"mass_fraction", "mass_fraction_rest"})
    for (std::size_t k = 0; k < table.bins.count(); ++k) header.push_back(bin_column(d, table.bins, k));
  text += join(header, ',') + "\n";
  for (const OutcomeRow& r : table.rows) {
    std::vector<std::string> cells;
    for (const Column& c : columns()) cells.push_back(csv_cell(scaled(c.value(r), unit_in(c.unit, units).factor)));
    for (double f : r.mass_fraction) cells.push_back(csv_cell(json(f)));
    for (double f : r.mass_fraction_rest) cells.push_back(csv_cell(json(f)));
    text += join(cells, ',') + "\n";
  }
  return text;
}

json outcome_table_columns(TableUnits units) {
  json cols = json::array();
  for (const Column& c : columns())
    cols.push_back({{"name", c.name}, {"unit", unit_in(c.unit, units).unit}, {"definition", c.definition}});
  cols.push_back({{"name", "mass_fraction"}, {"unit", "1"},
                  {"definition", "mean over runs of the fraction of M in fragments of each size bin"}});
  cols.push_back({{"name", "mass_fraction_rest"}, {"unit", "1"},
                  {"definition", "the same without the two largest fragments"}});
  return cols;
}

json outcome_table_json(const OutcomeTable& table, TableUnits units) {
  json bins = json::array(), rows = json::array();
  for (std::size_t k = 0; k < table.bins.count(); ++k) bins.push_back({{"low", table.bins.low[k]}, {"high", table.bins.high[k]}});
  const json cols = outcome_table_columns(units);
  for (const OutcomeRow& r : table.rows) {
    json row = json::object();
    for (const Column& c : columns()) row[c.name] = scaled(c.value(r), unit_in(c.unit, units).factor);
    row["mass_fraction"] = r.mass_fraction;
    row["mass_fraction_rest"] = r.mass_fraction_rest;
    rows.push_back(std::move(row));
  }
  return {{"schema", "dustsim-outcome-table"},
          {"schema_version", kOutcomeTableSchemaVersion},
          {"study", table.study},
          {"runs", table.runs},
          {"jobs", table.jobs},
          {"code", version_json()},
          {"units", units_name(units)},
          {"size_bins", bins},
          {"columns", cols},
          {"rows", rows}};
}

void write_outcome_table(const OutcomeTable& table, TableFormat format, const std::string& path, TableUnits units) {
  write_text_atomically(path, format == TableFormat::csv ? outcome_table_csv(table, units)
                                                         : outcome_table_json(table, units).dump(2) + "\n");
}

}  // namespace dustsim
