#include "lintel/mapping/support_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lintel/core/content_version.hpp"

namespace lintel::mapping {

void SupportGrid::add(double u, double v, std::uint32_t count) {
  const auto iu = static_cast<std::int32_t>(std::floor(u / cell_));
  const auto iv = static_cast<std::int32_t>(std::floor(v / cell_));
  const auto [cell, created] = cells_.try_emplace(key(iu, iv), 0);
  cell->second += count;
  column_sums_[iu] += count;
  row_sums_[iv] += count;
  if (created) {
    std::vector<std::int32_t>& rows = column_rows_[iu];
    rows.insert(std::upper_bound(rows.begin(), rows.end(), iv), iv);
  }
  robust_valid_ = false;
  version_ = nextContentVersion();
}

std::uint32_t SupportGrid::countAt(double u, double v) const {
  const auto it = cells_.find(key(static_cast<std::int32_t>(std::floor(u / cell_)),
                                  static_cast<std::int32_t>(std::floor(v / cell_))));
  return it == cells_.end() ? 0 : it->second;
}

Extent2d SupportGrid::extent(std::uint32_t min_count) const {
  Extent2d e;
  forEachCell([&](double u, double v, std::uint32_t count) {
    if (count < min_count) return;
    const double h = cell_ / 2;
    if (e.empty) {
      e = {u - h, u + h, v - h, v + h, false};
      return;
    }
    e.u_min = std::min(e.u_min, u - h), e.u_max = std::max(e.u_max, u + h);
    e.v_min = std::min(e.v_min, v - h), e.v_max = std::max(e.v_max, v + h);
  });
  return e;
}

std::size_t SupportGrid::cellsWithin(const Extent2d& e) const {
  // The same arithmetic as forEachCell's centres, so the same cells count.
  std::size_t n = 0;
  for (const auto& [iu, rows] : column_rows_) {
    const double u = (iu + 0.5) * cell_;
    if (!(u >= e.u_min && u <= e.u_max)) continue;
    const auto lo = std::partition_point(rows.begin(), rows.end(),
                                         [&](std::int32_t iv) { return (iv + 0.5) * cell_ < e.v_min; });
    const auto hi = std::partition_point(lo, rows.end(),
                                         [&](std::int32_t iv) { return (iv + 0.5) * cell_ <= e.v_max; });
    n += static_cast<std::size_t>(hi - lo);
  }
  return n;
}

Extent2d SupportGrid::robustExtent(double fraction, double min_sum) const {
  if (robust_valid_ && robust_fraction_ == fraction && robust_min_sum_ == min_sum) return robust_;
  const auto& columns = column_sums_;
  const auto& rows = row_sums_;
  Extent2d e;
  if (cells_.empty()) return e;
  // False when no column (row) reaches min_sum: then nothing is supported well enough.
  auto range = [&](const std::unordered_map<std::int32_t, std::uint64_t>& sums, double& lo,
                   double& hi) {
    std::uint64_t peak = 0;
    for (const auto& [i, c] : sums) peak = std::max(peak, c);
    std::int32_t first = std::numeric_limits<std::int32_t>::max(),
                 last = std::numeric_limits<std::int32_t>::min();
    for (const auto& [i, c] : sums) {
      if (static_cast<double>(c) >= std::max(min_sum, fraction * static_cast<double>(peak))) {
        first = std::min(first, i), last = std::max(last, i);
      }
    }
    if (first > last) return false;
    lo = first * cell_;
    hi = (last + 1) * cell_;
    return true;
  };
  e.empty = !range(columns, e.u_min, e.u_max) || !range(rows, e.v_min, e.v_max);
  if (e.empty) e = Extent2d{};
  robust_ = e;
  robust_fraction_ = fraction;
  robust_min_sum_ = min_sum;
  robust_valid_ = true;
  return e;
}

}  // namespace lintel::mapping
