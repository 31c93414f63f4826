// The page data of lintel view (docs/viewer.md "Page data"): known graphs, exact geometry.
#include <gtest/gtest.h>

#include "lintel/core/error.hpp"
#include "lintel/io/scene_graph_json.hpp"
#include "lintel/topology/route.hpp"
#include "lintel/view/scene_view.hpp"

namespace lintel::view {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using nlohmann::json;

Vector3d vec(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

void expectNear(const json& j, const Vector3d& expected, double tol = 1e-3) {
  EXPECT_LT((vec(j) - expected).norm(), tol) << j.dump() << " vs " << expected.transpose();
}

const json& byId(const json& list, const std::string& id) {
  for (const auto& item : list)
    if (item.at("id") == id) return item;
  throw std::runtime_error("no " + id);
}

// Two 4 x 3 m rooms (x in [0, 4] and [4, 8]) split by the wall x = 4 (2.5 m high, 0.2 m thick),
// with a 1 m wide, 2 m high doorway q0 at y = 1.5 holding the closed door d0 when `closed`.
SceneGraph twoRooms(bool closed = false) {
  SceneGraph g;
  g.gravity_up = Vector3d::UnitZ();
  SgWall w;
  w.id = "w0";
  w.plane = Plane{Vector3d::UnitX(), -4};
  w.segment = {Vector3d(4, 0, 0), Vector3d(4, 3, 0)};
  w.bottom = 0, w.top = 2.5, w.length = 3, w.thickness = 0.2;
  g.walls.push_back(w);
  SgGround ground;
  ground.id = "g0";
  ground.plane = Plane{Vector3d::UnitZ(), 0};
  g.grounds.push_back(ground);
  SgPassage q;
  q.id = "q0";
  q.centroid = {4, 1.5, 1};
  q.width = 1, q.height = 2;
  q.kind = PassageKind::kDoorway;
  q.traversable = !closed;
  q.wall = "w0";
  if (closed) {
    SgDoor d;
    d.id = "d0";
    d.centroid = {4, 1.5, 1};
    d.width = 0.9, d.height = 2;
    d.state = DoorState::kClosed;
    d.wall = "w0";
    d.plane = Plane{Vector3d::UnitX(), -4};
    g.doors.push_back(d);
    q.door = "d0";
    g.edges.push_back({"q0", "d0", Relation::kPassageDoor});
  }
  g.passages.push_back(q);
  for (int i = 0; i < 2; ++i) {
    SgRoom r;
    r.id = "r" + std::to_string(i);
    const double x0 = 4.0 * i;
    r.polygon = {{x0 + 0.1, 0.1}, {x0 + 3.9, 0.1}, {x0 + 3.9, 2.9}, {x0 + 0.1, 2.9}};
    r.centroid = {x0 + 2, 1.5};
    r.area = 3.8 * 2.8;
    g.rooms.push_back(r);
    g.edges.push_back({"q0", r.id, Relation::kJoins});
  }
  SgKeyframe k;
  k.id = "k0";
  k.T_world_cam.translation() = Vector3d(1, 2, 1.5);
  g.keyframes.push_back(k);
  g.edges.push_back({"k0", "w0", Relation::kObserves});
  return g;
}

TEST(SceneView, AWallIsCutByItsPassageIntoPanelsALintelAndTwoCaps) {
  const json data = viewData(twoRooms(), {});
  const json& wall = byId(data.at("walls"), "w0");
  // The whole face: (4, 0) to (4, 3), 0 to 2.5 m.
  expectNear(wall.at("corners").at(0), {4, 0, 0});
  expectNear(wall.at("corners").at(2), {4, 3, 2.5});
  // Panels: y in [0, 1], the lintel over the doorway (y in [1, 2], z in [2, 2.5]), y in [2, 3].
  const json& panels = wall.at("panels");
  ASSERT_EQ(panels.size(), 3u);
  expectNear(panels[0][0], {4, 0, 0});
  expectNear(panels[0][2], {4, 1, 2.5});
  expectNear(panels[1][0], {4, 1, 2});
  expectNear(panels[1][2], {4, 2, 2.5});
  expectNear(panels[2][0], {4, 2, 0});
  expectNear(panels[2][2], {4, 3, 2.5});
  // The caps: bands 0.2 m deep (the wall's thickness) at its top, broken at the doorway.
  const json& caps = wall.at("caps");
  ASSERT_EQ(caps.size(), 2u);
  double xs[2] = {vec(caps[0][0]).x(), vec(caps[0][2]).x()};
  EXPECT_NEAR(std::abs(xs[0] - xs[1]), 0.2, 1e-3);
  EXPECT_NEAR(vec(caps[0][0]).z(), 2.5, 1e-3);
  EXPECT_NEAR(vec(caps[0][1]).y(), 1.0, 1e-3);
  EXPECT_NEAR(vec(caps[1][0]).y(), 2.0, 1e-3);
}

SgPassage doorway(const std::string& id, double y, double width, double height) {
  SgPassage q;
  q.id = id;
  q.centroid = {4, y, height / 2};
  q.width = width, q.height = height;
  q.kind = PassageKind::kDoorway;
  q.traversable = true;
  q.wall = "w0";
  return q;
}

// The panels of a wall as [y0, y1, z0, z1] (the wall runs along y at x = 4).
std::vector<std::array<double, 4>> panelBoxes(const json& wall) {
  std::vector<std::array<double, 4>> out;
  for (const auto& p : wall.at("panels")) {
    const Vector3d a = vec(p[0]), c = vec(p[2]);
    out.push_back({std::min(a.y(), c.y()), std::max(a.y(), c.y()), a.z(), c.z()});
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expectBoxes(const std::vector<std::array<double, 4>>& got,
                 const std::vector<std::array<double, 4>>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i)
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[i][k], want[i][k], 1e-3) << "panel " << i << " coordinate " << k;
}

TEST(SceneView, OverlappingPassagesKeepEachTheirOwnTopAndTheWallEndsCutTheirs) {
  SceneGraph g = twoRooms();
  // q0 (y 0.5 to 1.5, 2 m high) overlaps q1 (y 1.2 to 2.0, 2.4 m); q2 runs past the wall's end
  // (y 2.6 to 3.4); q3 lies beyond it (y 4 to 5) and cuts nothing.
  g.passages = {doorway("q0", 1.0, 1.0, 2.0), doorway("q1", 1.6, 0.8, 2.4), doorway("q2", 3.0, 0.8, 2.0),
                doorway("q3", 4.5, 1.0, 2.0)};
  g.edges.clear();
  expectBoxes(panelBoxes(byId(viewData(g, {}).at("walls"), "w0")),
              {{0.0, 0.5, 0.0, 2.5}, {0.5, 1.2, 2.0, 2.5}, {1.2, 2.0, 2.4, 2.5}, {2.0, 2.6, 0.0, 2.5},
               {2.6, 3.0, 2.0, 2.5}});
  // The same wall drawn from its other end: the same panels.
  std::swap(g.walls[0].segment[0], g.walls[0].segment[1]);
  expectBoxes(panelBoxes(byId(viewData(g, {}).at("walls"), "w0")),
              {{0.0, 0.5, 0.0, 2.5}, {0.5, 1.2, 2.0, 2.5}, {1.2, 2.0, 2.4, 2.5}, {2.0, 2.6, 0.0, 2.5},
               {2.6, 3.0, 2.0, 2.5}});
}

TEST(SceneView, TheGeometryTurnsWithTheGraphsUp) {
  // The two rooms with up = +y instead of +z: (x, y, z) -> (x, z, -y) keeps a right-handed frame.
  auto turn = [](const Vector3d& p) { return Vector3d(p.x(), p.z(), -p.y()); };
  SceneGraph g = twoRooms();
  g.gravity_up = Vector3d::UnitY();
  for (auto& w : g.walls) {
    for (auto& p : w.segment) p = turn(p);
    w.plane = Plane{turn(w.plane.n), w.plane.d};
  }
  for (auto& q : g.passages) q.centroid = turn(q.centroid);
  g.grounds[0].plane = Plane{Vector3d::UnitY(), 0};
  for (auto& k : g.keyframes) k.T_world_cam.translation() = turn(k.T_world_cam.translation());
  const json data = viewData(g, {});
  const json& wall = byId(data.at("walls"), "w0");
  // The face spans up (now y) from 0 to 2.5, along the turned wall (z from 0 to -3).
  expectNear(wall.at("corners").at(0), {4, 0, 0});
  expectNear(wall.at("corners").at(2), {4, 2.5, -3});
  expectNear(data.at("frame").at("up"), {0, 1, 0});
  // The passage's frame keeps its width along the wall and its height along up.
  const json& q = byId(data.at("passages"), "q0");
  Vector3d lo = Vector3d::Constant(1e9), hi = Vector3d::Constant(-1e9);
  for (const auto& c : q.at("corners")) lo = lo.cwiseMin(vec(c)), hi = hi.cwiseMax(vec(c));
  EXPECT_LT((lo - Vector3d(4, 0, -2)).norm(), 1e-3);
  EXPECT_LT((hi - Vector3d(4, 2, -1)).norm(), 1e-3);
}

TEST(SceneView, AnEmptyGraphGivesEmptyLayersAndABox) {
  const json data = viewData(SceneGraph{}, {});
  for (const char* layer : {"walls", "doors", "windows", "passages", "rooms", "floors", "grounds", "nodes", "edges"})
    EXPECT_TRUE(data.at(layer).empty()) << layer;
  EXPECT_TRUE(data.at("routes").empty());
  EXPECT_TRUE(data.at("keyframes").at("ids").empty());
  expectNear(data.at("bounds").at("min"), {0, 0, 0});
}

TEST(SceneView, EachItemIsOnItsStoreyAndEachGroundSpansItsOwn) {
  SceneGraph g = twoRooms();
  g.floors = {{"f0", 0.0}, {"f1", 3.0}};
  SgWall upper = g.walls[0];
  upper.id = "w1";
  upper.segment = {Vector3d(0, 0, 3), Vector3d(0, 1, 3)};  // a 1 m wall upstairs, at x = 0
  upper.bottom = 3, upper.top = 5.5;
  g.walls.push_back(upper);
  SgGround up_ground = g.grounds[0];
  up_ground.id = "g1";
  up_ground.plane = Plane{Vector3d::UnitZ(), -3};
  up_ground.height = 3;
  g.grounds.push_back(up_ground);
  const json data = viewData(g, {});
  EXPECT_EQ(byId(data.at("walls"), "w0").at("storey"), "f0");
  EXPECT_EQ(byId(data.at("walls"), "w1").at("storey"), "f1");
  EXPECT_EQ(byId(data.at("passages"), "q0").at("storey"), "f0");
  EXPECT_EQ(byId(data.at("rooms"), "r0").at("storey"), "f0");  // no floor_has_room: the lowest
  // The upper ground covers only the upper wall: x = 0, y from 0 to 1 (plus its thickness 0).
  Vector3d lo = Vector3d::Constant(1e9), hi = Vector3d::Constant(-1e9);
  for (const auto& c : byId(data.at("grounds"), "g1").at("corners")) lo = lo.cwiseMin(vec(c)), hi = hi.cwiseMax(vec(c));
  EXPECT_LT((lo - Vector3d(0, 0, 3)).norm(), 1e-3);
  EXPECT_LT((hi - Vector3d(0, 1, 3)).norm(), 1e-3);
  // The lower one spans its wall and rooms: x from 0.1 to 7.9, y from 0 to 3.
  lo = Vector3d::Constant(1e9), hi = Vector3d::Constant(-1e9);
  for (const auto& c : byId(data.at("grounds"), "g0").at("corners")) lo = lo.cwiseMin(vec(c)), hi = hi.cwiseMax(vec(c));
  EXPECT_LT((lo - Vector3d(0.1, 0, 0)).norm(), 1e-3);
  EXPECT_LT((hi - Vector3d(7.9, 3, 0)).norm(), 1e-3);
}

TEST(SceneView, DoorsAndPassagesAreUprightRectanglesInTheirPlanes) {
  const json data = viewData(twoRooms(true), {});
  const json& door = byId(data.at("doors"), "d0");
  EXPECT_EQ(door.at("state"), "closed");
  // 0.9 m along the wall (y), 2 m up, centred at (4, 1.5, 1).
  Vector3d lo = Vector3d::Constant(1e9), hi = Vector3d::Constant(-1e9);
  for (const auto& c : door.at("corners")) lo = lo.cwiseMin(vec(c)), hi = hi.cwiseMax(vec(c));
  EXPECT_LT((lo - Vector3d(4, 1.05, 0)).norm(), 1e-3);
  EXPECT_LT((hi - Vector3d(4, 1.95, 2)).norm(), 1e-3);
  for (const auto& c : door.at("top")) EXPECT_NEAR(vec(c).z(), 2.0, 1e-3);
  const json& passage = byId(data.at("passages"), "q0");
  EXPECT_EQ(passage.at("kind"), "doorway");
  EXPECT_EQ(passage.at("traversable"), false);
  expectNear(passage.at("corners").at(0), {4, 1, 0});
  expectNear(passage.at("corners").at(2), {4, 2, 2});
  // The threshold: as deep as the wall and 4 cm more, 3 cm over the floor.
  for (const auto& c : passage.at("sill")) {
    EXPECT_NEAR(vec(c).z(), 0.03, 1e-3);
    EXPECT_NEAR(std::abs(vec(c).x() - 4), 0.12, 1e-3);
  }
}

TEST(SceneView, RoomsStandOnTheFloorOfTheirStorey) {
  SceneGraph g = twoRooms();
  g.floors = {{"f0", 0.0}, {"f1", 3.0}};
  g.edges.push_back({"f0", "r0", Relation::kFloorHasRoom});
  g.edges.push_back({"f1", "r1", Relation::kFloorHasRoom});
  const json data = viewData(g, {});
  for (const auto& p : byId(data.at("rooms"), "r0").at("outline")) EXPECT_NEAR(vec(p).z(), 0.0, 1e-9);
  for (const auto& p : byId(data.at("rooms"), "r1").at("outline")) EXPECT_NEAR(vec(p).z(), 3.0, 1e-9);
  EXPECT_EQ(byId(data.at("rooms"), "r1").at("floor"), "f1");
  expectNear(byId(data.at("rooms"), "r1").at("centre"), {6, 1.5, 3});
  EXPECT_EQ(byId(data.at("floors"), "f1").at("rooms"), json::array({"r1"}));
  // The floor's node sits amid its rooms.
  expectNear(byId(data.at("nodes"), "f1").at("anchor"), {6, 1.5, 3});
}

TEST(SceneView, EveryPairOfRoomsHasTheRouteOfLintelRoute) {
  const SceneGraph g = twoRooms();
  const json data = viewData(g, {});
  const json& routes = data.at("routes");
  ASSERT_EQ(routes.size(), 2u);
  for (const auto& [from, to] : {std::pair{"r0", "r1"}, std::pair{"r1", "r0"}}) {
    const json& r = routes.at(std::string(from) + ">" + to);
    const topology::Route expected = topology::planRoute(g, from, to);
    ASSERT_TRUE(r.at("found").get<bool>());
    EXPECT_EQ(r.at("rooms"), json(expected.rooms));
    EXPECT_EQ(r.at("passages"), json(expected.passages));
    EXPECT_NEAR(r.at("length").get<double>(), expected.length, 1e-3);
    ASSERT_EQ(r.at("path").size(), expected.path.size());
    for (std::size_t i = 0; i < expected.path.size(); ++i)  // 0.3 m over the floor
      expectNear(r.at("path")[i], {expected.path[i].x(), expected.path[i].y(), 0.3});
  }
}

TEST(SceneView, ARoomNamedAsAnotherRoomsIdDoesNotTakeItsRoutes) {
  SceneGraph g = twoRooms();
  g.rooms[0].name = "r1";  // r0 is called "r1"
  const json data = viewData(g, {});
  EXPECT_EQ(data.at("routes").at("r1>r0").at("rooms"), json::array({"r1", "r0"}));
  EXPECT_EQ(topology::findRoom(g, "r1").id, "r1");
}

TEST(SceneView, ARouteBehindAClosedDoorIsNotFoundButSaysItExists) {
  const json data = viewData(twoRooms(true), {});
  const json& r = data.at("routes").at("r0>r1");
  EXPECT_FALSE(r.at("found").get<bool>());
  EXPECT_TRUE(r.at("through_closed_doors").get<bool>());
}

TEST(SceneView, WithManyRoomsRoutesRunStraightThroughThePassages) {
  ViewInputs inputs;
  inputs.max_metric_route_rooms = 1;
  const json data = viewData(twoRooms(), inputs);
  const json& path = data.at("routes").at("r0>r1").at("path");
  ASSERT_EQ(path.size(), 3u);  // room centre, passage centre, room centre
  expectNear(path[0], {2, 1.5, 0.3});
  expectNear(path[1], {4, 1.5, 0.3});
  expectNear(path[2], {6, 1.5, 0.3});
  EXPECT_NEAR(data.at("routes").at("r0>r1").at("length").get<double>(), 4.0, 1e-3);
  EXPECT_NE(data.at("route_note").get<std::string>().find("straight"), std::string::npos);
  EXPECT_FALSE(data.at("routes").at("r0>r1").at("metric").get<bool>());
  // Above max_route_rooms, none.
  inputs.max_route_rooms = 1;
  EXPECT_TRUE(viewData(twoRooms(), inputs).at("routes").empty());
}

TEST(SceneView, NodesCarryTheirSceneGraphJsonAndKeyframesComeAsArrays) {
  const SceneGraph g = twoRooms(true);
  const json data = viewData(g, {});
  const json written = io::sceneGraphToJson(g);
  EXPECT_EQ(byId(data.at("nodes"), "d0").at("attributes"), written.at("doors").at(0));
  EXPECT_EQ(byId(data.at("nodes"), "w0").at("layer"), "building");
  EXPECT_EQ(byId(data.at("nodes"), "q0").at("layer"), "structure");
  EXPECT_EQ(data.at("edges"), written.at("edges"));
  const json& k = data.at("keyframes");
  EXPECT_EQ(k.at("ids"), json::array({"k0"}));
  EXPECT_EQ(k.at("positions"), json::array({1.0, 2.0, 1.5}));
  EXPECT_EQ(k.at("orientations"), json::array({0.0, 0.0, 0.0, 1.0}));
  // Without --trajectory the trajectory is the keyframes'.
  EXPECT_EQ(data.at("trajectory"), json::array({1.0, 2.0, 1.5}));
  EXPECT_EQ(data.at("format"), "lintel-view");
}

TEST(SceneView, PointsBeyondTheCapAreThinnedByARegularStride) {
  ViewInputs inputs;
  inputs.max_points = 4;
  io::PointCloud cloud;
  for (int i = 0; i < 10; ++i) {
    cloud.points.emplace_back(static_cast<float>(i), 0.f, 0.f);
    cloud.colors.push_back({static_cast<std::uint8_t>(i), 0, 0});
  }
  inputs.points = cloud;
  const json data = viewData(twoRooms(), inputs);
  // Stride 3: points 0, 3, 6, 9.
  EXPECT_EQ(data.at("points").at("positions"),
            json::array({0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 6.0, 0.0, 0.0, 9.0, 0.0, 0.0}));
  EXPECT_EQ(data.at("points").at("colors"), json::array({0, 0, 0, 3, 0, 0, 6, 0, 0, 9, 0, 0}));
}

TEST(SceneView, ThePageHoldsTheDataWhereNoTextOfTheGraphCanEndItsElement) {
  const json data{{"title", "</script><script>alert(1)</script> & more"}};
  const std::string page = viewPage("<html><!--LINTEL_VIEW_DATA--></html>", data);
  EXPECT_EQ(page,
            "<html><script type=\"application/json\" id=\"lintel-view-data\">"
            "{\"title\":\"\\u003c/script\\u003e\\u003cscript\\u003ealert(1)\\u003c/script\\u003e "
            "\\u0026 more\"}</script></html>");
  // The escapes read back as the same text.
  const std::string body = page.substr(page.find('{'), page.rfind('}') - page.find('{') + 1);
  EXPECT_EQ(json::parse(body), data);
  EXPECT_THROW(viewPage("<html></html>", data), DataError);
  // Text that is not UTF-8 (a file name) is replaced, not an exception.
  const std::string latin1 = viewPage("<!--LINTEL_VIEW_DATA-->", json{{"title", "caf\xe9"}});
  EXPECT_NE(latin1.find("caf\xef\xbf\xbd"), std::string::npos);
}

}  // namespace
}  // namespace lintel::view
