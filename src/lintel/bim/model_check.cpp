#include "lintel/bim/model_check.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "lintel/core/error.hpp"
#include "lintel/sim/floorplan.hpp"

namespace lintel::bim {
namespace {

constexpr double kPi = std::numbers::pi;

struct Line2 {
  Eigen::Vector2d a, b, u, n;
  double c = 0.0, length = 0.0;  // n . p = c on the line
};

Line2 lineOf(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  Line2 l{a, b, (b - a).normalized(), {}, 0.0, (b - a).norm()};
  l.n = {-l.u.y(), l.u.x()};
  l.c = l.n.dot(a);
  return l;
}

struct Rigid2 {
  double yaw = 0.0;
  Eigen::Vector2d t = Eigen::Vector2d::Zero();
  Eigen::Matrix2d R() const { return Eigen::Rotation2Dd(yaw).toRotationMatrix(); }
  Eigen::Vector2d operator()(const Eigen::Vector2d& p) const { return R() * p + t; }
};

struct MapWallPlan {
  std::string id;
  Eigen::Vector2d a, b;
  bool two_faces = false;  // its plane is the wall's middle, not one face
  double length() const { return (b - a).norm(); }
};

// A model wall's centre line and its two faces: a map wall seen from both sides lies on the
// centre line, one seen from one side on a face.
struct ModelLine {
  Line2 line;
  std::size_t wall = 0;
  int face = 0;  // 0: centre line, -1 / +1: the faces
};

std::vector<MapWallPlan> mapWalls(const SceneGraph& map, const Eigen::Matrix3d& level,
                                  double min_length) {
  std::vector<MapWallPlan> out;
  for (const auto& w : map.walls) {
    MapWallPlan m{w.id, (level * w.segment[0]).head<2>(), (level * w.segment[1]).head<2>(),
                  w.thickness > 0.03};
    if (m.length() >= min_length) out.push_back(m);
  }
  return out;
}

std::vector<ModelLine> modelLines(const BuildingModel& model, std::size_t storey) {
  std::vector<ModelLine> out;
  for (std::size_t i = 0; i < model.walls.size(); ++i) {
    const BimWall& w = model.walls[i];
    if (!standsOn(model, w, storey)) continue;
    for (int face : {0, -1, 1}) {
      const Eigen::Vector2d shift = w.normal() * (face * w.thickness / 2);
      out.push_back({lineOf(w.start + shift, w.end + shift), i, face});
    }
  }
  return out;
}

bool compatible(const MapWallPlan& m, const ModelLine& l) {
  return m.two_faces ? l.face == 0 : l.face != 0;
}

// How a (transformed) map wall lies against a model line: angle, offset of its farther end
// and of its middle, and whether it overlaps the line's extent (with `slack`).
struct Fit {
  double angle = kPi, end_offset = INFINITY, mid_offset = INFINITY;
  bool overlaps = false;
  double overlap_fraction = 0.0;  // of the map wall's length that lies along the line's extent
};

Fit fitOf(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Line2& l, double slack) {
  Fit f;
  const Eigen::Vector2d u = (b - a).normalized();
  f.angle = std::asin(std::min(1.0, std::abs(u.x() * l.u.y() - u.y() * l.u.x())));
  f.end_offset = std::max(std::abs(l.n.dot(a) - l.c), std::abs(l.n.dot(b) - l.c));
  f.mid_offset = std::abs(l.n.dot((a + b) / 2) - l.c);
  const double sa = l.u.dot(a - l.a), sb = l.u.dot(b - l.a);
  f.overlaps = std::max(sa, sb) > -slack && std::min(sa, sb) < l.length + slack;
  const double shared = std::min(std::max(sa, sb), l.length) - std::max(std::min(sa, sb), 0.0);
  f.overlap_fraction = std::max(shared, 0.0) / std::max(std::abs(sb - sa), 1e-9);
  return f;
}

constexpr double kInlierOffset = 0.15, kInlierAngle = 4.0 * kPi / 180, kOverlapSlack = 0.3;

// The model line an aligned map wall fits best as an inlier, or -1.
int bestInlierLine(const MapWallPlan& m, const Rigid2& T, const std::vector<ModelLine>& lines,
                   double max_offset) {
  int best = -1;
  double best_offset = max_offset;
  const Eigen::Vector2d a = T(m.a), b = T(m.b);
  for (std::size_t j = 0; j < lines.size(); ++j) {
    if (!compatible(m, lines[j])) continue;
    const Fit f = fitOf(a, b, lines[j].line, kOverlapSlack);
    if (f.overlaps && f.angle < kInlierAngle && f.end_offset < best_offset) {
      best = static_cast<int>(j);
      best_offset = f.end_offset;
    }
  }
  return best;
}

double score(const std::vector<MapWallPlan>& walls, const Rigid2& T,
             const std::vector<ModelLine>& lines) {
  double s = 0.0;
  for (const auto& m : walls) {
    if (bestInlierLine(m, T, lines, kInlierOffset) >= 0) s += m.length();
  }
  return s;
}

double angleOf(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

double wrapPi(double a) { return std::remainder(a, 2 * kPi); }

// Gauss-Newton on (yaw, t) over the inliers' ends, re-associating each round.
Rigid2 refine(const std::vector<MapWallPlan>& walls, Rigid2 T, const std::vector<ModelLine>& lines,
              double* residual, int* inliers) {
  for (int round = 0; round < 6; ++round) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    double sum_sq = 0.0;
    int n = 0, count = 0;
    const Eigen::Matrix2d R = T.R();
    Eigen::Matrix2d dR;
    dR << -R(1, 0), -R(0, 0), R(0, 0), -R(1, 0);
    for (const auto& m : walls) {
      const int j = bestInlierLine(m, T, lines, kInlierOffset);
      if (j < 0) continue;
      ++count;
      const Line2& l = lines[j].line;
      for (const Eigen::Vector2d& p : {m.a, m.b}) {
        const double r = l.n.dot(R * p + T.t) - l.c;
        const Eigen::Vector3d J(l.n.dot(dR * p), l.n.x(), l.n.y());
        H += J * J.transpose();
        g += J * r;
        sum_sq += r * r;
        ++n;
      }
    }
    *residual = n ? std::sqrt(sum_sq / n) : INFINITY;
    *inliers = count;
    if (n < 4) break;
    const Eigen::Vector3d step = -(H + 1e-9 * Eigen::Matrix3d::Identity()).ldlt().solve(g);
    T.yaw += step(0);
    T.t += step.tail<2>();
    if (step.norm() < 1e-9) break;
  }
  return T;
}

Eigen::Vector2d openingCentre(const BuildingModel& model, const BimOpening& o) {
  const BimWall& w = model.walls[o.wall];
  return w.start + w.direction() * o.offset;
}

// A wall is observed when either face of it, where it bounds a visited space, was in view.
bool wallObserved(const BuildingModel& model, const BimWall& w,
                  const std::vector<std::size_t>& visited) {
  for (double s = 0.0; s <= w.length(); s += 0.25) {
    for (int side : {-1, 1}) {
      const Eigen::Vector2d p = w.start + w.direction() * s + w.normal() * (side * (w.thickness / 2 + 0.15));
      for (std::size_t v : visited) {
        if (sim::pointInPolygon(model.spaces[v].footprint, p)) return true;
      }
    }
  }
  return false;
}

bool visitedSpace(const std::vector<std::size_t>& visited, const std::optional<std::size_t>& s) {
  return s && std::find(visited.begin(), visited.end(), *s) != visited.end();
}

void checkOpenings(const SceneGraph& map, const BuildingModel& model, std::size_t storey,
                   const CheckOptions& options, CheckReport& report) {
  const PlanAlignment& align = report.alignment;
  std::vector<std::size_t> planned;
  for (std::size_t i = 0; i < model.openings.size(); ++i) {
    const BimOpening& o = model.openings[i];
    if (o.storey == storey && o.isPassageKind()) planned.push_back(i);
  }
  std::vector<Eigen::Vector2d> detected;
  for (const auto& p : map.passages) detected.push_back(align.toModel(p.centroid));
  // Greedy on distance: the closest pairs first, each side used once.
  struct Pair {
    double d;
    std::size_t planned, detected;
  };
  std::vector<Pair> pairs;
  for (std::size_t a = 0; a < planned.size(); ++a) {
    const Eigen::Vector2d at = openingCentre(model, model.openings[planned[a]]);
    for (std::size_t b = 0; b < detected.size(); ++b) {
      const double d = (at - detected[b]).norm();
      if (d <= options.door_radius) pairs.push_back({d, a, b});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.d < y.d; });
  std::vector<int> match_of_planned(planned.size(), -1), match_of_detected(detected.size(), -1);
  for (const auto& p : pairs) {
    if (match_of_planned[p.planned] >= 0 || match_of_detected[p.detected] >= 0) continue;
    match_of_planned[p.planned] = static_cast<int>(p.detected);
    match_of_detected[p.detected] = static_cast<int>(p.planned);
  }
  for (std::size_t a = 0; a < planned.size(); ++a) {
    const BimOpening& o = model.openings[planned[a]];
    OpeningCheck c;
    c.model = planned[a];
    c.model_at = openingCentre(model, o);
    if (const int b = match_of_planned[a]; b >= 0) {
      c.detected = map.passages[b].id;
      c.detected_at = detected[b];
      c.offset = (c.model_at - c.detected_at).norm();
      c.status = c.offset <= options.door_tolerance ? CheckStatus::kMatched : CheckStatus::kMisaligned;
    } else {
      const bool seen = visitedSpace(report.visited_spaces, o.space_minus) ||
                        visitedSpace(report.visited_spaces, o.space_plus);
      c.status = seen ? CheckStatus::kMissing : CheckStatus::kUnobserved;
    }
    report.openings.push_back(c);
  }
  for (std::size_t b = 0; b < detected.size(); ++b) {
    if (match_of_detected[b] >= 0) continue;
    OpeningCheck c;
    c.status = CheckStatus::kUnexpected;
    c.detected = map.passages[b].id;
    c.detected_at = detected[b];
    report.openings.push_back(c);
  }
}

void checkWalls(const SceneGraph& map, const BuildingModel& model, std::size_t storey,
                const std::vector<ModelLine>& lines, const CheckOptions& options,
                CheckReport& report) {
  const PlanAlignment& align = report.alignment;
  const Rigid2 T{align.yaw, align.translation};
  const std::vector<MapWallPlan> walls = mapWalls(map, align.level, options.min_map_wall);
  // Each map wall goes to the model wall it lies closest to, when within the deviation limits.
  std::vector<int> model_of(walls.size(), -1);
  std::vector<Fit> fit_of(walls.size());
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const Eigen::Vector2d a = T(walls[i].a), b = T(walls[i].b);
    double best = options.wall_deviation;
    for (const auto& l : lines) {
      if (!compatible(walls[i], l)) continue;
      // Half of the map wall must lie along the model wall: a wall that only touches its end
      // belongs to the wall it continues.
      const Fit f = fitOf(a, b, l.line, 0.0);
      if (f.overlap_fraction < 0.5 || f.angle > options.wall_deviation_angle_deg * kPi / 180)
        continue;
      if (f.mid_offset < best) best = f.mid_offset, model_of[i] = static_cast<int>(l.wall), fit_of[i] = f;
    }
  }
  for (std::size_t w = 0; w < model.walls.size(); ++w) {
    if (!standsOn(model, model.walls[w], storey)) continue;
    WallCheck c;
    c.model = w;
    double best = INFINITY;
    for (std::size_t i = 0; i < walls.size(); ++i) {
      if (model_of[i] != static_cast<int>(w)) continue;
      c.detected.push_back(walls[i].id);
      if (fit_of[i].mid_offset < best) {
        best = fit_of[i].mid_offset;
        c.offset = fit_of[i].mid_offset;
        c.angle_deg = fit_of[i].angle * 180 / kPi;
      }
    }
    if (c.detected.empty()) {
      c.status = wallObserved(model, model.walls[w], report.visited_spaces) ? CheckStatus::kMissing
                                                                         : CheckStatus::kUnobserved;
    } else {
      const bool within = c.offset <= options.wall_offset && c.angle_deg <= options.wall_angle_deg;
      c.status = within ? CheckStatus::kMatched : CheckStatus::kMisaligned;
    }
    report.walls.push_back(c);
  }
  for (std::size_t i = 0; i < walls.size(); ++i) {
    if (model_of[i] >= 0) continue;
    WallCheck c;
    c.status = CheckStatus::kUnexpected;
    c.detected = {walls[i].id};
    report.walls.push_back(c);
  }
}

// Yaw and translation hypotheses by voting. Yaw: the differences of direction between map walls
// and the model lines they could lie on, weighted by the map wall's length, modulo 180 degrees;
// each of the strongest peaks gives two yaws. Translation, per yaw: every map wall parallel to a
// model line says where along that line's normal the map must go; every two non-parallel such
// constraints give a translation, voted into 10 cm cells; the strongest cells are the candidates.
std::vector<Rigid2> alignmentCandidates(const std::vector<MapWallPlan>& walls,
                                        const std::vector<ModelLine>& lines) {
  constexpr int kBins = 360;  // half-degree bins over 180 degrees
  std::vector<double> histogram(kBins, 0.0);
  for (const auto& m : walls) {
    const double am = angleOf(m.b - m.a);
    for (const auto& l : lines) {
      if (!compatible(m, l)) continue;
      double d = std::fmod(angleOf(l.line.u) - am, kPi);
      if (d < 0) d += kPi;
      histogram[static_cast<int>(d / kPi * kBins) % kBins] += m.length();
    }
  }
  std::vector<double> smooth(kBins);
  for (int b = 0; b < kBins; ++b) {
    smooth[b] = histogram[(b + kBins - 1) % kBins] + histogram[b] + histogram[(b + 1) % kBins];
  }
  std::vector<int> peaks;
  for (int round = 0; round < 6; ++round) {
    int top = -1;
    for (int b = 0; b < kBins; ++b) {
      const bool suppressed = std::any_of(peaks.begin(), peaks.end(), [&](int p) {
        const int d = std::abs(p - b);
        return std::min(d, kBins - d) < 10;  // 5 degrees
      });
      if (!suppressed && smooth[b] > 0 && (top < 0 || smooth[b] > smooth[top])) top = b;
    }
    if (top < 0) break;
    peaks.push_back(top);
  }
  std::vector<Rigid2> out;
  for (int peak : peaks) {
    for (double flip : {0.0, kPi}) {
      const double yaw = wrapPi((peak + 0.5) * kPi / kBins + flip);
      const Eigen::Matrix2d R = Eigen::Rotation2Dd(yaw).toRotationMatrix();
      struct Constraint {
        Eigen::Vector2d n;
        double value, weight;
      };
      std::vector<Constraint> constraints;
      for (const auto& m : walls) {
        const Eigen::Vector2d u = R * (m.b - m.a).normalized(), mid = R * (m.a + m.b) / 2;
        for (const auto& l : lines) {
          if (!compatible(m, l) || std::abs(u.x() * l.line.u.y() - u.y() * l.line.u.x()) > 0.05)
            continue;
          constraints.push_back({l.line.n, l.line.c - l.line.n.dot(mid), m.length()});
        }
      }
      struct Cell {
        double weight = 0.0;
        Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      };
      std::map<std::pair<long, long>, Cell> cells;
      for (std::size_t i = 0; i < constraints.size(); ++i) {
        for (std::size_t j = i + 1; j < constraints.size(); ++j) {
          const auto& a = constraints[i];
          const auto& b = constraints[j];
          const double det = a.n.x() * b.n.y() - a.n.y() * b.n.x();
          if (std::abs(det) < 0.5) continue;
          const Eigen::Vector2d t((a.value * b.n.y() - b.value * a.n.y()) / det,
                                  (b.value * a.n.x() - a.value * b.n.x()) / det);
          const double w = std::min(a.weight, b.weight);
          Cell& c = cells[{std::lround(t.x() / 0.1), std::lround(t.y() / 0.1)}];
          c.weight += w;
          c.sum += w * t;
        }
      }
      std::vector<std::pair<double, Eigen::Vector2d>> ranked;
      for (const auto& [key, c] : cells) ranked.emplace_back(c.weight, c.sum / c.weight);
      const std::size_t keep = std::min<std::size_t>(ranked.size(), 30);
      std::partial_sort(ranked.begin(), ranked.begin() + keep, ranked.end(),
                        [](const auto& x, const auto& y) { return x.first > y.first; });
      for (std::size_t k = 0; k < keep; ++k) out.push_back({yaw, ranked[k].second});
    }
  }
  return out;
}

void requireWalls(const BuildingModel& model, std::size_t storey,
                  const std::vector<ModelLine>& lines) {
  if (lines.empty()) {
    throw DataError(model.file + ": storey '" + model.storeys[storey].name +
                    "' has no walls to check a map against");
  }
}

}  // namespace

