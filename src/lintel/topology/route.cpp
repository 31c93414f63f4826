#include "lintel/topology/route.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <set>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "lintel/core/error.hpp"
#include "lintel/topology/rooms.hpp"

namespace lintel::topology {

std::vector<RoomEdge> roomConnectivity(const SceneGraph& graph) {
  std::map<std::string, std::vector<std::string>> joins;
  for (const auto& e : graph.edges) {
    if (e.relation == Relation::kJoins) joins[e.from].push_back(e.to);
  }
  std::vector<RoomEdge> out;
  for (const auto& p : graph.passages) {
    const auto it = joins.find(p.id);
    if (it == joins.end() || it->second.size() != 2 || it->second[0] == it->second[1]) continue;
    out.push_back({p.id, it->second[0], it->second[1], p.traversable});
  }
  return out;
}

const SgRoom& findRoom(const SceneGraph& graph, const std::string& id_or_name) {
  // Ids first: a room named "r3" must not hide the room whose id is r3.
  if (const SgRoom* r = graph.findRoom(id_or_name)) return *r;
  for (const auto& r : graph.rooms) {
    if (!r.name.empty() && r.name == id_or_name) return r;
  }
  std::string known;
  for (const auto& r : graph.rooms)
    known += (known.empty() ? "" : ", ") + r.id + (r.name.empty() ? "" : " (" + r.name + ")");
  throw DataError("no room '" + id_or_name +
                  "' in the scene graph; its rooms are: " + (known.empty() ? "none" : known));
}

namespace {

struct RoomPath {
  std::vector<std::string> rooms, passages;
};

// Dijkstra over rooms; a step costs the distance from room centroid to passage to room centroid.
std::optional<RoomPath> roomPath(const SceneGraph& g, const PlanFrame& plan,
                                 const std::string& from, const std::string& to,
                                 bool through_closed) {
  std::map<std::string, Eigen::Vector2d> centre;
  for (const auto& r : g.rooms) centre[r.id] = r.centroid;
  std::map<std::string, Eigen::Vector2d> passage_at;
  for (const auto& p : g.passages) passage_at[p.id] = plan.project(p.centroid);
  std::multimap<std::string, std::pair<std::string, std::string>> next;  // room -> (room, passage)
  for (const auto& e : roomConnectivity(g)) {
    if (!e.traversable && !through_closed) continue;
    next.insert({e.from, {e.to, e.passage}}), next.insert({e.to, {e.from, e.passage}});
  }
  std::map<std::string, double> cost{{from, 0.0}};
  std::map<std::string, std::pair<std::string, std::string>> came;
  using Item = std::pair<double, std::string>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  open.push({0.0, from});
  while (!open.empty()) {
    const auto [c, room] = open.top();
    open.pop();
    if (c > cost[room]) continue;
    if (room == to) break;
    for (auto [it, end] = next.equal_range(room); it != end; ++it) {
      const auto& [other, passage] = it->second;
      const Eigen::Vector2d p = passage_at[passage];
      const double step = (centre[room] - p).norm() + (p - centre[other]).norm();
      if (!cost.count(other) || c + step < cost[other]) {
        cost[other] = c + step;
        came[other] = {room, passage};
        open.push({c + step, other});
      }
    }
  }
  if (!cost.count(to)) return std::nullopt;
  RoomPath path;
  for (std::string r = to; r != from; r = came[r].first) {
    path.rooms.push_back(r);
    path.passages.push_back(came[r].second);
  }
  path.rooms.push_back(from);
  std::reverse(path.rooms.begin(), path.rooms.end());
  std::reverse(path.passages.begin(), path.passages.end());
  return path;
}

struct Grid {
  double x0 = 0, y0 = 0, cell = 0.05;
  cv::Mat blocked;  // CV_8U, 255 = not walkable
  cv::Point pixel(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::floor((p.x() - x0) / cell)),
            static_cast<int>(std::floor((p.y() - y0) / cell))};
  }
  Eigen::Vector2d point(const cv::Point& q) const {
    return {x0 + (q.x + 0.5) * cell, y0 + (q.y + 0.5) * cell};
  }
  bool free(const cv::Point& q) const {
    return q.x >= 0 && q.y >= 0 && q.x < blocked.cols && q.y < blocked.rows &&
           !blocked.at<std::uint8_t>(q);
  }
};

// The grid spans the route's rooms; rooms kilometres wide (or a corner at 1e300) would overflow
// its size or the memory of A* (12 bytes a cell), so they are an error naming the extent.
void requireGridFits(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double cell) {
  constexpr double kMaxCells = 2.5e7;  // 250 m x 250 m at 5 cm
  const Eigen::Vector2d size = hi - lo;
  if (size.allFinite() && (size.x() / cell) * (size.y() / cell) <= kMaxCells) return;
  std::ostringstream msg;
  msg << "route: the rooms on the route span " << size.x() << " x " << size.y()
      << " m, more than a grid of " << cell << " m cells can hold (" << kMaxCells << " cells)";
  throw DataError(msg.str());
}

