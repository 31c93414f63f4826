#include "lintel/topology/rooms.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>

#include <opencv2/imgproc.hpp>

#include "lintel/core/angles.hpp"

namespace lintel::topology {

namespace {

// The plan as a raster: plan point <-> pixel (col, row) with cells of `cell` metres.
struct Raster {
  double x0 = 0, y0 = 0, cell = 0.1;
  int cols = 0, rows = 0;
  cv::Point pixel(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::floor((p.x() - x0) / cell)),
            static_cast<int>(std::floor((p.y() - y0) / cell))};
  }
  Eigen::Vector2d point(double col, double row) const { return {x0 + col * cell, y0 + row * cell}; }
  bool inside(const cv::Point& q) const { return q.x >= 0 && q.y >= 0 && q.x < cols && q.y < rows; }
};

struct WallLine {
  int id;
  Eigen::Vector2d a, b;
  double thickness;
};

std::vector<WallLine> wallLines(const mapping::StructuralMap& map, const PlanFrame& frame,
                                const Storey& storey) {
  std::vector<WallLine> out;
  for (const mapping::MapWall* w : map.reportedWalls()) {
    const mapping::Extent2d e = w->extent();
    if (e.empty || !storey.holdsWall(e.v_min, e.v_max)) continue;
    out.push_back({w->id, frame.project(w->at(e.u_min, e.v_min)),
                   frame.project(w->at(e.u_max, e.v_min)), w->thickness});
  }
  return out;
}

Raster rasterFor(const std::vector<Eigen::Vector2d>& points, double cell) {
  Raster r;
  r.cell = cell;
  if (points.empty()) return r;
  Eigen::Vector2d lo = points[0], hi = points[0];
  for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  constexpr double kMargin = 1.0;
  r.x0 = lo.x() - kMargin, r.y0 = lo.y() - kMargin;
  r.cols = static_cast<int>(std::ceil((hi.x() - lo.x() + 2 * kMargin) / cell));
  r.rows = static_cast<int>(std::ceil((hi.y() - lo.y() + 2 * kMargin) / cell));
  return r;
}

// Labels grow into unlabelled, unblocked cells, one 4-neighbour ring per step.
void growLabels(cv::Mat& labels, const cv::Mat& barrier, int steps) {
  for (int s = 0; s < steps; ++s) {
    cv::Mat next = labels.clone();
    for (int row = 0; row < labels.rows; ++row) {
      for (int col = 0; col < labels.cols; ++col) {
        if (labels.at<int>(row, col) != 0 || barrier.at<std::uint8_t>(row, col)) continue;
        const int dr[] = {-1, 1, 0, 0}, dc[] = {0, 0, -1, 1};
        for (int k = 0; k < 4; ++k) {
          const int r = row + dr[k], c = col + dc[k];
          if (r < 0 || c < 0 || r >= labels.rows || c >= labels.cols) continue;
          if (const int l = labels.at<int>(r, c); l > 0) {
            next.at<int>(row, col) = l;
            break;
          }
        }
      }
    }
    labels = next;
  }
}

// The first label walking from `from` along `dir` between `near` and `far` metres that
// `accept` takes (any label by default).
int labelAlong(
    const cv::Mat& labels, const Raster& r, const Eigen::Vector2d& from, const Eigen::Vector2d& dir,
    double near, double far, const std::function<bool(int)>& accept = [](int) { return true; }) {
  for (double d = near; d <= far + 1e-9; d += r.cell / 2) {
    const cv::Point q = r.pixel(from + d * dir);
    if (!r.inside(q)) return 0;
    if (const int l = labels.at<int>(q); l > 0 && accept(l)) return l;
  }
  return 0;
}

