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

bool offAxisWithoutStrongEvidence(const WallCandidate& c, std::optional<double> dominant, const MappingOptions& o) {
  if (!dominant || offAxisAngle(c.normal, *dominant) <= degToRad(o.wall_off_axis_deg)) return false;
  return c.fill() < o.wall_off_axis_min_fill || c.area() < o.wall_off_axis_min_area;
}

// A plane that ends at furniture height shortly in front of a taller parallel candidate, along
// the same stretch: the front of a cabinet or counter standing against that wall.
bool isFurnitureFront(const WallCandidate& c, const std::vector<WallCandidate>& all, const MappingOptions& o) {
  if (c.top - c.floor > o.furniture_max_height) return false;
  const Eigen::Vector2d centre = 0.5 * (c.a + c.b);
  for (const WallCandidate& w : all) {
    if (&w == &c || w.top < c.top + kWallAboveFront) continue;
    if (std::abs(w.normal.dot(c.normal)) < std::cos(degToRad(o.wall_angle_deg))) continue;
    // The wall stands behind the front: on the side its normal (towards the camera) points away from.
    if (c.normal.dot(w.a - centre) >= 0) continue;
    const double gap = std::abs(w.normal.dot(centre - w.a));
    if (gap < kMinFrontGap || gap > o.furniture_front_depth) continue;
    // Overlap along the wall, both stretches projected on w's direction.
    const Eigen::Vector2d along = (w.b - w.a).normalized();
    const double c0 = along.dot(c.a - w.a), c1 = along.dot(c.b - w.a);
    const double overlap = std::min(std::max(c0, c1), w.length()) - std::max(std::min(c0, c1), 0.0);
    if (overlap > 0.5 * c.length()) return true;
  }
  return false;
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
      score += w.support_area * std::max(0.0, 1.0 - quarterDistance(azimuth(w.normal), centre) / window);
    }
    if (score > best_score) best_score = score, best = centre;
  }
  double sum = 0, weight = 0;
  for (const WallCandidate& w : walls) {
    const double d = modQuarter(azimuth(w.normal) - best + kQuarterTurn / 2) - kQuarterTurn / 2;  // signed
    if (std::abs(d) > window) continue;
    sum += w.support_area * d, weight += w.support_area;
  }
  return modQuarter(best + (weight > 0 ? sum / weight : 0.0));
}

double offAxisAngle(const Eigen::Vector2d& normal, double dominant) {
  return quarterDistance(azimuth(normal), dominant);
}

std::vector<std::size_t> acceptedWalls(const std::vector<WallCandidate>& candidates, const MappingOptions& o) {
  const std::optional<double> dominant = dominantDirection(candidates);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const WallCandidate& c = candidates[i];
    if (offAxisWithoutStrongEvidence(c, dominant, o) || isFurnitureFront(c, candidates, o)) continue;
    out.push_back(i);
  }
  return out;
}

bool isFurnitureTop(double height, double floor, const MappingOptions& o) {
  const double above = height - floor;
  return above >= o.furniture_min_height && above <= o.furniture_max_height;
}

}  // namespace lintel::mapping