Eigen::Matrix3d levelling(const Eigen::Vector3d& up) {
  return Eigen::Quaterniond::FromTwoVectors(up.normalized(), Eigen::Vector3d::UnitZ())
      .toRotationMatrix();
}

Eigen::Vector2d PlanAlignment::toModel(const Eigen::Vector3d& map_point) const {
  return Eigen::Rotation2Dd(yaw).toRotationMatrix() * (level * map_point).head<2>() + translation;
}

Eigen::Matrix4d PlanAlignment::matrix() const {
  Eigen::Matrix4d yaw_t = Eigen::Matrix4d::Identity();
  yaw_t.block<2, 2>(0, 0) = Eigen::Rotation2Dd(yaw).toRotationMatrix();
  yaw_t.block<2, 1>(0, 3) = translation;
  Eigen::Matrix4d lev = Eigen::Matrix4d::Identity();
  lev.block<3, 3>(0, 0) = level;
  return yaw_t * lev;
}

PlanAlignment alignToModel(const SceneGraph& map, const BuildingModel& model, std::size_t storey) {
  PlanAlignment out;
  out.level = levelling(map.up());
  const std::vector<MapWallPlan> walls = mapWalls(map, out.level, 0.8);
  const std::vector<ModelLine> lines = modelLines(model, storey);
  out.map_walls = static_cast<int>(walls.size());
  requireWalls(model, storey, lines);
  const std::vector<Rigid2> candidates = alignmentCandidates(walls, lines);
  if (candidates.empty()) {
    throw DataError(model.file + ": the map has too few walls to align with (it needs two that "
                                 "are not parallel, each at least 0.8 m long)");
  }
  // The longest total of walls that fit wins; among equally good ones (a map of one
  // rectangular room fits any such room; a point-symmetric storey fits two ways round), the
  // smallest motion.
  std::vector<double> scores;
  for (const Rigid2& T : candidates) scores.push_back(score(walls, T, lines));
  const double top = *std::max_element(scores.begin(), scores.end());
  Rigid2 best;
  double best_motion = INFINITY;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const double motion = std::abs(wrapPi(candidates[i].yaw)) + candidates[i].t.norm() / 5.0;
    if (scores[i] >= 0.98 * top && motion < best_motion) best = candidates[i], best_motion = motion;
  }
  best = refine(walls, best, lines, &out.residual_m, &out.inlier_walls);
  out.yaw = wrapPi(best.yaw);
  out.translation = best.t;
  return out;
}