// The set pixel of `mask` nearest to `at` within `reach` pixels, when none lies within `near`.
std::optional<cv::Point> nearestSet(const cv::Mat& mask, const cv::Point& at, int near, int reach) {
  std::optional<cv::Point> best;
  int best_d2 = reach * reach + 1;
  for (int row = std::max(0, at.y - reach); row <= std::min(mask.rows - 1, at.y + reach); ++row) {
    for (int col = std::max(0, at.x - reach); col <= std::min(mask.cols - 1, at.x + reach); ++col) {
      if (!mask.at<std::uint8_t>(row, col)) continue;
      const int d2 = (col - at.x) * (col - at.x) + (row - at.y) * (row - at.y);
      if (d2 <= near * near) return std::nullopt;
      if (d2 < best_d2) best_d2 = d2, best = cv::Point(col, row);
    }
  }
  return best;
}

// Free space: the observed floor, closed over small holes (floor hidden under furniture), and a
// disc around every camera position.
cv::Mat freeSpace(const Raster& r, const std::vector<Eigen::Vector2d>& floor,
                  const std::vector<Eigen::Vector2d>& cameras, const RoomOptions& options) {
  cv::Mat free = cv::Mat::zeros(r.rows, r.cols, CV_8U);
  for (const auto& p : floor) {
    if (const cv::Point q = r.pixel(p); r.inside(q)) free.at<std::uint8_t>(q) = 255;
  }
  if (const int k = static_cast<int>(std::round(options.close_radius / r.cell)); k > 0) {
    cv::morphologyEx(free, free, cv::MORPH_CLOSE,
                     cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * k + 1, 2 * k + 1}));
  }
  const int camera_px = std::max(1, static_cast<int>(std::round(options.camera_radius / r.cell)));
  const cv::Mat floor_seen = free.clone();
  for (const auto& c : cameras) {
    const cv::Point at = r.pixel(c);
    cv::circle(free, at, camera_px, 255, cv::FILLED);
    // A camera sees the floor ahead of it, not under it: when no observed floor lies under its
    // disc (a short sequence, the first keyframes), its rays passed over the free floor between
    // it and the nearest floor it saw.
    if (const auto seen =
            nearestSet(floor_seen, at, camera_px,
                       static_cast<int>(std::round(options.camera_floor_reach / r.cell)))) {
      cv::line(free, at, *seen, 255, 2 * camera_px + 1, cv::LINE_8);
    }
  }
  return free;
}

// Barriers: every wall over its whole extent (which runs across its doorways) and a cut across
// every passage (a passage beyond a wall's mapped end still separates the rooms).
cv::Mat barriers(const Raster& r, const std::vector<WallLine>& walls,
                 const mapping::StructuralMap& map, const std::vector<passages::Passage>& passages,
                 const PlanFrame& frame, const RoomOptions& options) {
  cv::Mat barrier = cv::Mat::zeros(r.rows, r.cols, CV_8U);
  auto draw = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double thickness) {
    const int px = std::max(
        1, static_cast<int>(std::ceil(std::max(thickness, options.min_wall_thickness) / r.cell)));
    cv::line(barrier, r.pixel(a), r.pixel(b), 255, px, cv::LINE_8);
  };
  for (const auto& w : walls) draw(w.a, w.b, w.thickness);
  // Two walls on one line with a gap between them no wider than a passage can be: the gap is an
  // opening (its passage, when found, is a cut there too) or wall nobody saw; either way the
  // rooms on its two sides are two rooms, not one leaking through it.
  constexpr double kLineAngle = degToRad(10.0), kLineOffset = 0.25;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const WallLine& w = walls[i];
    const double length = (w.b - w.a).norm();
    if (length <= 0) continue;
    const Eigen::Vector2d t = (w.b - w.a) / length, n(-t.y(), t.x());
    for (std::size_t j = i + 1; j < walls.size(); ++j) {
      const WallLine& o = walls[j];
      if ((o.b - o.a).norm() <= 0) continue;
      if (std::abs(t.dot((o.b - o.a).normalized())) < std::cos(kLineAngle)) continue;
      if (std::abs(n.dot(o.a - w.a)) > kLineOffset || std::abs(n.dot(o.b - w.a)) > kLineOffset)
        continue;
      // Along w (from w.a, which is at 0, to w.b, at `length`): o beyond w.b or before w.a.
      const double s0 = t.dot(o.a - w.a), s1 = t.dot(o.b - w.a);
      const Eigen::Vector2d& o_low = s0 < s1 ? o.a : o.b;
      const Eigen::Vector2d& o_high = s0 < s1 ? o.b : o.a;
      const double after = std::min(s0, s1) - length, before = -std::max(s0, s1);
      const double thickness = std::max(w.thickness, o.thickness);
      if (after > 0 && after <= options.bridge_gap) draw(w.b, o_low, thickness);
      if (before > 0 && before <= options.bridge_gap) draw(o_high, w.a, thickness);
    }
  }
  for (const auto& p : passages) {
    const mapping::MapWall* wall = map.findWall(p.wall);
    if (!wall) continue;
    const Eigen::Vector2d c = frame.project(p.centroid);
    const Eigen::Vector2d along =
        frame.project(wall->at(1.0, 0.0) - wall->at(0.0, 0.0)).normalized();
    draw(c - (p.width / 2 + 0.1) * along, c + (p.width / 2 + 0.1) * along, wall->thickness);
  }
  return barrier;
}

