#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../test_util.hpp"
#include "lintel/core/error.hpp"
#include "lintel/io/scene_graph_json.hpp"

namespace lintel::io {
namespace {

SceneGraph twoRoomsAndAWall() {
  SceneGraph g;
  SgWall w;
  w.id = "w0";
  w.plane = Plane{Eigen::Vector3d::UnitX(), -2.0};
  w.segment = {Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(2, 4, 0)};
  w.top = 2.5;
  w.length = 4.0;
  w.thickness = 0.12;
  g.walls.push_back(w);
  SgPassage q;
  q.id = "q0";
  q.kind = PassageKind::kArchway;
  q.wall = "w0";
  q.traversable = true;
  g.passages.push_back(q);
  for (const char* id : {"r0", "r1"}) {
    SgRoom r;
    r.id = id;
    r.polygon = {{0, 0}, {2, 0}, {2, 4}};
    r.kind = std::string(id) == "r1" ? RoomKind::kCorridor : RoomKind::kRoom;
    g.rooms.push_back(r);
    g.edges.push_back({"q0", id, Relation::kJoins});
  }
  g.floors.push_back({"f0", 0.0});
  return g;
}

TEST(SceneGraphJson, VersionTwoKeepsWallThicknessAndVocabularyWords) {
  const SceneGraph g = twoRoomsAndAWall();
  const nlohmann::json j = sceneGraphToJson(g);
  EXPECT_EQ(j["version"], 2);
  EXPECT_DOUBLE_EQ(j["walls"][0]["thickness"].get<double>(), 0.12);
  EXPECT_EQ(j["passages"][0]["kind"], "archway");
  EXPECT_EQ(j["rooms"][1]["kind"], "corridor");
  EXPECT_EQ(j["edges"][0]["relation"], "joins");
  const SceneGraph back = sceneGraphFromJson(j, "sg.json");
  EXPECT_DOUBLE_EQ(back.getWall("w0").thickness, 0.12);
  EXPECT_EQ(back.getPassage("q0").kind, PassageKind::kArchway);
  EXPECT_EQ(back.getRoom("r1").kind, RoomKind::kCorridor);
  EXPECT_EQ(back.edges[1].relation, Relation::kJoins);
}

TEST(SceneGraphJson, VersionOneStillReadsWithUnknownThickness) {
  nlohmann::json v1 = sceneGraphToJson(twoRoomsAndAWall());
  v1["version"] = 1;
  v1["walls"][0].erase("thickness");
  EXPECT_DOUBLE_EQ(sceneGraphFromJson(v1, "old.json").getWall("w0").thickness, 0.0);
  v1["walls"][0]["thickness"] = 0.1;  // not a version 1 key
  test::expectErrorMentions<ConfigError>([&] { sceneGraphFromJson(v1, "old.json"); },
                                         {"old.json", "walls[0]", "thickness"});
  nlohmann::json v3 = sceneGraphToJson(twoRoomsAndAWall());
  v3["version"] = 3;
  test::expectErrorMentions<ConfigError>([&] { sceneGraphFromJson(v3, "new.json"); },
                                         {"new.json", "version"});
  nlohmann::json no_thickness = sceneGraphToJson(twoRoomsAndAWall());
  no_thickness["walls"][0].erase("thickness");
  test::expectErrorMentions<ConfigError>([&] { sceneGraphFromJson(no_thickness, "v2.json"); },
                                         {"v2.json", "walls[0].thickness"});
}

TEST(SceneGraphJson, WordsOutsideAVocabularyAreErrorsNamingTheKey) {
  const nlohmann::json good = sceneGraphToJson(twoRoomsAndAWall());
  nlohmann::json bad = good;
  bad["passages"][0]["kind"] = "portal";
  test::expectErrorMentions<ConfigError>(
      [&] { sceneGraphFromJson(bad, "sg.json"); },
      {"sg.json", "passages[0].kind", "portal", "doorway, archway or unknown"});
  bad = good;
  bad["rooms"][0]["kind"] = "hall";
  test::expectErrorMentions<ConfigError>([&] { sceneGraphFromJson(bad, "sg.json"); },
                                         {"rooms[0].kind", "hall"});
  bad = good;
  bad["edges"][0]["relation"] = "leads_to";
  test::expectErrorMentions<ConfigError>([&] { sceneGraphFromJson(bad, "sg.json"); },
                                         {"edges[0].relation", "leads_to"});
}

TEST(SceneGraph, LookupTripleForEveryNodeKind) {
  const SceneGraph g = twoRoomsAndAWall();
  EXPECT_TRUE(g.hasNode("f0"));
  EXPECT_FALSE(g.hasNode("f1"));
  EXPECT_EQ(g.findRoom("r1"), &g.rooms[1]);
  EXPECT_EQ(g.findPassage("q1"), nullptr);
  EXPECT_EQ(g.findGround("g0"), nullptr);
  EXPECT_EQ(&g.getFloor("f0"), &g.floors[0]);
  test::expectErrorMentions<DataError>([&] { g.getRoom("r7"); }, {"room", "r7"});
  test::expectErrorMentions<DataError>([&] { g.getKeyframe("k0"); }, {"keyframe", "k0"});
  test::expectErrorMentions<DataError>([&] { g.getWindow("n0"); }, {"window", "n0"});
}

TEST(Vocabulary, EveryWordReadsBackAsItsValue) {
  for (DoorState v : {DoorState::kClosed, DoorState::kOpen})
    EXPECT_EQ(parseDoorState(toString(v)), v);
  for (PassageKind v : {PassageKind::kDoorway, PassageKind::kArchway, PassageKind::kUnknown}) {
    EXPECT_EQ(parsePassageKind(toString(v)), v);
  }
  for (RoomKind v : {RoomKind::kRoom, RoomKind::kCorridor})
    EXPECT_EQ(parseRoomKind(toString(v)), v);
  for (int r = 0; r <= static_cast<int>(Relation::kFloorHasRoom); ++r) {
    const auto v = static_cast<Relation>(r);
    EXPECT_EQ(parseRelation(toString(v)), v) << toString(v);
  }
  EXPECT_EQ(parseRelation("Joins"), std::nullopt);
  EXPECT_EQ(toString(Relation::kRoomBoundedBy), "room_bounded_by");
}

}  // namespace
}  // namespace lintel::io
