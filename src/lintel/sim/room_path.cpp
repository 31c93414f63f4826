#include "lintel/sim/room_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lintel/sim/floorplan.hpp"

namespace lintel::sim {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Whether segments ab and cd share a point.
bool segmentsMeet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                  const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  auto on = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return std::abs(cross(q - p, r - p)) < 1e-12 && (r - p).dot(r - q) <= 0;  // r on pq
  };
  return on(a, b, c) || on(a, b, d) || on(c, d, a) || on(c, d, b);
}

struct RoomShape {
  std::vector<Eigen::Vector2d> ring;     // counter-clockwise
  std::vector<Eigen::Vector2d> reflex;   // its inner corners
  std::vector<Eigen::Vector2d> waypoints;  // set in from them
  std::vector<std::vector<Eigen::Vector2d>> obstacles;
};

bool insideConvex(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  bool pos = false, neg = false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const double c = cross(poly[(i + 1) % poly.size()] - poly[i], p - poly[i]);
    pos |= c > 0, neg |= c < 0;
  }
  return !(pos && neg);
}

RoomShape roomOf(const std::vector<Eigen::Vector2d>& polygon, double clearance) {
  RoomShape room{polygon, {}, {}, {}};
  if (signedPolygonArea(polygon) < 0) std::reverse(room.ring.begin(), room.ring.end());
  const std::size_t n = room.ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& prev = room.ring[(i + n - 1) % n];
    const Eigen::Vector2d& v = room.ring[i];
    const Eigen::Vector2d& next = room.ring[(i + 1) % n];
    if (cross(v - prev, next - v) >= 0) continue;  // a convex corner: never in the way
    auto inward = [](const Eigen::Vector2d& e) { return Eigen::Vector2d(-e.y(), e.x()).normalized(); };
    const Eigen::Vector2d bisector = (inward(v - prev) + inward(next - v)).normalized();
    room.reflex.push_back(v);
    room.waypoints.push_back(v + bisector * clearance * std::sqrt(2.0));
  }
  return room;
}

// A straight move from a to b stays inside and clear of the inner corners.
bool clear(const RoomShape& room, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
           double clearance) {
  const std::size_t n = room.ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (segmentsMeet(a, b, room.ring[i], room.ring[(i + 1) % n])) return false;
  }
  for (const auto& corner : room.reflex) {
    if (distanceToSegment(corner, a, b) < 0.9 * clearance) return false;
  }
  for (const auto& o : room.obstacles) {
    if (insideConvex(o, a) || insideConvex(o, b) || insideConvex(o, (a + b) / 2)) return false;
    for (std::size_t i = 0; i < o.size(); ++i) {
      if (segmentsMeet(a, b, o[i], o[(i + 1) % o.size()])) return false;
    }
  }
  return pointInPolygon(room.ring, (a + b) / 2);
}

}  // namespace

std::vector<Eigen::Vector2d> pathInside(const std::vector<Eigen::Vector2d>& polygon,
                                        const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                        double clearance,
                                        const std::vector<Obstacle>& given) {
  const std::vector<Eigen::Vector2d> straight{to};
  if (polygon.size() < 3 || !pointInPolygon(polygon, from) || !pointInPolygon(polygon, to))
    return straight;
  RoomShape room = roomOf(polygon, clearance);
  for (const auto& o : given) {
    const bool end_in_it = insideConvex(o.wide, from) || insideConvex(o.wide, to);
    room.obstacles.push_back(end_in_it ? o.narrow : o.wide);
  }
  const auto& obstacles = room.obstacles;
  if ((room.reflex.empty() && obstacles.empty()) || clear(room, from, to, clearance))
    return straight;
  // Dijkstra over from (0), the waypoints (1..k) and to (k + 1). Round an obstacle by its
  // corners, pushed 10 cm farther out.
  std::vector<Eigen::Vector2d> nodes{from};
  std::vector<Eigen::Vector2d> candidates = room.waypoints;
  for (const auto& o : obstacles) {
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (const auto& p : o) c += p;
    c /= double(o.size());
    for (const auto& p : o) candidates.push_back(p + (p - c).normalized() * 0.1);
  }
  for (const auto& w : candidates) {
    const bool free = std::none_of(obstacles.begin(), obstacles.end(),
                                   [&](const auto& o) { return insideConvex(o, w); });
    if (free && pointInPolygon(room.ring, w)) nodes.push_back(w);
  }
  nodes.push_back(to);
  const std::size_t count = nodes.size(), goal = count - 1;
  std::vector<double> cost(count, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> previous(count, count);
  std::vector<bool> done(count, false);
  cost[0] = 0.0;
  for (std::size_t round = 0; round < count; ++round) {
    std::size_t u = count;
    for (std::size_t i = 0; i < count; ++i) {
      if (!done[i] && std::isfinite(cost[i]) && (u == count || cost[i] < cost[u])) u = i;
    }
    if (u == count || u == goal) break;
    done[u] = true;
    for (std::size_t v = 1; v < count; ++v) {
      if (done[v] || !clear(room, nodes[u], nodes[v], clearance)) continue;
      const double c = cost[u] + (nodes[v] - nodes[u]).norm();
      if (c < cost[v]) cost[v] = c, previous[v] = u;
    }
  }
  if (!std::isfinite(cost[goal])) return {};
  std::vector<Eigen::Vector2d> path;
  for (std::size_t v = goal; v != 0; v = previous[v]) path.push_back(nodes[v]);
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<Obstacle> wallsInside(const FloorPlan& plan, std::size_t room, double wide,
                                  double narrow) {
  const auto& ring = plan.rooms[room].polygon;
  std::vector<Obstacle> out;
  for (const auto& w : plan.walls) {
    if (w.storey != plan.rooms[room].storey) continue;
    const Eigen::Vector2d mid = (w.start + w.end) / 2;
    if (!pointInPolygon(ring, mid)) continue;
    if (distanceToOutline(ring, mid) <= w.thickness / 2 + 0.05) continue;  // it bounds the room
    auto box = [&](double clearance) {
      const Eigen::Vector2d t = w.direction() * clearance;
      const Eigen::Vector2d n = w.normal() * (w.thickness / 2 + clearance);
      return std::vector<Eigen::Vector2d>{w.start - t - n, w.end + t - n, w.end + t + n,
                                          w.start - t + n};
    };
    out.push_back({box(wide), box(narrow)});
  }
  return out;
}

}  // namespace lintel::sim