// The walls a region reaches somewhere along their length.
std::vector<int> boundingWalls(const cv::Mat& labels, int label, const Raster& r,
                               const std::vector<WallLine>& walls) {
  std::vector<int> out;
  for (const auto& w : walls) {
    const Eigen::Vector2d d = (w.b - w.a);
    const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()).normalized();
    bool touches = false;
    for (double t = 0.05; t < 1.0 && !touches; t += 0.1) {
      for (double side : {1.0, -1.0})
        touches |= labelAlong(labels, r, w.a + t * d, side * n, 0.05, 0.4) == label;
    }
    if (touches) out.push_back(w.id);
  }
  return out;
}

// Distance from p to the segment a-b.
double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double t =
      d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

// A room does not cross the line of a wall that bounds it on one side, past the wall's free end
// (an end that meets no other wall): what lies there is floor seen past the end, a leak into
// the room beyond through a doorway or a stretch of wall nobody mapped. A wall bounds the region
// on one side when at most 10 % of the region's cells beside it (within its length, 1 m either
// way) lie on the other side; the region's cells on that other side, beyond half a wall from its
// line, past a free end (or grown round it, behind the wall's nearer half) are dropped when they
// are at most 20 % of the region (more is a part of the room itself: an L-shaped room whose
// inner corner wall was not mapped). An enclosed room's walls meet at corners: nothing is cut.
void clipToWalls(cv::Mat& labels, int label, const Raster& r, const std::vector<WallLine>& walls) {
  std::vector<cv::Point> cells;
  cv::findNonZero(labels == label, cells);
  if (cells.empty()) return;
  std::vector<Eigen::Vector2d> at(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i)
    at[i] = r.point(cells[i].x + 0.5, cells[i].y + 0.5);
  std::vector<bool> drop(cells.size(), false);
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const WallLine& w = walls[k];
    const Eigen::Vector2d d = w.b - w.a;
    const double length = d.norm();
    if (length < r.cell) continue;
    const Eigen::Vector2d t = d / length, n(-t.y(), t.x());
    int plus = 0, minus = 0;  // cells beside the wall, on either side
    for (const auto& p : at) {
      const double s = t.dot(p - w.a), h = n.dot(p - w.a);
      if (s >= 0 && s <= length && std::abs(h) <= 1.0) (h > 0 ? plus : minus)++;
    }
    if (plus + minus == 0 || 10 * std::min(plus, minus) > plus + minus) continue;
    const double side = plus > minus ? 1.0 : -1.0,
                 margin = std::max(w.thickness, 0.1) / 2 + r.cell / 2;
    for (const bool at_a : {true, false}) {
      const Eigen::Vector2d end = at_a ? w.a : w.b;
      bool free = true;
      for (std::size_t j = 0; j < walls.size() && free; ++j) {
        free = j == k ||
               distanceToSegment(end, walls[j].a, walls[j].b) > std::max(0.3, walls[j].thickness);
      }
      if (!free) continue;
      std::vector<std::size_t> past;
      for (std::size_t i = 0; i < at.size(); ++i) {
        const double s = t.dot(at[i] - w.a), h = n.dot(at[i] - w.a);
        // Past the end, and what grew round it behind the wall: the far side's cells of that half.
        if ((at_a ? s < length / 2 : s >= length / 2) && side * h < -margin) past.push_back(i);
      }
      if (5 * past.size() > at.size()) continue;
      for (const std::size_t i : past) drop[i] = true;
    }
  }
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (drop[i]) labels.at<int>(cells[i]) = 0;
  }
}