// Walkable space: the route's rooms (grown a little: room outlines stop short of walls), minus
// the walls grown by the clearance, plus a corridor through each passage on the route.
Grid walkable(const SceneGraph& g, const PlanFrame& plan, const RoomPath& route,
              const RouteOptions& o, double clearance) {
  Grid grid;
  grid.cell = o.cell;
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  std::vector<const SgRoom*> rooms;
  for (const auto& id : route.rooms) rooms.push_back(&findRoom(g, id));
  for (const SgRoom* r : rooms) {
    for (const auto& p : r->polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    lo = lo.cwiseMin(r->centroid), hi = hi.cwiseMax(r->centroid);
  }
  lo -= Eigen::Vector2d(1, 1), hi += Eigen::Vector2d(1, 1);
  requireGridFits(lo, hi, o.cell);
  grid.x0 = lo.x(), grid.y0 = lo.y();
  const int cols = static_cast<int>(std::ceil((hi.x() - lo.x()) / o.cell)),
            rows = static_cast<int>(std::ceil((hi.y() - lo.y()) / o.cell));
  cv::Mat inside = cv::Mat::zeros(rows, cols, CV_8U);
  for (const SgRoom* r : rooms) {
    std::vector<cv::Point> poly;
    for (const auto& p : r->polygon) poly.push_back(grid.pixel(p));
    if (poly.size() >= 3) cv::fillPoly(inside, std::vector<std::vector<cv::Point>>{poly}, 255);
  }
  const int grow = static_cast<int>(std::round(0.3 / o.cell));
  cv::dilate(inside, inside,
             cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * grow + 1, 2 * grow + 1}));
  cv::Mat walls = cv::Mat::zeros(rows, cols, CV_8U);
  constexpr double kWallThickness = 0.12;
  const int px =
      std::max(1, static_cast<int>(std::ceil((kWallThickness + 2 * clearance) / o.cell)));
  for (const auto& w : g.walls)
    cv::line(walls, grid.pixel(plan.project(w.segment[0])), grid.pixel(plan.project(w.segment[1])),
             255, px);
  for (const auto& id : route.passages) {
    for (const auto& p : g.passages) {
      if (p.id != id) continue;
      const SgWall* wall = g.findWall(p.wall);
      if (!wall) continue;
      const Eigen::Vector2d c = plan.project(p.centroid);
      const Eigen::Vector2d along =
          (plan.project(wall->segment[1]) - plan.project(wall->segment[0])).normalized();
      const Eigen::Vector2d across(-along.y(), along.x());
      const double half = std::max(o.cell, p.width / 2 - std::min(clearance, p.width / 4));
      const double reach = 0.6 + clearance;
      std::vector<cv::Point> box{grid.pixel(c - half * along - reach * across),
                                 grid.pixel(c + half * along - reach * across),
                                 grid.pixel(c + half * along + reach * across),
                                 grid.pixel(c - half * along + reach * across)};
      cv::fillConvexPoly(walls, box, 0);
      cv::fillConvexPoly(inside, box, 255);
    }
  }
  grid.blocked = ~inside | walls;
  return grid;
}

// A* on the 8-connected grid; empty when `goal` cannot be reached.
std::vector<cv::Point> aStar(const Grid& grid, cv::Point start, cv::Point goal) {
  const int cols = grid.blocked.cols;
  auto index = [&](cv::Point q) { return q.y * cols + q.x; };
  auto h = [&](cv::Point q) { return std::hypot(q.x - goal.x, q.y - goal.y); };
  std::vector<double> g(static_cast<std::size_t>(grid.blocked.total()),
                        std::numeric_limits<double>::infinity());
  std::vector<int> came(g.size(), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  g[static_cast<std::size_t>(index(start))] = 0;
  open.push({h(start), index(start)});
  while (!open.empty()) {
    const int i = open.top().second;
    open.pop();
    const cv::Point q(i % cols, i / cols);
    if (q == goal) break;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const cv::Point n(q.x + dx, q.y + dy);
        if ((dx == 0 && dy == 0) || !grid.free(n)) continue;
        const double cost = g[static_cast<std::size_t>(i)] + ((dx != 0 && dy != 0) ? M_SQRT2 : 1.0);
        const auto ni = static_cast<std::size_t>(index(n));
        if (cost < g[ni]) {
          g[ni] = cost, came[ni] = i;
          open.push({cost + h(n), static_cast<int>(ni)});
        }
      }
    }
  }
  if (!std::isfinite(g[static_cast<std::size_t>(index(goal))])) return {};
  std::vector<cv::Point> path;
  for (int i = index(goal); i >= 0; i = came[static_cast<std::size_t>(i)])
    path.push_back({i % cols, i / cols});
  std::reverse(path.begin(), path.end());
  return path;
}

