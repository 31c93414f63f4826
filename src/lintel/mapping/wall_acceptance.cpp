#include "lintel/mapping/wall_acceptance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lintel/core/angles.hpp"

namespace lintel::mapping {

namespace {

constexpr double kQuarterTurn = std::numbers::pi / 2;
// A furniture front's wall rises at least this far above it, and stands at least this far
// behind it (closer, the two are faces of one wall, or one wall fitted twice).
constexpr double kWallAboveFront = 0.3;
constexpr double kMinFrontGap = 0.1;

// a modulo a right angle, in [0, pi/2).
double modQuarter(double a) {
  double m = std::fmod(a, kQuarterTurn);
  if (m < 0) m += kQuarterTurn;
  return m >= kQuarterTurn ? 0.0 : m;  // a tiny negative angle rounds up to a full quarter
}

// Distance between two directions modulo a right angle, in [0, pi/4].
double quarterDistance(double a, double b) {
  const double d = modQuarter(a - b);
  return std::min(d, kQuarterTurn - d);
}

double azimuth(const Eigen::Vector2d& n) { return std::atan2(n.y(), n.x()); }

bool offAxisWithoutStrongEvidence(const WallCandidate& c, std::optional<double> dominant,
                                  const MappingOptions& o) {
  if (!dominant || offAxisAngle(c.normal, *dominant) <= degToRad(o.wall_off_axis_deg)) return false;
  return c.fill() < o.wall_off_axis_min_fill || c.area() < o.wall_off_axis_min_area;
}

// How high a candidate may top out and still be furniture: furniture_max_height for every
// plane, tall_furniture_max_height (shelves, wardrobes) for planes named by geometry alone.
double furnitureTopLimit(const WallCandidate& c, const MappingOptions& o) {
  return c.geometric ? std::max(o.furniture_max_height, o.tall_furniture_max_height)
                     : o.furniture_max_height;
}

// Overlap of c's stretch with w's, both projected on w's direction, m.
double overlapAlong(const WallCandidate& c, const WallCandidate& w) {
  const Eigen::Vector2d along = (w.b - w.a).normalized();
  const double c0 = along.dot(c.a - w.a), c1 = along.dot(c.b - w.a);
  return std::min(std::max(c0, c1), w.length()) - std::max(std::min(c0, c1), 0.0);
}

// A plane that ends at furniture height shortly in front of a taller parallel candidate, along
// the same stretch: the front of a cabinet, counter or shelf standing against that wall.
bool isFurnitureFront(const WallCandidate& c, const std::vector<WallCandidate>& all,
                      const MappingOptions& o) {
  if (c.top - c.floor > furnitureTopLimit(c, o)) return false;
  const Eigen::Vector2d centre = 0.5 * (c.a + c.b);
  for (const WallCandidate& w : all) {
    if (&w == &c || w.top < c.top + kWallAboveFront) continue;
    if (std::abs(w.normal.dot(c.normal)) < std::cos(degToRad(o.wall_angle_deg))) continue;
    // The wall stands behind the front: on the side its normal (towards the camera) points away
    // from.
    if (c.normal.dot(w.a - centre) >= 0) continue;
    const double gap = std::abs(w.normal.dot(centre - w.a));
    if (gap < kMinFrontGap || gap > o.furniture_front_depth) continue;
    if (overlapAlong(c, w) > 0.5 * c.length()) return true;
  }
  return false;
}

// A short plane at right angles to a taller wall, one end against it, ending well below it: the
// side of a shelf or wardrobe standing against that wall. Only for planes named by geometry.
bool isFurnitureSide(const WallCandidate& c, const std::vector<WallCandidate>& all,
                     const MappingOptions& o) {
  if (!c.geometric || c.length() > o.furniture_front_depth ||
      c.top - c.floor > furnitureTopLimit(c, o))
    return false;
  constexpr double kTouch = 0.15;  // m between the side's end and the wall's plane
  for (const WallCandidate& w : all) {
    if (&w == &c || w.top < c.top + kWallAboveFront) continue;
    if (std::abs(w.normal.dot(c.normal)) > std::sin(degToRad(o.wall_angle_deg))) continue;
    for (const Eigen::Vector2d& end : {c.a, c.b}) {
      if (std::abs(w.normal.dot(end - w.a)) > kTouch) continue;
      const double along = (w.b - w.a).normalized().dot(end - w.a);
      if (along > -kTouch && along < w.length() + kTouch) return true;
    }
  }
  return false;
}

// Named by geometry and narrower than any wall piece: a post, a leg, a box's narrow side.
bool tooShort(const WallCandidate& c, const MappingOptions& o) {
  return c.geometric && c.length() < o.wall_min_length;
}

// Seen over: rays passed just above its top edge to surfaces beyond, so it ends there.
bool endsBelowTheCeiling(const WallCandidate& c, const MappingOptions& o) {
  return c.see_through_above >= o.wall_top_see_through;
}

// Seen under: its bottom stands clear of its floor and rays passed below it to surfaces beyond.
bool floatsAboveTheFloor(const WallCandidate& c, const MappingOptions& o) {
  constexpr double kClearOfTheFloor = 0.3;
  return c.bottom - c.floor > kClearOfTheFloor && c.see_through_below >= o.wall_top_see_through;
}

}  // namespace

std::optional<double> dominantDirection(const std::vector<WallCandidate>& walls) {
  if (walls.empty()) return std::nullopt;
  // Support-weighted votes of every wall for each direction within 10 degrees of it (a soft
  // histogram modulo a right angle, 1 degree bins); the best bin wins, refined by the mean of the
  // walls that voted for it.
  constexpr int kBins = 90;
  const double window = degToRad(10.0);
  double best_score = -1;
  double best = 0;
  for (int b = 0; b < kBins; ++b) {
    const double centre = kQuarterTurn * b / kBins;
    double score = 0;
    for (const WallCandidate& w : walls) {
      score +=
          w.support_area * std::max(0.0, 1.0 - quarterDistance(azimuth(w.normal), centre) / window);
    }
    if (score > best_score) best_score = score, best = centre;
  }
  double sum = 0, weight = 0;
  for (const WallCandidate& w : walls) {
    const double d =
        modQuarter(azimuth(w.normal) - best + kQuarterTurn / 2) - kQuarterTurn / 2;  // signed
    if (std::abs(d) > window) continue;
    sum += w.support_area * d, weight += w.support_area;
  }
  return modQuarter(best + (weight > 0 ? sum / weight : 0.0));
}

double offAxisAngle(const Eigen::Vector2d& normal, double dominant) {
  return quarterDistance(azimuth(normal), dominant);
}

std::vector<std::size_t> acceptedWalls(const std::vector<WallCandidate>& candidates,
                                       const MappingOptions& o) {
  const std::optional<double> dominant = dominantDirection(candidates);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const WallCandidate& c = candidates[i];
    if (offAxisWithoutStrongEvidence(c, dominant, o) || tooShort(c, o) ||
        isFurnitureFront(c, candidates, o) || isFurnitureSide(c, candidates, o) ||
        endsBelowTheCeiling(c, o) || floatsAboveTheFloor(c, o)) {
      continue;
    }
    out.push_back(i);
  }
  return out;
}

bool isFurnitureTop(double height, double floor, const MappingOptions& o) {
  const double above = height - floor;
  return above >= o.furniture_min_height && above <= o.furniture_max_height;
}

}  // namespace lintel::mapping