// A labelled region's outer outline, area and minimum-area rectangle (in cells).
struct RegionShape {
  cv::Mat mask;
  std::vector<cv::Point> outline;
  double area = 0, long_side = 0, short_side = 0;
  bool roomSized(const RoomOptions& options, double cell) const {
    // The rectangle runs through the outline's cell centres: one cell narrower than the region.
    return area >= options.min_room_area && (short_side + 1) * cell >= options.min_room_width;
  }
};

std::optional<RegionShape> shapeOf(const cv::Mat& labels, int label, const Raster& r) {
  RegionShape s;
  s.mask = labels == label;
  s.area = cv::countNonZero(s.mask) * r.cell * r.cell;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(s.mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  if (contours.empty()) return std::nullopt;
  s.outline = *std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  const cv::RotatedRect box = cv::minAreaRect(s.outline);
  s.long_side = std::max(box.size.width, box.size.height),
  s.short_side = std::min(box.size.width, box.size.height);
  return s;
}

// Regions too small or too narrow to be rooms join the room-sized region they share the longest
// border with: after growing, regions touch only where nothing but unobserved floor parted them
// (floor seen in pieces around an obstacle), never across a barrier. Those touching none stay
// out of every room.
void mergeSmallRegions(cv::Mat& labels, int count, const Raster& r, const RoomOptions& options) {
  std::vector<char> sized(static_cast<std::size_t>(count), 0);
  for (int label = 1; label < count; ++label) {
    const auto shape = shapeOf(labels, label, r);
    sized[static_cast<std::size_t>(label)] = shape && shape->roomSized(options, r.cell);
  }
  std::map<std::pair<int, int>, int> border;  // (small, room-sized) -> 4-neighbour pixel pairs
  auto meet = [&](int a, int b) {
    if (a <= 0 || b <= 0 || a == b) return;
    if (!sized[static_cast<std::size_t>(a)] && sized[static_cast<std::size_t>(b)]) ++border[{a, b}];
    if (!sized[static_cast<std::size_t>(b)] && sized[static_cast<std::size_t>(a)]) ++border[{b, a}];
  };
  for (int row = 0; row < labels.rows; ++row) {
    for (int col = 0; col < labels.cols; ++col) {
      if (col + 1 < labels.cols) meet(labels.at<int>(row, col), labels.at<int>(row, col + 1));
      if (row + 1 < labels.rows) meet(labels.at<int>(row, col), labels.at<int>(row + 1, col));
    }
  }
  std::vector<int> into(static_cast<std::size_t>(count), 0),
      longest(static_cast<std::size_t>(count), 0);
  for (const auto& [pair, length] : border) {
    const auto small = static_cast<std::size_t>(pair.first);
    if (length > longest[small]) longest[small] = length, into[small] = pair.second;
  }
  labels.forEach<int>([&](int& l, const int*) {
    if (l > 0 && into[static_cast<std::size_t>(l)] > 0) l = into[static_cast<std::size_t>(l)];
  });
}

// A room split needs something between the pieces: room-sized regions that the barriers do not
// separate (the straight line between their centroids meets no wall and no passage cut) are one
// room whose floor was seen in pieces, with unobserved floor between them (a short walk that
// looked at two ends of a room). They become one region: the convex hull of the pieces, over
// the cells no barrier and no other region holds.
void mergeUnseparatedRooms(cv::Mat& labels, int count, const cv::Mat& barrier, const Raster& r,
                           const RoomOptions& options) {
  struct Piece {
    int label;
    cv::Point2d centroid;
  };
  std::vector<Piece> pieces;
  for (int label = 1; label < count; ++label) {
    const auto shape = shapeOf(labels, label, r);
    if (!shape || !shape->roomSized(options, r.cell)) continue;
    const cv::Moments m = cv::moments(shape->mask, true);
    pieces.push_back({label, {m.m10 / m.m00, m.m01 / m.m00}});
  }
  // A 4-connected line cannot slip between the cells of an 8-connected barrier.
  auto separated = [&](const Piece& a, const Piece& b) {
    cv::LineIterator it(barrier, cv::Point(cvRound(a.centroid.x), cvRound(a.centroid.y)),
                        cv::Point(cvRound(b.centroid.x), cvRound(b.centroid.y)), 4);
    for (int k = 0; k < it.count; ++k, ++it) {
      if (**it) return true;
    }
    return false;
  };
  std::vector<int> group(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) group[i] = static_cast<int>(i);
  std::function<int(int)> root = [&](int i) {
    return group[static_cast<std::size_t>(i)] == i ? i : root(group[static_cast<std::size_t>(i)]);
  };
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    for (std::size_t j = i + 1; j < pieces.size(); ++j) {
      if (!separated(pieces[i], pieces[j]))
        group[static_cast<std::size_t>(root(static_cast<int>(j)))] = root(static_cast<int>(i));
    }
  }
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (root(static_cast<int>(i)) != static_cast<int>(i)) continue;
    std::vector<int> members;
    for (std::size_t j = 0; j < pieces.size(); ++j) {
      if (root(static_cast<int>(j)) == static_cast<int>(i)) members.push_back(pieces[j].label);
    }
    if (members.size() < 2) continue;
    const int into = members[0];
    std::vector<cv::Point> cells;
    for (int row = 0; row < labels.rows; ++row) {
      for (int col = 0; col < labels.cols; ++col) {
        int& l = labels.at<int>(row, col);
        if (std::find(members.begin(), members.end(), l) == members.end()) continue;
        l = into;
        cells.emplace_back(col, row);
      }
    }
    std::vector<cv::Point> hull;
    cv::convexHull(cells, hull);
    cv::Mat inside = cv::Mat::zeros(labels.size(), CV_8U);
    cv::fillConvexPoly(inside, hull, 255);
    for (int row = 0; row < labels.rows; ++row) {
      for (int col = 0; col < labels.cols; ++col) {
        if (inside.at<std::uint8_t>(row, col) && !barrier.at<std::uint8_t>(row, col) &&
            labels.at<int>(row, col) == 0) {
          labels.at<int>(row, col) = into;
        }
      }
    }
  }
}

