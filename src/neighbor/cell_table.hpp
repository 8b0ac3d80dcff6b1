#pragma once
// Spatial binning for a large, mostly empty periodic box without a dense grid.
//
// The box is divided into nc^3 cubic cells no smaller than the cut-off, but only
// occupied cells are stored: grains are sorted by a 64-bit cell key and an
// open-addressing hash table maps each occupied key to its run of grains. Memory
// is O(grains), whatever the box size (a dense grid over the reference 5e-4 m box
// at ~1.6e-6 m cells would hold ~3e7 cells).
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "engine/box.hpp"

namespace dustsim {

class CellTable {
 public:
  struct Range {
    std::uint32_t begin = 0, end = 0;  // into sorted_indices()
  };

  // Bins `positions` into cells of side >= min_cell_size. Reuses its buffers.
  void build(const std::vector<Vec3>& positions, const Box& box, double min_cell_size);

  int cells_per_side() const { return cells_per_side_; }
  // Cell coordinates of a position (folded into the box).
  void cell_of(const Vec3& p, int& cx, int& cy, int& cz) const;
  // Grains in cell (cx, cy, cz), coordinates already folded into [0, nc).
  Range find(int cx, int cy, int cz) const;
  const std::vector<std::uint32_t>& sorted_indices() const { return sorted_; }
  std::size_t occupied_cells() const { return occupied_; }

  static std::uint64_t key(int cx, int cy, int cz) {
    return static_cast<std::uint64_t>(cx) | (static_cast<std::uint64_t>(cy) << 21) |
           (static_cast<std::uint64_t>(cz) << 42);
  }

 private:
  struct Slot {
    std::uint64_t key;
    Range range;
  };
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  std::size_t slot_of(std::uint64_t k) const {
    return static_cast<std::size_t>((k * 0x9E3779B97F4A7C15ull) >> hash_shift_);
  }

  Box box_{1.0};
  int cells_per_side_ = 1;
  double inv_cell_size_ = 1.0;
  int hash_shift_ = 63;
  std::size_t occupied_ = 0;
  std::vector<std::uint32_t> sorted_;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed_;
  std::vector<Slot> slots_;
};

}  // namespace dustsim
