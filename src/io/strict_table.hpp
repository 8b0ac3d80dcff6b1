#pragma once
// Reads a TOML table strictly: each value must have the right type, every key
// read is remembered, and finish() rejects the keys nobody asked for, suggesting
// the nearest valid one. Nothing silently defaults: a missing key keeps the
// caller's documented default only where the caller says it may.
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace dustsim {

class StrictTable {
 public:
  // `prefix` names the table in messages ("material" gives "material.density").
  StrictTable(const toml::table* table, std::string prefix);

  bool has(const std::string& key) const;
  // Each reads `key` into `out` if present (keeping `out` otherwise); throws
  // InputError if present with the wrong type. Integers are accepted as reals.
  void read(const std::string& key, double& out);
  void read(const std::string& key, bool& out);
  void read(const std::string& key, std::string& out);
  void read(const std::string& key, long long& out);
  void read(const std::string& key, std::vector<double>& out);  // an array of numbers
  // A sub-table; an absent one reads as empty.
  StrictTable sub(const std::string& key);
  // Marks `key` as known whatever it holds (the caller reads it itself).
  void lookup_any(const std::string& key) { lookup(key); }

  // Throws InputError for the first key present but never read.
  void finish() const;

  std::string full_key(const std::string& key) const;

 private:
  const toml::node* lookup(const std::string& key);

  const toml::table* table_;
  std::string prefix_;
  std::set<std::string> known_;
};

// A value as an error message shows it: the TOML text, "(a table)", "(an array)".
std::string describe_node(const toml::node& node);

// The value of an integer key: a TOML integer, or a whole number written as a
// float (2e3) that a long long holds. Otherwise an InputError naming `key`:
// "must be an integer", or for digits beyond the 64-bit range (2^64, which
// the override parser keeps as text), the range a key holds.
long long integer_value(const std::string& key, const toml::node& node);

// The key of `candidates` nearest to `key` by edit distance ("" if none is close).
std::string nearest_key(const std::string& key, const std::vector<std::string>& candidates);

}  // namespace dustsim
