#pragma once
// Strategy II: openings in a wall from its ray evidence. Cells with enough see-through rays and
// little solid support are grouped into connected regions; each region is measured and judged
// by size, shape and floor contact: a passage (doorway or archway), a window (with wall seen
// below and above it), deferred (too small so far, or a window whose sill nobody has seen, but
// bordered by cells nobody has seen, so it may grow) or rejected.
#include <vector>

#include "lintel/mapping/support_grid.hpp"
#include "lintel/passages/passage_options.hpp"
#include "lintel/passages/wall_evidence.hpp"

namespace lintel::passages {

enum class OpeningVerdict { kPassage, kWindow, kDeferred, kRejected };

/// The shape of an opening's top: flat (a doorway), arched (an archway), or not seen well enough
/// to tell (its middle or both its sides hidden or never observed).
enum class TopShape { kFlat, kArched, kUnseen };

struct Opening {
  mapping::Extent2d extent;  ///< in the wall's evidence-grid coordinates (u, v), cell edges
  int cells = 0;
  TopShape top = TopShape::kUnseen;
  double unknown_border = 0;  ///< fraction of the border cells unobserved or occluded
  /// Fraction of its columns with solid wall seen below it (a sill), between the ground and
  /// its bottom; 1 for an opening at the floor, which has none to show.
  double sill = 1;
  OpeningVerdict verdict = OpeningVerdict::kRejected;
  double width() const { return extent.width(); }
  double height() const { return extent.height(); }
};

/// The openings of one wall within `wall_extent` (grid coordinates), judged against the ground
/// at height `ground` (along up).
std::vector<Opening> findOpenings(const WallEvidence& evidence,
                                  const mapping::Extent2d& wall_extent, double ground,
                                  const PassageOptions& options);

}  // namespace lintel::passages
