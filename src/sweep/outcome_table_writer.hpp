#pragma once
// An outcome table as CSV or JSON (docs/tables.md): the same columns, names
// and units in both, from one list.
//   CSV:  line 1 "# dustsim-outcome-table schema_version=5 (docs/tables.md)",
//         line 2 "# study=NAME runs=R jobs=J dustsim=VERSION (GIT)",
//         line 3 the column names, then one line per row; text quoted where
//         it holds a comma or a quote; an empty cell has no value.
//   JSON: {"schema": "dustsim-outcome-table", "schema_version": 5, "study",
//         "runs", "jobs", "code", "units", "size_bins", "columns" (name, unit,
//         definition), "rows"}; a row's mass_fraction is an array over size_bins.
//   CSV line 2 ends with " units=SI" or " units=CGS".
#include <string>

#include <nlohmann/json.hpp>

#include "sweep/outcome_table.hpp"

namespace dustsim {

enum class TableFormat { csv, json };

// The units of the table's dimensional columns: SI (m, kg, J, m/s), or CGS
// for coagulation codes that work in it (cm, g, erg, cm/s).
enum class TableUnits { si, cgs };

// "si" or "cgs"; anything else is an InputError naming --units.
TableUnits parse_table_units(const std::string& name);

// "csv" or "json"; anything else is an InputError naming --format.
TableFormat parse_table_format(const std::string& name);
// The file name extension of a format: "csv" or "json".
std::string table_extension(TableFormat format);

// Every column's name, unit (in `units`) and definition, as the JSON
// table's "columns" lists them: the size bins' columns of a CSV table
// (mass_fraction_LOW_HIGH, mass_fraction_rest_LOW_HIGH) under their
// distribution's name. Python's read_table takes a CSV table's units from it.
nlohmann::json outcome_table_columns(TableUnits units);

std::string outcome_table_csv(const OutcomeTable& table, TableUnits units = TableUnits::si);
nlohmann::json outcome_table_json(const OutcomeTable& table, TableUnits units = TableUnits::si);

// Writes the table to `path` atomically (io/atomic_file.hpp).
void write_outcome_table(const OutcomeTable& table, TableFormat format, const std::string& path,
                         TableUnits units = TableUnits::si);

}  // namespace dustsim
