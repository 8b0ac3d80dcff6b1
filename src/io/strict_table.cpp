#include "io/strict_table.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string_view>

#include "core/error.hpp"

namespace dustsim {

std::string describe_node(const toml::node& node) {
  std::ostringstream s;
  if (node.is_table()) return "(a table)";
  if (node.is_array()) return "(an array)";
  node.visit([&](auto&& v) { s << v; });
  return s.str();
}

long long integer_value(const std::string& key, const toml::node& n) {
  if (n.is_integer()) return *n.value<long long>();
  bool out_of_range = false;
  if (n.is_floating_point()) {
    // 2^63 is the first double past the range; every whole double below it converts exactly.
    const double d = *n.value<double>();
    if (std::isfinite(d) && d == std::floor(d) && std::abs(d) < 0x1p63) return static_cast<long long>(d);
    out_of_range = std::isfinite(d) && d == std::floor(d);
  } else if (const toml::value<std::string>* text = n.as_string()) {
    const std::string_view s = text->get();
    const std::string_view digits = s.substr(!s.empty() && (s[0] == '-' || s[0] == '+') ? 1 : 0);
    out_of_range =
        !digits.empty() && std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
  }
  if (out_of_range)
    throw InputError(key, describe_node(n),
                     "is outside the integers a key holds, -2^63 to 2^63 - 1 (9223372036854775807)");
  throw InputError(key, describe_node(n), "must be an integer");
}

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string nearest_key(const std::string& key, const std::vector<std::string>& candidates) {
  // Smallest edit distance; ties go to the longest common prefix (sped -> speed, not seed).
  auto common_prefix = [&](const std::string& c) {
    std::size_t n = 0;
    while (n < key.size() && n < c.size() && key[n] == c[n]) ++n;
    return n;
  };
  std::string best;
  std::size_t best_d = std::max<std::size_t>(3, key.size() / 3) + 1, best_prefix = 0;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(key, c), prefix = common_prefix(c);
    if (d < best_d || (d == best_d && prefix > best_prefix)) {
      best_d = d;
      best_prefix = prefix;
      best = c;
    }
  }
  return best;
}

StrictTable::StrictTable(const toml::table* table, std::string prefix) : table_(table), prefix_(std::move(prefix)) {}

std::string StrictTable::full_key(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

bool StrictTable::has(const std::string& key) const { return table_ && table_->contains(key); }

const toml::node* StrictTable::lookup(const std::string& key) {
  known_.insert(key);
  return table_ ? table_->get(key) : nullptr;
}

void StrictTable::read(const std::string& key, double& out) {
  const toml::node* n = lookup(key);
  if (!n) return;
  if (auto v = n->value<double>(); v && (n->is_floating_point() || n->is_integer())) {
    out = *v;
    return;
  }
  throw InputError(full_key(key), describe_node(*n), "must be a number");
}

void StrictTable::read(const std::string& key, bool& out) {
  const toml::node* n = lookup(key);
  if (!n) return;
  if (!n->is_boolean()) throw InputError(full_key(key), describe_node(*n), "must be true or false");
  out = *n->value<bool>();
}

void StrictTable::read(const std::string& key, std::string& out) {
  const toml::node* n = lookup(key);
  if (!n) return;
  if (!n->is_string()) throw InputError(full_key(key), describe_node(*n), "must be a string (in quotes)");
  out = *n->value<std::string>();
}

void StrictTable::read(const std::string& key, long long& out) {
  const toml::node* n = lookup(key);
  if (!n) return;
  out = integer_value(full_key(key), *n);
}

void StrictTable::read(const std::string& key, std::vector<double>& out) {
  const toml::node* n = lookup(key);
  if (!n) return;
  const toml::array* a = n->as_array();
  if (!a) throw InputError(full_key(key), describe_node(*n), "must be an array of numbers, e.g. [1e-6, 2e-6]");
  std::vector<double> values;
  for (const toml::node& item : *a) {
    if (!item.is_number()) throw InputError(full_key(key), describe_node(item), "array elements must be numbers");
    values.push_back(*item.value<double>());
  }
  out = std::move(values);
}

StrictTable StrictTable::sub(const std::string& key) {
  const toml::node* n = lookup(key);
  if (n && !n->is_table()) throw InputError(full_key(key), describe_node(*n), "must be a table ([" + full_key(key) + "])");
  return StrictTable(n ? n->as_table() : nullptr, full_key(key));
}

void StrictTable::finish() const {
  if (!table_) return;
  const std::vector<std::string> valid(known_.begin(), known_.end());
  for (const auto& [k, node] : *table_) {
    const std::string key(k.str());
    if (known_.count(key)) continue;
    std::string allowed = "unknown key";
    const std::string near = nearest_key(key, valid);
    if (!near.empty()) allowed += "; did you mean " + full_key(near) + "?";
    std::string list;
    for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
    allowed += " (valid keys" + std::string(prefix_.empty() ? "" : " in [" + prefix_ + "]") + ": " + list + ")";
    throw InputError(full_key(key), describe_node(node), allowed);
  }
}

}  // namespace dustsim
