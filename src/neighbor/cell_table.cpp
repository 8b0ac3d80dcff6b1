#include "neighbor/cell_table.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace dustsim {

void CellTable::build(const std::vector<Vec3>& positions, const Box& box, double min_cell_size) {
  box_ = box;
  // At most 2^21 cells per side so that a key fits 21 bits per axis.
  const double n = std::floor(box.side / min_cell_size);
  cells_per_side_ = static_cast<int>(std::clamp(n, 1.0, static_cast<double>(1 << 21)));
  inv_cell_size_ = cells_per_side_ / box.side;

  keyed_.resize(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    int cx, cy, cz;
    cell_of(positions[i], cx, cy, cz);
    keyed_[i] = {key(cx, cy, cz), static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed_.begin(), keyed_.end());

  sorted_.resize(keyed_.size());
  occupied_ = 0;
  for (std::size_t i = 0; i < keyed_.size(); ++i) {
    sorted_[i] = keyed_[i].second;
    if (i == 0 || keyed_[i].first != keyed_[i - 1].first) ++occupied_;
  }

  // Hash table with load factor <= 1/2.
  const std::size_t capacity = std::bit_ceil(std::max<std::size_t>(2 * occupied_, 16));
  hash_shift_ = 64 - std::countr_zero(capacity);
  slots_.assign(capacity, Slot{kEmpty, {}});
  for (std::size_t i = 0; i < keyed_.size();) {
    std::size_t j = i;
    while (j < keyed_.size() && keyed_[j].first == keyed_[i].first) ++j;
    std::size_t s = slot_of(keyed_[i].first);
    while (slots_[s].key != kEmpty) s = (s + 1) & (capacity - 1);
    slots_[s] = {keyed_[i].first, {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)}};
    i = j;
  }
}

void CellTable::cell_of(const Vec3& p, int& cx, int& cy, int& cz) const {
  auto axis = [&](double x) {
    const int c = static_cast<int>(box_.fold(x) * inv_cell_size_);
    return std::min(c, cells_per_side_ - 1);
  };
  cx = axis(p.x);
  cy = axis(p.y);
  cz = axis(p.z);
}

CellTable::Range CellTable::find(int cx, int cy, int cz) const {
  const std::uint64_t k = key(cx, cy, cz);
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t s = slot_of(k);; s = (s + 1) & mask) {
    if (slots_[s].key == k) return slots_[s].range;
    if (slots_[s].key == kEmpty) return {};
  }
}

}  // namespace dustsim
