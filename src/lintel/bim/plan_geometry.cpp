#include "lintel/bim/plan_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "lintel/sim/floorplan.hpp"

namespace lintel::bim {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain: the convex hull, counter-clockwise, without collinear points.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

// Vertices of the bottom faces keyed on a 0.1 mm grid, so that the faces' shared corners, which
// the mesher writes as separate copies, meet.
using GridKey = std::pair<long long, long long>;
GridKey gridKey(const Eigen::Vector3d& p) {
  return {std::llround(p.x() * 1e4), std::llround(p.y() * 1e4)};
}

// Drops the vertices where the ring goes straight on (within 1e-9 m^2 of cross product).
std::vector<Eigen::Vector2d> withoutCollinear(const std::vector<Eigen::Vector2d>& ring) {
  std::vector<Eigen::Vector2d> out;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& prev = ring[(i + n - 1) % n];
    const auto& next = ring[(i + 1) % n];
    if (std::abs(cross(prev, ring[i], next)) > 1e-9) out.push_back(ring[i]);
  }
  return out;
}

}  // namespace

std::optional<PlanBox> minimumAreaBox(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 3) return std::nullopt;
  // Work relative to the first point: georeferenced models sit far from the origin.
  const Eigen::Vector2d origin = points.front();
  std::vector<Eigen::Vector2d> local;
  local.reserve(points.size());
  for (const auto& p : points) local.push_back(p - origin);
  const std::vector<Eigen::Vector2d> hull = convexHull(std::move(local));
  const double hull_area = sim::signedPolygonArea(hull);
  if (hull.size() < 3 || !(hull_area > 1e-12)) return std::nullopt;

  // The minimum-area rectangle has a side on a hull edge.
  std::optional<PlanBox> best;
  double best_area = 0.0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d edge = hull[(i + 1) % hull.size()] - hull[i];
    if (edge.norm() < 1e-12) continue;
    const Eigen::Vector2d u = edge.normalized();
    const Eigen::Vector2d v(-u.y(), u.x());
    double u_lo = INFINITY, u_hi = -INFINITY, v_lo = INFINITY, v_hi = -INFINITY;
    for (const auto& p : hull) {
      u_lo = std::min(u_lo, p.dot(u)), u_hi = std::max(u_hi, p.dot(u));
      v_lo = std::min(v_lo, p.dot(v)), v_hi = std::max(v_hi, p.dot(v));
    }
    const double area = (u_hi - u_lo) * (v_hi - v_lo);
    if (best && area >= best_area) continue;
    PlanBox box;
    box.center = origin + u * (u_lo + u_hi) / 2 + v * (v_lo + v_hi) / 2;
    const bool u_longer = u_hi - u_lo >= v_hi - v_lo;
    box.axis = u_longer ? u : v;
    box.length = u_longer ? u_hi - u_lo : v_hi - v_lo;
    box.width = u_longer ? v_hi - v_lo : u_hi - u_lo;
    best = box;
    best_area = area;
  }
  if (best) best->fill = hull_area / best_area;
  return best;
}

std::vector<Eigen::Vector2d> bottomOutline(const std::vector<Face3>& faces, double tolerance) {
  double z_min = INFINITY;
  for (const auto& face : faces) {
    for (const auto& p : face) z_min = std::min(z_min, p.z());
  }
  // Count each undirected edge of the bottom faces; the outline's edges occur once.
  std::map<std::pair<GridKey, GridKey>, int> edge_count;
  std::map<GridKey, Eigen::Vector2d> position;
  std::vector<std::pair<GridKey, GridKey>> directed;
  for (const auto& face : faces) {
    if (face.size() < 3) continue;
    const bool at_bottom = std::all_of(face.begin(), face.end(), [&](const auto& p) {
      return p.z() - z_min <= tolerance;
    });
    if (!at_bottom) continue;
    for (std::size_t i = 0; i < face.size(); ++i) {
      const GridKey a = gridKey(face[i]);
      const GridKey b = gridKey(face[(i + 1) % face.size()]);
      if (a == b) continue;
      position[a] = face[i].head<2>();
      directed.emplace_back(a, b);
      ++edge_count[std::minmax(a, b)];
    }
  }
  // Chain the edges that occur once into loops. A face's orientation may be either way round,
  // so follow undirected adjacency.
  std::multimap<GridKey, GridKey> next;
  for (const auto& [a, b] : directed) {
    if (edge_count[std::minmax(a, b)] != 1) continue;
    next.emplace(a, b);
    next.emplace(b, a);
  }
  std::vector<Eigen::Vector2d> best;
  double best_area = 0.0;
  std::map<GridKey, bool> used;
  for (const auto& entry : next) {
    const GridKey start = entry.first;  // not a structured binding: clang 14 cannot capture one
    if (used[start]) continue;
    std::vector<Eigen::Vector2d> ring;
    GridKey previous = start, current = start;
    bool closed = false;
    for (std::size_t steps = 0; steps <= next.size(); ++steps) {
      used[current] = true;
      ring.push_back(position[current]);
      auto [lo, hi] = next.equal_range(current);
      auto step = std::find_if(lo, hi, [&](const auto& e) {
        return e.second != previous && (e.second == start || !used[e.second]);
      });
      if (step == hi) break;
      previous = current;
      current = step->second;
      if (current == start) {
        closed = true;
        break;
      }
    }
    if (!closed || ring.size() < 3) continue;
    const double area = std::abs(sim::signedPolygonArea(ring));
    if (area > best_area) best = std::move(ring), best_area = area;
  }
  if (sim::signedPolygonArea(best) < 0) std::reverse(best.begin(), best.end());
  return withoutCollinear(best);
}

}  // namespace lintel::bim