PlanAlignment alignmentFromMatrix(const Eigen::Matrix4d& T) {
  PlanAlignment out;
  out.automatic = false;
  // Level by the transform's own rotation: what it does to up is the levelling, the rest yaw.
  const Eigen::Matrix3d R = T.block<3, 3>(0, 0);
  out.level = levelling(R.transpose() * Eigen::Vector3d::UnitZ());
  const Eigen::Matrix3d yaw_part = R * out.level.transpose();
  out.yaw = std::atan2(yaw_part(1, 0), yaw_part(0, 0));
  out.translation = T.block<2, 1>(0, 3);
  return out;
}

PlanAlignment readAlignment(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw IoError(file + ": cannot be read");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(file + ": not JSON (" + e.what() + ")");
  }
  const auto it = j.find("T_model_map");
  if (it == j.end() || !it->is_array() || it->size() != 4) {
    throw ParseError(file + ": T_model_map: expected 4 rows of 4 numbers");
  }
  Eigen::Matrix4d T;
  for (int r = 0; r < 4; ++r) {
    const auto& row = (*it)[r];
    if (!row.is_array() || row.size() != 4) {
      throw ParseError(file + ": T_model_map[" + std::to_string(r) + "]: expected 4 numbers");
    }
    for (int c = 0; c < 4; ++c) {
      if (!row[c].is_number() || !std::isfinite(row[c].get<double>())) {
        throw ParseError(file + ": T_model_map[" + std::to_string(r) + "][" + std::to_string(c) +
                         "]: expected a finite number");
      }
      T(r, c) = row[c].get<double>();
    }
  }
  const Eigen::Matrix3d R = T.block<3, 3>(0, 0);
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-3 || R.determinant() < 0) {
    throw ParseError(file + ": T_model_map: its rotation part is not a rotation");
  }
  return alignmentFromMatrix(T);
}