// A room whose floor was seen in part but whose walls and passages enclose it is all the floor
// inside them: a space that the barriers close off from the rest of the plan (it does not reach
// the raster's edge) and that holds at most one room-sized region becomes one region, with the
// pieces too small to be rooms in it. With several room-sized regions in it, or open to the
// outside, the unseen floor stays unassigned beyond grow_distance.
void fillEnclosedRooms(cv::Mat& labels, int count, const cv::Mat& barrier, const Raster& r,
                       const RoomOptions& options) {
  std::vector<char> sized(static_cast<std::size_t>(count), 0);
  for (int label = 1; label < count; ++label) {
    const auto shape = shapeOf(labels, label, r);
    sized[static_cast<std::size_t>(label)] = shape && shape->roomSized(options, r.cell);
  }
  cv::Mat spaces;
  const int space_count = cv::connectedComponents(barrier == 0, spaces, 4, CV_32S);
  struct Space {
    bool open = false;
    int room = 0, rooms = 0, piece = 0;  // its room-sized region (when one), how many, a piece
  };
  std::vector<Space> in(static_cast<std::size_t>(space_count));
  std::vector<char> counted(static_cast<std::size_t>(count), 0);
  for (int row = 0; row < labels.rows; ++row) {
    for (int col = 0; col < labels.cols; ++col) {
      Space& s = in[static_cast<std::size_t>(spaces.at<int>(row, col))];
      s.open |= row == 0 || col == 0 || row + 1 == labels.rows || col + 1 == labels.cols;
      const int l = labels.at<int>(row, col);
      if (l <= 0) continue;
      if (!sized[static_cast<std::size_t>(l)]) {
        if (s.piece == 0) s.piece = l;
      } else if (!counted[static_cast<std::size_t>(l)]) {
        counted[static_cast<std::size_t>(l)] = 1;
        s.room = l;
        ++s.rooms;
      }
    }
  }
  for (int row = 0; row < labels.rows; ++row) {
    for (int col = 0; col < labels.cols; ++col) {
      const int space = spaces.at<int>(row, col);
      const Space& s = in[static_cast<std::size_t>(space)];
      if (space == 0 || s.open || s.rooms > 1 || (s.rooms == 0 && s.piece == 0)) continue;
      labels.at<int>(row, col) = s.rooms == 1 ? s.room : s.piece;
    }
  }
}

