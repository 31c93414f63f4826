#include "lintel/passages/openings.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <optional>

namespace lintel::passages {

namespace {

constexpr double kWindowLintel = 0.1;  // m of wall a window needs above it
constexpr double kWindowSillColumns =
    0.5;  // fraction of a window's columns with wall seen below it

enum class Cell : std::uint8_t { kUnknown, kSolid, kOccluded, kSeeThrough, kDark };

Cell classify(const CellEvidence* e, const PassageOptions& o) {
  if (!e) return Cell::kUnknown;
  const double solid = e->solid, through = e->see_through, dark = e->dark;
  // A ray that ended in front of the wall (furniture, or another wall between the camera and
  // this one, seen from the next room) says nothing about the cell: the direct rays decide, and
  // the cell is occluded only when too few of them reached it.
  if (e->occluded > 0 && solid + through + dark < o.min_see_through_rays) return Cell::kOccluded;
  if (through >= o.min_see_through_rays && solid < o.tau_rho * (solid + through))
    return Cell::kSeeThrough;
  // No return where the wall should be: glass (a window), or a view past the sensor's range.
  // Alone such cells make only windows; a doorway's dark upper part counts only above a
  // see-through foot (floorOpeningBox).
  if (dark > through && through + dark >= o.min_see_through_rays &&
      solid < o.tau_rho * (solid + through + dark)) {
    return Cell::kDark;
  }
  if (solid > 0) return Cell::kSolid;
  return Cell::kUnknown;
}

// The wall's cells as a dense raster over its extent.
struct Raster {
  int u0 = 0, v0 = 0, cols = 0, rows = 0;
  double cell = 0.05;
  std::vector<Cell> cells;
  Cell at(int c, int r) const {
    return c < 0 || r < 0 || c >= cols || r >= rows ? Cell::kSolid
                                                    : cells[static_cast<std::size_t>(r * cols + c)];
  }
};

Raster rasterise(const WallEvidence& evidence, const mapping::Extent2d& extent,
                 const PassageOptions& o) {
  Raster r;
  r.cell = evidence.cell();
  r.u0 = evidence.index(extent.u_min + 1e-9);
  r.v0 = evidence.index(extent.v_min + 1e-9);
  r.cols = std::max(0, evidence.index(extent.u_max - 1e-9) - r.u0 + 1);
  r.rows = std::max(0, evidence.index(extent.v_max - 1e-9) - r.v0 + 1);
  r.cells.assign(static_cast<std::size_t>(r.cols) * static_cast<std::size_t>(r.rows),
                 Cell::kUnknown);
  for (int row = 0; row < r.rows; ++row) {
    for (int col = 0; col < r.cols; ++col) {
      r.cells[static_cast<std::size_t>(row * r.cols + col)] =
          classify(evidence.find(r.u0 + col, r.v0 + row), o);
    }
  }
  return r;
}

bool isOpen(Cell c) { return c == Cell::kSeeThrough || c == Cell::kDark; }

// Regions of open cells, as lists of (col, row): 8-connected, and bridged across a single cell
// nobody observed (rays sample the wall more sparsely than its grid far from the camera), but
// never across a solid or occluded one.
std::vector<std::vector<std::pair<int, int>>> regions(const Raster& r) {
  std::vector<int> label(r.cells.size(), -1);
  std::vector<std::vector<std::pair<int, int>>> out;
  for (int row = 0; row < r.rows; ++row) {
    for (int col = 0; col < r.cols; ++col) {
      const auto idx = static_cast<std::size_t>(row * r.cols + col);
      if (label[idx] >= 0 || !isOpen(r.cells[idx])) continue;
      std::vector<std::pair<int, int>> region, stack{{col, row}};
      label[idx] = static_cast<int>(out.size());
      while (!stack.empty()) {
        const auto [c, rr] = stack.back();
        stack.pop_back();
        region.push_back({c, rr});
        for (int dr = -2; dr <= 2; ++dr) {
          for (int dc = -2; dc <= 2; ++dc) {
            const int nc = c + dc, nr = rr + dr;
            if (nc < 0 || nr < 0 || nc >= r.cols || nr >= r.rows) continue;
            const auto n = static_cast<std::size_t>(nr * r.cols + nc);
            if (label[n] >= 0 || !isOpen(r.cells[n])) continue;
            const bool far = std::abs(dr) == 2 || std::abs(dc) == 2;
            if (far && r.at(c + dc / 2, rr + dr / 2) != Cell::kUnknown) continue;
            label[n] = label[idx];
            stack.push_back({nc, nr});
          }
        }
      }
      out.push_back(std::move(region));
    }
  }
  return out;
}

// The index range whose counts reach a quarter of the fullest: trims stray cells that a region
// picks up along its edges (mixed cells at jambs, depth-noise tails).
std::pair<int, int> trimmedRange(const std::vector<int>& counts) {
  const int peak = counts.empty() ? 0 : *std::max_element(counts.begin(), counts.end());
  int lo = 0, hi = static_cast<int>(counts.size()) - 1;
  while (lo < hi && counts[static_cast<std::size_t>(lo)] * 4 < peak) ++lo;
  while (hi > lo && counts[static_cast<std::size_t>(hi)] * 4 < peak) --hi;
  return {lo, hi};
}

struct Box {
  int c0, c1, r0, r1;  // inclusive
};

Box trimmedBox(const std::vector<std::pair<int, int>>& region, const Raster& r,
               bool see_through_only) {
  int c_min = r.cols, c_max = -1, r_min = r.rows, r_max = -1;
  for (const auto& [c, row] : region) {
    c_min = std::min(c_min, c), c_max = std::max(c_max, c), r_min = std::min(r_min, row),
    r_max = std::max(r_max, row);
  }
  std::vector<int> per_col(static_cast<std::size_t>(c_max - c_min + 1), 0),
      per_row(static_cast<std::size_t>(r_max - r_min + 1), 0);
  for (const auto& [c, row] : region) {
    if (see_through_only && r.at(c, row) != Cell::kSeeThrough) continue;
    ++per_col[static_cast<std::size_t>(c - c_min)];
    ++per_row[static_cast<std::size_t>(row - r_min)];
  }
  const auto [a, b] = trimmedRange(per_col);
  const auto [e, f] = trimmedRange(per_row);
  return {c_min + a, c_min + b, r_min + e, r_min + f};
}

// The box of a region that reaches the floor. Its see-through cells give its columns and its
// foot: the floor was seen behind the wall there, so the gap is open at the bottom. Above them,
// the region's dark cells in the same columns give its height: rays that passed the wall plane
// and met nothing within the sensor's range (a doorway onto a room deeper than the range shows
// the far floor through its lower part and nothing through its upper part). A dark region with
// no see-through foot (glass, or a view the floor never confirmed) never reaches here.
Box floorOpeningBox(const std::vector<std::pair<int, int>>& region, const Raster& r) {
  const Box foot = trimmedBox(region, r, true);
  std::vector<std::pair<int, int>> columns;
  for (const auto& cr : region) {
    if (cr.first >= foot.c0 && cr.first <= foot.c1 && cr.second >= foot.r0) columns.push_back(cr);
  }
  const Box above = trimmedBox(columns, r, false);
  return {foot.c0, foot.c1, foot.r0, std::max(foot.r1, above.r1)};
}

// The top of column c above its open part (from row `from` up): the lowest solid cell with no
// open cell above it (a stray mixed cell inside the opening has), that is the lintel or the
// arch's underside where rays ended on it (often the only row of wall seen above an opening),
// when it was seen from the opening: the cell under it is open. None when an occluded or
// unobserved cell lies under it (the top was hidden, so it may be lower) or the column reaches
// the wall's top without meeting solid wall.
std::optional<int> seenTop(const Raster& r, int c, int from) {
  int row = std::max(0, from);
  while (row < r.rows && !isOpen(r.at(c, row))) ++row;  // up to the column's open part
  for (; row + 1 < r.rows; ++row) {
    if (r.at(c, row) != Cell::kSolid || isOpen(r.at(c, row + 1))) continue;
    if (!isOpen(r.at(c, row - 1))) return std::nullopt;
    return row;
  }
  return std::nullopt;
}

// The top of an archway rises from its sides to its middle; a doorway's top is flat. Compares
// the median seen top of the middle fifth of the columns with those of the outer fifths (the
// mean of the two, or the one seen). Unseen when the middle's top or both sides' were not seen.
TopShape topShape(const Box& box, const Raster& r, double rise) {
  const int width = box.c1 - box.c0 + 1;
  if (width < 5) return TopShape::kUnseen;
  auto bandTop = [&](int from, int to) -> std::optional<double> {
    std::vector<int> tops;
    for (int c = from; c <= to; ++c) {
      if (const auto t = seenTop(r, c, box.r0)) tops.push_back(*t);
    }
    // Half the band at least: a few columns seen past an occluder's edge are not its top.
    if (tops.empty() || 2 * static_cast<int>(tops.size()) < to - from + 1) return std::nullopt;
    std::nth_element(tops.begin(), tops.begin() + static_cast<std::ptrdiff_t>(tops.size() / 2),
                     tops.end());
    return tops[tops.size() / 2];
  };
  const int band = std::max(1, width / 5), mid = box.c0 + width / 2;
  const auto middle = bandTop(mid - band / 2, mid - band / 2 + band - 1);
  const auto left = bandTop(box.c0, box.c0 + band - 1), right = bandTop(box.c1 - band + 1, box.c1);
  if (!middle || (!left && !right)) return TopShape::kUnseen;
  const double sides = left && right ? (*left + *right) / 2 : (left ? *left : *right);
  return (*middle - sides) * r.cell >= rise ? TopShape::kArched : TopShape::kFlat;
}

// Fraction of the cells just outside the box (within the wall) that nobody saw or that an
// occluder hid: a region bordered by such cells may be larger than it looks.
double unknownBorder(const Box& box, const Raster& r) {
  int total = 0, unknown = 0;
  auto visit = [&](int c, int row) {
    if (c < 0 || row < 0 || c >= r.cols || row >= r.rows) return;
    ++total;
    const Cell cell = r.at(c, row);
    unknown += cell == Cell::kUnknown || cell == Cell::kOccluded;
  };
  for (int c = box.c0 - 1; c <= box.c1 + 1; ++c) visit(c, box.r0 - 1), visit(c, box.r1 + 1);
  for (int row = box.r0; row <= box.r1; ++row) visit(box.c0 - 1, row), visit(box.c1 + 1, row);
  return total == 0 ? 0.0 : static_cast<double>(unknown) / total;
}

// Fraction of the box's columns in which some cell between the ground row and the box's bottom
// is solid wall: a window's sill. A doorway seen only above something (its foot hidden, or
// never in view: the camera walked through it, or looked at it from too close or too far down
// the wall) shows open cells over cells nobody saw, and no wall under them.
double sillFraction(const Box& box, const Raster& r, double ground) {
  const int ground_row = static_cast<int>(std::floor(ground / r.cell)) - r.v0;
  int with_sill = 0;
  for (int c = box.c0; c <= box.c1; ++c) {
    for (int row = box.r0 - 1; row >= std::max(0, ground_row); --row) {
      if (r.at(c, row) == Cell::kSolid) {
        ++with_sill;
        break;
      }
    }
  }
  return static_cast<double>(with_sill) / (box.c1 - box.c0 + 1);
}

OpeningVerdict judge(const Opening& o, double bottom, double below_top, const PassageOptions& opt) {
  const bool deferrable = o.unknown_border >= opt.deferred_unknown_fraction;
  if (bottom <= opt.floor_contact) {
    if (o.width() > opt.opening_max_width) return OpeningVerdict::kRejected;
    if (o.width() >= opt.opening_min_width && o.height() >= opt.opening_min_height)
      return OpeningVerdict::kPassage;
    return deferrable ? OpeningVerdict::kDeferred : OpeningVerdict::kRejected;
  }
  if (bottom >= opt.window_min_sill) {
    // A window has wall above it as well as below: a dark band under the ceiling is not one, and
    // neither is the upper part of a doorway whose foot nobody saw (no sill under it).
    if (o.width() >= opt.window_min_size && o.height() >= opt.window_min_size &&
        below_top >= kWindowLintel && o.sill >= kWindowSillColumns) {
      return OpeningVerdict::kWindow;
    }
    return deferrable ? OpeningVerdict::kDeferred : OpeningVerdict::kRejected;
  }
  return deferrable ? OpeningVerdict::kDeferred : OpeningVerdict::kRejected;
}

}  // namespace

std::vector<Opening> findOpenings(const WallEvidence& evidence,
                                  const mapping::Extent2d& wall_extent, double ground,
                                  const PassageOptions& options) {
  std::vector<Opening> out;
  if (wall_extent.empty) return out;
  const Raster r = rasterise(evidence, wall_extent, options);
  for (const auto& region : regions(r)) {
    if (region.size() < 4) continue;
    const std::size_t see_through =
        static_cast<std::size_t>(std::count_if(region.begin(), region.end(), [&](const auto& cr) {
          return r.at(cr.first, cr.second) == Cell::kSeeThrough;
        }));
    // A region at the floor can only be a passage, and its see-through foot shows it
    // (floorOpeningBox).
    Box box = trimmedBox(region, r, false);
    const double bottom = (r.v0 + box.r0) * r.cell - ground;
    const bool at_floor = bottom <= options.floor_contact;
    if (at_floor) {
      if (see_through < 4) continue;
      box = floorOpeningBox(region, r);
    }
    Opening o;
    o.extent = {(r.u0 + box.c0) * r.cell, (r.u0 + box.c1 + 1) * r.cell, (r.v0 + box.r0) * r.cell,
                (r.v0 + box.r1 + 1) * r.cell, false};
    o.cells = static_cast<int>(region.size());
    o.top = topShape(box, r, options.arch_rise);
    o.unknown_border = unknownBorder(box, r);
    if (!at_floor) o.sill = sillFraction(box, r, ground);
    o.verdict = judge(o, o.extent.v_min - ground, wall_extent.v_max - o.extent.v_max, options);
    // A region at the floor is a passage or nothing: its see-through part may start higher up
    // (dark cells below), but that does not make it a window.
    if (at_floor && o.verdict == OpeningVerdict::kWindow) o.verdict = OpeningVerdict::kRejected;
    out.push_back(o);
  }
  return out;
}

}  // namespace lintel::passages
