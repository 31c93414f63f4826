#pragma once
// A bounded-memory record of where a planar entity has been observed: counts per cell of a 2D
// grid in the entity's own coordinates (u along it, v up for walls and doors). Memory grows with
// the entity's area, never with the number of observations.
#include <cstdint>
#include <unordered_map>
#include <vector>
#include <map>

#include <Eigen/Core>

#include "lintel/core/plane_accumulator.hpp"

namespace lintel::mapping {

struct Extent2d {
  double u_min = 0, u_max = 0, v_min = 0, v_max = 0;
  bool empty = true;
  double width() const { return empty ? 0.0 : u_max - u_min; }
  double height() const { return empty ? 0.0 : v_max - v_min; }
};

class SupportGrid {
 public:
  explicit SupportGrid(double cell = 0.05) : cell_(cell) {}

  void add(double u, double v, std::uint32_t count = 1);
  /// Bounding box of the cells observed at least `min_count` times (cell edges).
  Extent2d extent(std::uint32_t min_count = 1) const;
  /// Bounding box of the columns (u) and rows (v) whose summed counts reach `fraction` of the
  /// fullest column's (row's), and at least `min_sum`: robust to the stray points of
  /// depth-noise tails.
  Extent2d robustExtent(double fraction, double min_sum = 0) const;
  std::uint32_t countAt(double u, double v) const;
  /// The number of cells whose centre lies in `e` (edges included): a pass over the columns,
  /// not over the cells (a 50 m wall has tens of thousands of cells, a thousand columns).
  std::size_t cellsWithin(const Extent2d& e) const;
  std::size_t cellCount() const { return cells_.size(); }
  double cell() const { return cell_; }
  /// Changes with every add (core/content_version.hpp): what was computed from the cells at
  /// one version holds until the next.
  std::uint64_t version() const { return version_; }

  /// Calls f(u_centre, v_centre, count) for every cell.
  template <typename F>
  void forEachCell(F&& f) const {
    for (const auto& [key, count] : cells_) {
      const auto iu = static_cast<std::int32_t>(key >> 32),
                 iv = static_cast<std::int32_t>(key & 0xFFFFFFFFu);
      f((iu + 0.5) * cell_, (iv + 0.5) * cell_, count);
    }
  }

 private:
  static std::uint64_t key(std::int32_t iu, std::int32_t iv) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(iu)) << 32) |
           static_cast<std::uint32_t>(iv);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::uint32_t> cells_;
  // Kept as cells are added, so that robustExtent and cellsWithin need no pass over the cells:
  // each column's and row's summed count, and each column's rows in increasing order.
  std::unordered_map<std::int32_t, std::uint64_t> column_sums_, row_sums_;
  std::map<std::int32_t, std::vector<std::int32_t>> column_rows_;
  std::uint64_t version_ = 0;
  // robustExtent is asked for far more often than cells change: it is cached.
  mutable bool robust_valid_ = false;
  mutable double robust_fraction_ = 0, robust_min_sum_ = 0;
  mutable Extent2d robust_;
};

}  // namespace lintel::mapping