// The room a labelled region makes, with its outline, centroid, area, kind and walls; none when
// it is too small or too narrow to be one.
std::optional<Room> roomOf(const cv::Mat& labels, int label, const Raster& r,
                           const std::vector<WallLine>& walls, const RoomOptions& options) {
  const std::optional<RegionShape> shape = shapeOf(labels, label, r);
  if (!shape || !shape->roomSized(options, r.cell)) return std::nullopt;
  Room room;
  std::vector<cv::Point> simple;
  cv::approxPolyDP(shape->outline, simple, options.polygon_tolerance / r.cell, true);
  // Pixel corners to plan points: the outline runs through cell centres.
  for (const auto& q : simple) room.polygon.push_back(r.point(q.x + 0.5, q.y + 0.5));
  const cv::Moments m = cv::moments(shape->mask, true);
  room.centroid = r.point(m.m10 / m.m00 + 0.5, m.m01 / m.m00 + 0.5);
  room.area = shape->area;
  const bool elongated =
      shape->short_side > 0 && shape->long_side / shape->short_side >= options.corridor_aspect;
  room.kind = elongated ? RoomKind::kCorridor : RoomKind::kRoom;
  room.walls = boundingWalls(labels, label, r, walls);
  return room;
}

}  // namespace

std::vector<Storey> storeys(const mapping::StructuralMap& map, const RoomOptions& options) {
  // Storeys start at floor grounds (StructuralMap::floorGrounds: a stray patch of floor-like
  // plane does not make a storey) storey_min_height or more above the last storey's floor;
  // every ground then belongs to the storey whose band holds it.
  std::vector<const mapping::MapGround*> floors = map.floorGrounds();
  std::sort(floors.begin(), floors.end(),
            [](const auto* a, const auto* b) { return a->height() < b->height(); });
  std::vector<Storey> out;
  for (const mapping::MapGround* g : floors) {
    if (out.empty() || g->height() - out.back().floor_height >= options.storey_min_height) {
      Storey s;
      s.floor_height = g->height();
      out.push_back(s);
    }
  }
  constexpr double kBelowFloor = 0.5;  // m below a storey's floor that still belongs to it
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].lo =
        i == 0 ? -std::numeric_limits<double>::infinity() : out[i].floor_height - kBelowFloor;
    out[i].hi = i + 1 == out.size() ? std::numeric_limits<double>::infinity()
                                    : out[i + 1].floor_height - kBelowFloor;
  }
  for (const mapping::MapGround* g : map.reportedGrounds()) {
    for (auto& s : out) {
      if (s.contains(g->height())) s.grounds.push_back(g->id);
    }
  }
  return out;
}

