#include "neighbor/cell_table.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace dustsim {

namespace {

// The dense table is used while the bounding box holds at most this many cells
// per grain (plus a floor for small systems): 4 bytes per cell, so at most
// 32 bytes per grain. Two clusters side by side in contact: ~3 cells per grain.
constexpr std::size_t kDenseCellsPerGrain = 8;
constexpr std::size_t kDenseCellsFloor = 1 << 15;

}  // namespace

void CellTable::build(const std::vector<Vec3>& positions, const Box& box, double min_cell_size) {
  box_ = box;
  // At most 2^21 cells per side so that a key fits 21 bits per axis.
  const double n = std::floor(box.side / min_cell_size);
  cells_per_side_ = static_cast<int>(std::clamp(n, 1.0, static_cast<double>(1 << 21)));
  inv_cell_size_ = cells_per_side_ / box.side;

  cell_.resize(positions.size());
  low_ = {cells_per_side_, cells_per_side_, cells_per_side_};
  std::array<int, 3> high{-1, -1, -1};
  for (std::size_t i = 0; i < positions.size(); ++i) {
    std::array<int, 3>& c = cell_[i];
    cell_of(positions[i], c[0], c[1], c[2]);
    for (int a = 0; a < 3; ++a) {
      low_[a] = std::min(low_[a], c[a]);
      high[a] = std::max(high[a], c[a]);
    }
  }
  std::size_t cells = 1;
  for (int a = 0; a < 3; ++a) {
    extent_[a] = positions.empty() ? 0 : high[a] - low_[a] + 1;
    cells *= static_cast<std::size_t>(extent_[a]);
  }
  dense_ = cells <= std::max(kDenseCellsPerGrain * positions.size(), kDenseCellsFloor);
  if (dense_) build_dense(cells);
  else build_hashed();
}

long CellTable::dense_index(int cx, int cy, int cz) const {
  const int x = cx - low_[0], y = cy - low_[1], z = cz - low_[2];
  if (x < 0 || y < 0 || z < 0 || x >= extent_[0] || y >= extent_[1] || z >= extent_[2]) return -1;
  return x + static_cast<long>(extent_[0]) * (y + static_cast<long>(extent_[1]) * z);
}

void CellTable::build_dense(std::size_t cells) {
  // Counting sort by cell; within a cell, grains keep index order (as the
  // hashed layout's sort by key, then index).
  cell_start_.assign(cells + 1, 0);
  for (const auto& c : cell_) ++cell_start_[dense_index(c[0], c[1], c[2]) + 1];
  occupied_ = 0;
  for (std::size_t k = 1; k <= cells; ++k) {
    occupied_ += cell_start_[k] != 0;
    cell_start_[k] += cell_start_[k - 1];
  }
  sorted_.resize(cell_.size());
  next_free_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < cell_.size(); ++i)
    sorted_[next_free_[dense_index(cell_[i][0], cell_[i][1], cell_[i][2])]++] = static_cast<std::uint32_t>(i);
}

void CellTable::build_hashed() {
  keyed_.resize(cell_.size());
  for (std::size_t i = 0; i < cell_.size(); ++i)
    keyed_[i] = {key(cell_[i][0], cell_[i][1], cell_[i][2]), static_cast<std::uint32_t>(i)};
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
  if (dense_) {
    const long k = dense_index(cx, cy, cz);
    if (k < 0) return {};
    return {cell_start_[k], cell_start_[k + 1]};
  }
  const std::uint64_t k = key(cx, cy, cz);
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t s = slot_of(k);; s = (s + 1) & mask) {
    if (slots_[s].key == k) return slots_[s].range;
    if (slots_[s].key == kEmpty) return {};
  }
}

CellTable::Range CellTable::find_run(int x_first, int x_last, int cy, int cz) const {
  if (dense_) {
    x_first = std::max(x_first, low_[0]);
    x_last = std::min(x_last, low_[0] + extent_[0] - 1);
    if (x_first > x_last) return {};
    const long first = dense_index(x_first, cy, cz);
    if (first < 0) return {};
    return {cell_start_[first], cell_start_[first + (x_last - x_first) + 1]};
  }
  // Hashed: sorted by key, x in the lowest bits, so the cells' runs are adjacent.
  Range run{};
  bool any = false;
  for (int x = x_first; x <= x_last; ++x) {
    const Range r = find(x, cy, cz);
    if (r.begin == r.end) continue;
    if (!any) run.begin = r.begin;
    run.end = r.end;
    any = true;
  }
  return run;
}

}  // namespace dustsim
