// bim check: the automatic alignment recovers a known map-to-model motion, and a model perturbed
// by a harness (one door removed, one moved by 0.5 m, one fake door added, one wall shifted by
// 0.3 m) gets exactly those four findings, on the fixture and (when present) the real buildings.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "lintel/bim/ifc_export.hpp"
#include "lintel/bim/ifc_import.hpp"
#include "lintel/bim/model_check.hpp"
#include "lintel/core/error.hpp"
#include "lintel/io/scene_graph_json.hpp"
#include <nlohmann/json.hpp>
#include "lintel/sim/floorplan.hpp"
#include "lintel/sim/random.hpp"
#include "code_models.hpp"

namespace lintel::bim {
namespace {

const std::filesystem::path kFixture =
    std::filesystem::path(LINTEL_TEST_DATA_DIR) / "bim" / "two_rooms_mm.ifc";
const std::filesystem::path kRealModels =
    std::filesystem::path(LINTEL_SOURCE_DIR) / ".." / "shared" / "data" / "ifc";
constexpr double kDeg = std::numbers::pi / 180;

// A point inside a footprint: the first cell centre of a 10 cm scan that lies in it.
Eigen::Vector2d pointInside(const std::vector<Eigen::Vector2d>& ring) {
  Eigen::Vector2d lo = ring[0], hi = ring[0];
  for (const auto& p : ring) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Eigen::Vector2d mid = (lo + hi) / 2;
  if (sim::pointInPolygon(ring, mid)) return mid;
  for (double y = lo.y() + 0.05; y < hi.y(); y += 0.1) {
    for (double x = lo.x() + 0.05; x < hi.x(); x += 0.1) {
      if (sim::pointInPolygon(ring, {x, y})) return {x, y};
    }
  }
  return mid;
}

// The map a perfect mapper would make of the storey, in a frame `yaw`, `shift` away from the
// model's (model = R(yaw) map + shift), with a few cm of deterministic noise: every wall seen
// from both sides, every door and doorway a passage, a keyframe in every space.
SceneGraph perfectMap(const BuildingModel& model, std::size_t storey, double yaw,
                      const Eigen::Vector2d& shift, double noise = 0.02) {
  sim::Rng rng(7);
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(yaw).toRotationMatrix();
  auto toMap = [&](const Eigen::Vector2d& p, double z) {
    const Eigen::Vector2d q = R.transpose() * (p - shift);
    return Eigen::Vector3d(q.x() + rng.uniform(-noise, noise), q.y() + rng.uniform(-noise, noise), z);
  };
  SceneGraph map;
  map.gravity_up = Eigen::Vector3d::UnitZ();
  for (std::size_t i = 0; i < model.walls.size(); ++i) {
    const BimWall& w = model.walls[i];
    if (!standsOn(model, w, storey)) continue;
    SgWall s;
    s.id = "w" + std::to_string(i);
    s.segment = {toMap(w.start, 0.0), toMap(w.end, 0.0)};
    s.thickness = w.thickness;
    s.length = w.length();
    map.walls.push_back(s);
  }
  for (std::size_t i = 0; i < model.openings.size(); ++i) {
    const BimOpening& o = model.openings[i];
    if (o.storey != storey || !o.isPassageKind()) continue;
    const BimWall& w = model.walls[o.wall];
    SgPassage p;
    p.id = "q" + std::to_string(i);
    p.centroid = toMap(w.start + w.direction() * o.offset, 1.0);
    p.width = o.width;
    map.passages.push_back(p);
  }
  for (const auto& s : model.spaces) {
    if (s.storey != storey) continue;
    SgKeyframe k;
    k.id = "k" + std::to_string(map.keyframes.size());
    k.T_world_cam.translation() = toMap(pointInside(s.footprint), 1.4);
    map.keyframes.push_back(k);
  }
  return map;
}

std::vector<std::size_t> storeysWithDoors(const BuildingModel& m) {
  std::vector<std::size_t> out;
  for (std::size_t s = 0; s < m.storeys.size(); ++s) {
    for (const auto& o : m.openings) {
      if (o.storey == s && o.isPassageKind()) {
        out.push_back(s);
        break;
      }
    }
  }
  return out;
}

void expectAlignmentRecovered(const BuildingModel& model, std::size_t storey) {
  for (const auto& [yaw_deg, shift] : std::vector<std::pair<double, Eigen::Vector2d>>{
           {20.0, {0.8, -0.6}}, {-20.0, {-1.0, 0.0}}, {7.0, {0.3, 0.9}}, {0.0, {0.0, 0.0}}}) {
    const SceneGraph map = perfectMap(model, storey, yaw_deg * kDeg, shift);
    const PlanAlignment a = alignToModel(map, model, storey);
    EXPECT_NEAR(a.yaw / kDeg, yaw_deg, 1.0) << model.file << " " << model.storeys[storey].name;
    // The error where the building is: at its walls' ends.
    double worst = 0.0;
    const Eigen::Matrix2d R = Eigen::Rotation2Dd(yaw_deg * kDeg).toRotationMatrix();
    for (const auto& w : map.walls) {
      const Eigen::Vector2d truth = R * w.segment[0].head<2>() + shift;
      worst = std::max(worst, (a.toModel(w.segment[0]) - truth).norm());
    }
    EXPECT_LT(worst, 0.05) << model.file << " " << model.storeys[storey].name << " yaw "
                           << yaw_deg;
  }
}

TEST(ModelCheck, TheAlignmentRecoversAMetreAndTwentyDegrees) {
  const BuildingModel model = importIfc(kFixture);
  expectAlignmentRecovered(model, 0);
}

TEST(ModelCheck, TheAlignmentOfTheRealBuildingsIsWithinFiveCentimetresAndADegree) {
  for (const char* name : {"AC20-FZK-Haus.ifc", "duplex.ifc"}) {
    const auto file = kRealModels / name;
    if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is not on this machine";
    const BuildingModel model = importIfc(file);
    for (std::size_t storey : storeysWithDoors(model)) expectAlignmentRecovered(model, storey);
  }
}

// The harness: picks four distinct changes that a check must see, applies them to a copy of
// the model, and says what each should be reported as.
struct Perturbed {
  BuildingModel model;
  std::string removed, moved, added, shifted_wall;  // model ids (the removed door's passage
  std::string removed_passage;                      // then has no counterpart)
};

double nearestOther(const BuildingModel& m, std::size_t storey, const Eigen::Vector2d& at,
                    std::size_t except) {
  double d = INFINITY;
  for (std::size_t i = 0; i < m.openings.size(); ++i) {
    const BimOpening& o = m.openings[i];
    if (i == except || o.storey != storey || !o.isPassageKind()) continue;
    const BimWall& w = m.walls[o.wall];
    d = std::min(d, (w.start + w.direction() * o.offset - at).norm());
  }
  return d;
}

bool hasPassageKindOpening(const BuildingModel& m, std::size_t wall) {
  for (const auto& o : m.openings) {
    if (o.wall == wall && o.isPassageKind()) return true;
  }
  return false;
}

std::optional<Perturbed> perturb(const BuildingModel& model, std::size_t storey) {
  Perturbed p{model, "", "", "", "", ""};
  BuildingModel& m = p.model;
  auto centre = [&](const BimOpening& o) {
    const BimWall& w = m.walls[o.wall];
    return Eigen::Vector2d(w.start + w.direction() * o.offset);
  };
  std::optional<std::size_t> removed, moved;
  for (std::size_t i = 0; i < m.openings.size(); ++i) {
    const BimOpening& o = m.openings[i];
    if (o.storey != storey || !o.isPassageKind()) continue;
    const double clear = nearestOther(m, storey, centre(o), i);
    const double room_along = m.walls[o.wall].length() - o.offset - o.width / 2;
    if (!removed && clear > 1.5) {
      removed = i;
    } else if (!moved && clear > 1.8 && room_along > 0.6) {
      moved = i;
    }
  }
  if (!removed || !moved) return std::nullopt;
  // A wall with no door or doorway, apart from the chosen doors' walls, is shifted 0.3 m.
  std::optional<std::size_t> shifted;
  for (std::size_t w = 0; w < m.walls.size() && !shifted; ++w) {
    if (standsOn(m, m.walls[w], storey) && !hasPassageKindOpening(m, w) && m.walls[w].length() > 1.5)
      shifted = w;
  }
  if (!shifted) return std::nullopt;
  // A fake door on a wall with doors, 1.6 m clear of every door and 0.6 m of the wall's ends.
  std::optional<BimOpening> fake;
  for (std::size_t w = 0; w < m.walls.size() && !fake; ++w) {
    const BimWall& wall = m.walls[w];
    if (!standsOn(m, wall, storey) || w == *shifted || !hasPassageKindOpening(m, w)) continue;
    for (double s = 0.6; s < wall.length() - 0.6 && !fake; s += 0.1) {
      const Eigen::Vector2d at = wall.start + wall.direction() * s;
      if (nearestOther(m, storey, at, m.openings.size()) < 1.6) continue;
      BimOpening o;
      o.id = "fake-door";
      o.name = "fake door";
      o.kind = BimOpeningKind::kDoor;
      o.storey = storey;
      o.wall = w;
      o.offset = s;
      o.width = 0.9;
      o.height = 2.0;
      const Eigen::Vector2d reach = wall.normal() * (wall.thickness / 2 + 0.3);
      o.space_minus = spaceAt(m, storey, at - reach);
      o.space_plus = spaceAt(m, storey, at + reach);
      fake = o;
    }
  }
  if (!fake) return std::nullopt;
  p.removed = m.openings[*removed].id;
  p.removed_passage = "q" + std::to_string(*removed);
  p.moved = m.openings[*moved].id;
  p.added = fake->id;
  p.shifted_wall = m.walls[*shifted].id;
  m.openings[*moved].offset += 0.5;
  const Eigen::Vector2d push = m.walls[*shifted].normal() * 0.3;
  m.walls[*shifted].start += push;
  m.walls[*shifted].end += push;
  m.openings.push_back(*fake);
  m.openings.erase(m.openings.begin() + static_cast<long>(*removed));
  return p;
}

// Every finding that is not "matched", as "status id" strings.
std::vector<std::string> flagged(const CheckReport& r, const BuildingModel& m) {
  std::vector<std::string> out;
  for (const auto& o : r.openings) {
    if (o.status == CheckStatus::kMatched || o.status == CheckStatus::kUnobserved) continue;
    out.push_back(std::string(checkStatusName(o.status)) + " " +
                  (o.model ? m.openings[*o.model].id : o.detected));
  }
  for (const auto& w : r.walls) {
    if (w.status == CheckStatus::kMatched || w.status == CheckStatus::kUnobserved) continue;
    out.push_back(std::string(checkStatusName(w.status, true)) + " " +
                  (w.model ? m.walls[*w.model].id : w.detected.at(0)));
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expectPerturbationsFound(const BuildingModel& model, std::size_t storey) {
  const std::string where = model.file + " storey " + model.storeys[storey].name;
  const SceneGraph map = perfectMap(model, storey, 15 * kDeg, {0.5, -0.4});
  const CheckReport baseline = checkMap(map, model, storey, alignToModel(map, model, storey));
  EXPECT_TRUE(flagged(baseline, model).empty()) << where;
  const auto p = perturb(model, storey);
  ASSERT_TRUE(p) << where << ": the harness found no four places to perturb";
  const CheckReport r = checkMap(map, p->model, storey, alignToModel(map, p->model, storey));
  std::vector<std::string> expected = {"deviating " + p->shifted_wall, "misaligned " + p->moved,
                                       "missing " + p->added, "unexpected " + p->removed_passage};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(flagged(r, p->model), expected) << where;
  for (const auto& o : r.openings) {
    if (o.model && p->model.openings[*o.model].id == p->moved) {
      EXPECT_NEAR(o.offset, 0.5, 0.1);
    }
  }
}

TEST(ModelCheck, AMapOfTheFixtureMatchesEveryDoorAndFlagsNothing) {
  const BuildingModel model = importIfc(kFixture);
  // Too small for the harness (no 1.6 m of clear wall for a fake door): the baseline only.
  const SceneGraph map = perfectMap(model, 0, 15 * kDeg, {0.5, -0.4});
  const CheckReport baseline = checkMap(map, model, 0, alignToModel(map, model, 0));
  EXPECT_TRUE(flagged(baseline, model).empty());
  EXPECT_EQ(baseline.count(CheckStatus::kMatched), 3u);  // the door, the doorway, the front door
}

// A corridor (y 0..2) with four 3 x 4 m rooms north of it, a door into each; built in code so
// that the harness runs on a fresh machine too.
BuildingModel corridorModel() {
  BuildingModel m;
  m.file = "corridor";
  m.storeys = {{"s", "ground", 0.0}};
  auto wall = [&](Eigen::Vector2d a, Eigen::Vector2d b) { return test::addWall(m, a, b, 0.15); };
  auto space = [&](double x0, double y0, double x1, double y1) {
    test::addSpace(m, x0, y0, x1, y1);
  };
  wall({0, 0}, {12, 0});
  const std::size_t north = wall({0, 2}, {12, 2});
  wall({0, 6}, {12, 6});
  wall({0, 0}, {0, 6});
  for (int r = 1; r <= 4; ++r) wall({3.0 * r, 2}, {3.0 * r, 6});
  space(0.08, 0.08, 11.92, 1.92);
  for (int r = 0; r < 4; ++r) space(3.0 * r + 0.08, 2.08, 3.0 * r + 2.92, 5.92);
  for (int r = 0; r < 4; ++r) {
    BimOpening o;
    o.id = "door" + std::to_string(r);
    o.kind = BimOpeningKind::kDoor;
    o.wall = north;
    o.offset = 3.0 * r + (r == 3 ? 0.7 : 1.5);  // the last one near its room's corner
    o.width = 0.9, o.height = 2.0;
    o.space_minus = 0, o.space_plus = r + 1;
    m.openings.push_back(o);
  }
  return m;
}

TEST(ModelCheck, OnACorridorThePerturbationsAreReportedAndNothingElse) {
  expectPerturbationsFound(corridorModel(), 0);
}

TEST(IfcExport, AMapWrittenAsIfcReadsBackWithItsWallsAndDoors) {
  const BuildingModel planned = corridorModel();
  SceneGraph map = perfectMap(planned, 0, 0.0, Eigen::Vector2d::Zero(), 0.0);
  for (auto& w : map.walls) w.top = 2.7;
  for (auto& p : map.passages) {
    p.height = 2.0;
    p.wall = "w1";  // the corridor's north wall, in perfectMap's ids
    SgDoor d;
    d.id = "d" + p.id.substr(1);
    d.width = p.width;
    d.height = 2.0;
    p.door = d.id;
    map.doors.push_back(d);
  }
  const BuildingModel built = importIfcText(exportIfc(map, "corridor"), "asbuilt.ifc");
  EXPECT_EQ(built.schema, "IFC4");
  ASSERT_EQ(built.walls.size(), map.walls.size());
  for (std::size_t i = 0; i < built.walls.size(); ++i) {
    EXPECT_NEAR(built.walls[i].length(), planned.walls[i].length(), 1e-6);
    EXPECT_NEAR(built.walls[i].thickness, planned.walls[i].thickness, 1e-6);
  }
  ASSERT_EQ(built.openings.size(), 4u);
  for (const auto& o : built.openings) {
    EXPECT_EQ(o.kind, BimOpeningKind::kDoor);
    EXPECT_NEAR(o.width, 0.9, 1e-6);
    EXPECT_NEAR(o.leaf_height, 2.0, 1e-9);
  }
  // The map checked against its own export: every door where it is.
  const CheckReport r = checkMap(map, built, 0, alignToModel(map, built, 0));
  EXPECT_EQ(r.count(CheckStatus::kMatched), 4u);
  EXPECT_LT(r.alignment.residual_m, 1e-6);
}

TEST(ModelPrior, PassagesTheModelHasGetItsIdsAndHalfTheirDoubtGoes) {
  BuildingModel planned = corridorModel();
  SceneGraph map = perfectMap(planned, 0, 0.1, {0.3, 0.2});
  for (auto& p : map.passages) p.confidence = 0.6, p.wall = "w1";  // the north wall
  // One door the model no longer has: its passage stays as it was.
  planned.openings.erase(planned.openings.begin());
  const CheckReport r = checkMap(map, planned, 0, alignToModel(map, planned, 0));
  EXPECT_EQ(applyModelPrior(map, r, planned), 3u);
  std::size_t with_id = 0;
  for (const auto& p : map.passages) {
    if (p.bim_id) {
      ++with_id;
      EXPECT_EQ(*p.bim_id, "door" + p.id.substr(1));  // perfectMap's q<i> is the model's door i
      EXPECT_NEAR(p.confidence, 0.8, 1e-12);
    } else {
      EXPECT_NEAR(p.confidence, 0.6, 1e-12);
    }
  }
  EXPECT_EQ(with_id, 3u);
  // scene_graph.json keeps the id.
  const SceneGraph back = io::sceneGraphFromJson(io::sceneGraphToJson(map), "sg.json");
  for (std::size_t i = 0; i < map.passages.size(); ++i) {
    EXPECT_EQ(back.passages[i].bim_id, map.passages[i].bim_id);
  }
}

TEST(ModelCheck, OnTheRealBuildingsThePerturbationsAreReportedAndNothingElse) {
  for (const char* name : {"AC20-FZK-Haus.ifc", "duplex.ifc"}) {
    const auto file = kRealModels / name;
    if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is not on this machine";
    const BuildingModel model = importIfc(file);
    for (std::size_t storey : storeysWithDoors(model)) expectPerturbationsFound(model, storey);
  }
}

TEST(ModelCheck, AGivenAlignmentIsReadAndABadOneNamesItsKey) {
  const auto dir = std::filesystem::temp_directory_path() / "lintel_align_test";
  std::filesystem::create_directories(dir);
  const auto good = dir / "align.json";
  {
    std::ofstream(good) << R"({"T_model_map": [[0,-1,0,2],[1,0,0,3],[0,0,1,0],[0,0,0,1]]})";
  }
  const PlanAlignment a = readAlignment(good.string());
  EXPECT_NEAR(a.yaw / kDeg, 90.0, 1e-9);
  EXPECT_NEAR((a.toModel({1, 0, 0}) - Eigen::Vector2d(2, 4)).norm(), 0.0, 1e-12);
  const auto bad = dir / "bad.json";
  {
    std::ofstream(bad) << R"({"T_model_map": [[1,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})";
  }
  try {
    readAlignment(bad.string());
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), bad.string() + ": T_model_map[0]: expected 4 numbers");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lintel::bim