// The free cell nearest to p (p itself when free).
std::optional<cv::Point> nearestFree(const Grid& grid, const Eigen::Vector2d& p) {
  const cv::Point q = grid.pixel(p);
  for (int r = 0; r < 40; ++r) {
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) == r && grid.free({q.x + dx, q.y + dy}))
          return cv::Point(q.x + dx, q.y + dy);
      }
    }
  }
  return std::nullopt;
}

bool lineFree(const Grid& grid, cv::Point a, cv::Point b) {
  cv::LineIterator it(grid.blocked, a, b, 8);
  for (int i = 0; i < it.count; ++i, ++it) {
    if (grid.blocked.at<std::uint8_t>(it.pos())) return false;
  }
  return true;
}

// Pulls the grid path taut: each point connects to the farthest point ahead (within a window)
// that it sees in a straight line.
std::vector<cv::Point> taut(const Grid& grid, const std::vector<cv::Point>& path) {
  if (path.empty()) return path;
  constexpr std::size_t kLookahead = 200;
  std::vector<cv::Point> out{path.front()};
  for (std::size_t i = 0; i + 1 < path.size();) {
    std::size_t j = std::min(path.size() - 1, i + kLookahead);
    while (j > i + 1 && !lineFree(grid, path[i], path[j])) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

// The first room's centroid, each passage's centre, the last room's centroid.
std::vector<Eigen::Vector2d> waypointsOf(const SceneGraph& g, const PlanFrame& plan,
                                         const RoomPath& route) {
  std::vector<Eigen::Vector2d> waypoints{findRoom(g, route.rooms.front()).centroid};
  for (const auto& id : route.passages) {
    for (const auto& p : g.passages) {
      if (p.id == id) waypoints.push_back(plan.project(p.centroid));
    }
  }
  waypoints.push_back(findRoom(g, route.rooms.back()).centroid);
  return waypoints;
}

std::vector<Eigen::Vector2d> metricPath(const SceneGraph& g, const PlanFrame& plan,
                                        const RoomPath& route, const RouteOptions& o) {
  const std::vector<Eigen::Vector2d> waypoints = waypointsOf(g, plan, route);
  // With the clearance first; hugging the walls if that leaves no way; straight lines last.
  for (double clearance : {o.clearance, 0.0}) {
    const Grid grid = walkable(g, plan, route, o, clearance);
    std::vector<cv::Point> cells;
    bool ok = true;
    for (std::size_t i = 0; i + 1 < waypoints.size() && ok; ++i) {
      const auto a = nearestFree(grid, waypoints[i]), b = nearestFree(grid, waypoints[i + 1]);
      if (!a || !b) {
        ok = false;
        break;
      }
      const auto leg = aStar(grid, *a, *b);
      if (leg.empty()) {
        ok = false;  // no way at this clearance: try the next fallback
        break;
      }
      // Consecutive legs share their end cell; keep it once.
      cells.insert(cells.end(), leg.begin() + (cells.empty() ? 0 : 1), leg.end());
    }
    if (!ok) continue;
    std::vector<Eigen::Vector2d> out;
    for (const auto& q : taut(grid, cells)) out.push_back(grid.point(q));
    return out;
  }
  return waypoints;
}

}  // namespace

Route planRoute(const SceneGraph& graph, const std::string& from, const std::string& to,
                const RouteOptions& o) {
  const std::string a = findRoom(graph, from).id, b = findRoom(graph, to).id;
  const PlanFrame plan(graph.up());
  Route route;
  const auto rooms = roomPath(graph, plan, a, b, o.through_closed_doors);
  if (!rooms) {
    route.exists_through_closed_doors =
        !o.through_closed_doors && roomPath(graph, plan, a, b, true).has_value();
    return route;
  }
  route.found = true;
  route.rooms = rooms->rooms;
  route.passages = rooms->passages;
  for (const auto& id : route.passages) {
    for (const auto& p : graph.passages) {
      if (p.id == id && !p.traversable) route.closed_doors.push_back(p.door.value_or(p.id));
    }
  }
  route.path = o.metric_path ? metricPath(graph, plan, *rooms, o) : waypointsOf(graph, plan, *rooms);
  for (std::size_t i = 1; i < route.path.size(); ++i)
    route.length += (route.path[i] - route.path[i - 1]).norm();
  const double floor =
      graph.grounds.empty()
          ? 0.0
          : graph.up().dot(-graph.grounds.front().plane.d * graph.grounds.front().plane.n);
  for (const auto& p : route.path)
    route.path_world.push_back(p.x() * plan.e1 + p.y() * plan.e2 + (floor + 1.0) * plan.up);
  return route;
}

}  // namespace lintel::topology