RoomSegmentation segmentRooms(const mapping::StructuralMap& map,
                              const std::vector<passages::Passage>& passages,
                              const std::vector<Eigen::Vector3d>& camera_positions,
                              const Eigen::Vector3d& up, const RoomOptions& options,
                              const Storey& storey) {
  const auto start = std::chrono::steady_clock::now();
  RoomSegmentation out;
  out.passage_rooms.assign(passages.size(), {-1, -1});
  const PlanFrame frame(up);

  // Everything the plan must hold: observed floor, walls, the camera path (of this storey).
  std::vector<Eigen::Vector2d> floor, cameras;
  for (const mapping::MapGround* g : map.reportedGrounds()) {
    if (!storey.grounds.empty() &&
        std::find(storey.grounds.begin(), storey.grounds.end(), g->id) == storey.grounds.end())
      continue;
    g->grid.forEachCell(
        [&](double u, double v, std::uint32_t) { floor.push_back(frame.project(g->at(u, v))); });
  }
  for (const auto& c : camera_positions) {
    if (storey.contains(up.dot(c))) cameras.push_back(frame.project(c));
  }
  std::vector<passages::Passage> here;  // this storey's passages; the others keep no rooms
  std::vector<std::size_t> here_index;
  for (std::size_t i = 0; i < passages.size(); ++i) {
    // A passage is on the storey that holds its foot (its centroid is half its height up).
    const double foot = up.dot(passages[i].centroid) - passages[i].height / 2;
    if (storey.contains(foot)) here.push_back(passages[i]), here_index.push_back(i);
  }
  const std::vector<WallLine> walls = wallLines(map, frame, storey);
  std::vector<Eigen::Vector2d> extent_points = floor;
  for (const auto& w : walls) extent_points.push_back(w.a), extent_points.push_back(w.b);
  extent_points.insert(extent_points.end(), cameras.begin(), cameras.end());
  const Raster r = rasterFor(extent_points, options.cell);
  if (r.cols <= 0 || r.rows <= 0) return out;

  cv::Mat free = freeSpace(r, floor, cameras, options);
  const cv::Mat barrier = barriers(r, walls, map, here, frame, options);
  free.setTo(0, barrier);
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(free, labels, stats, centroids, 4, CV_32S);
  growLabels(labels, barrier, static_cast<int>(std::round(options.grow_distance / r.cell)));
  mergeSmallRegions(labels, count, r, options);
  mergeUnseparatedRooms(labels, count, barrier, r, options);
  fillEnclosedRooms(labels, count, barrier, r, options);

  std::vector<int> room_of_label(static_cast<std::size_t>(count), -1);
  for (int label = 1; label < count; ++label) {
    clipToWalls(labels, label, r, walls);
    std::optional<Room> room = roomOf(labels, label, r, walls, options);
    if (!room) continue;
    room->id = static_cast<int>(out.rooms.size());
    room_of_label[static_cast<std::size_t>(label)] = room->id;
    out.rooms.push_back(std::move(*room));
  }

  // The rooms on the two sides of every passage; regions that did not become rooms (too small,
  // too narrow) are looked past.
  const auto isRoom = [&](int l) { return room_of_label[static_cast<std::size_t>(l)] >= 0; };
  for (std::size_t k = 0; k < here.size(); ++k) {
    const mapping::MapWall* wall = map.findWall(here[k].wall);
    if (!wall) continue;
    const Eigen::Vector2d c = frame.project(here[k].centroid);
    const Eigen::Vector2d n = frame.project(wall->plane.n).normalized();
    for (int side = 0; side < 2; ++side) {
      const int label = labelAlong(labels, r, c, side == 0 ? n : Eigen::Vector2d(-n), 0.1,
                                   options.side_probe, isRoom);
      out.passage_rooms[here_index[k]][static_cast<std::size_t>(side)] =
          label > 0 ? room_of_label[static_cast<std::size_t>(label)] : -1;
    }
  }
  out.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

MapRooms segmentMapRooms(const mapping::StructuralMap& map,
                         const std::vector<passages::Passage>& found,
                         const std::vector<Eigen::Vector3d>& cameras, const Eigen::Vector3d& up,
                         const RoomOptions& options) {
  MapRooms out;
  std::vector<Storey> levels = storeys(map, options);
  out.has_floors = !levels.empty();
  if (!out.has_floors) levels.emplace_back();
  for (const Storey& level : levels) {
    StoreyRooms& s = out.storeys.emplace_back(
        StoreyRooms{level, segmentRooms(map, found, cameras, up, options, level)});
    out.milliseconds += s.segmentation.milliseconds;
  }
  return out;
}

}  // namespace lintel::topology