std::string_view checkStatusName(CheckStatus status, bool wall) {
  switch (status) {
    case CheckStatus::kMatched: return "matched";
    case CheckStatus::kMisaligned: return wall ? "deviating" : "misaligned";
    case CheckStatus::kMissing: return "missing";
    case CheckStatus::kUnexpected: return "unexpected";
    case CheckStatus::kUnobserved: return "unobserved";
  }
  return "?";
}

std::size_t CheckReport::count(CheckStatus status, bool walls_not_openings) const {
  std::size_t n = 0;
  if (walls_not_openings) {
    for (const auto& w : walls) n += w.status == status;
  } else {
    for (const auto& o : openings) n += o.status == status;
  }
  return n;
}

CheckReport checkMap(const SceneGraph& map, const BuildingModel& model, std::size_t storey,
                     const PlanAlignment& alignment, const CheckOptions& options) {
  const std::vector<ModelLine> lines = modelLines(model, storey);
  requireWalls(model, storey, lines);
  CheckReport report;
  report.model_file = model.file;
  report.storey = storey;
  report.alignment = alignment;
  for (const auto& k : map.keyframes) {
    const auto s = spaceAt(model, storey, alignment.toModel(k.T_world_cam.translation()));
    if (s && std::find(report.visited_spaces.begin(), report.visited_spaces.end(), *s) ==
                 report.visited_spaces.end()) {
      report.visited_spaces.push_back(*s);
    }
  }
  std::sort(report.visited_spaces.begin(), report.visited_spaces.end());
  checkOpenings(map, model, storey, options, report);
  checkWalls(map, model, storey, lines, options, report);
  return report;
}

std::size_t applyModelPrior(SceneGraph& map, const CheckReport& report,
                            const BuildingModel& model) {
  std::size_t matched = 0;
  for (const auto& o : report.openings) {
    if (o.status != CheckStatus::kMatched || !o.model) continue;
    for (auto& p : map.passages) {
      if (p.id != o.detected) continue;
      p.bim_id = model.openings[*o.model].id;
      p.confidence = 1.0 - (1.0 - p.confidence) / 2.0;
      ++matched;
    }
  }
  return matched;
}

}  // namespace lintel::bim
