// scene_graph.json: references between nodes must resolve and ids must be unique; the .dot
// picture declares every node an edge names.
#include <fstream>
#include <regex>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_util.hpp"
#include "lintel/core/error.hpp"
#include "lintel/io/scene_graph_json.hpp"

namespace lintel::io {
namespace {
using nlohmann::json;
using test::expectErrorMentions;

// A wall w0 with a door d0, a passage q0 through it and a window n0 in it, two rooms joined by
// q0, a ground, a floor and a keyframe: one node of every layer.
SceneGraph graphOfEveryLayer() {
  SceneGraph g;
  g.keyframes.push_back({"k0", 1.0, Pose::Identity()});
  SgWall w;
  w.id = "w0";
  w.plane = Plane::fromPointNormal({0, 0, 0}, {0, 1, 0});
  w.segment = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(4, 0, 0)};
  w.length = 4;
  g.walls.push_back(w);
  g.grounds.push_back({"g0", Plane::fromPointNormal({0, 0, 0}, {0, 0, 1}), 0.0, 10.0, 3});
  SgDoor d;
  d.id = "d0";
  d.state = DoorState::kOpen;
  d.wall = "w0";
  d.plane = w.plane;
  g.doors.push_back(d);
  SgPassage q;
  q.id = "q0";
  q.kind = PassageKind::kDoorway;
  q.wall = "w0";
  q.door = "d0";
  g.passages.push_back(q);
  g.windows.push_back({"n0", {3, 0, 1.5}, 1.0, 1.0, "w0"});
  g.rooms.push_back({"r0", {{0, 0}, {4, 0}, {4, -3}}, {2.7, -1}, 6, RoomKind::kRoom, ""});
  g.rooms.push_back({"r1", {{0, 0}, {4, 0}, {4, 3}}, {2.7, 1}, 6, RoomKind::kRoom, ""});
  g.floors.push_back({"f0", 0.0});
  g.edges = {{"k0", "w0", Relation::kObserves},      {"d0", "w0", Relation::kDoorInWall},
             {"q0", "w0", Relation::kPassageInWall}, {"q0", "d0", Relation::kPassageDoor},
             {"n0", "w0", Relation::kWindowInWall},  {"q0", "r0", Relation::kJoins},
             {"q0", "r1", Relation::kJoins},         {"r0", "w0", Relation::kRoomBoundedBy},
             {"f0", "r0", Relation::kFloorHasRoom},  {"k0", "g0", Relation::kObserves}};
  return g;
}

TEST(SceneGraphJson, AGraphWhoseReferencesResolveReadsBack) {
  const json j = sceneGraphToJson(graphOfEveryLayer());
  EXPECT_EQ(sceneGraphToJson(sceneGraphFromJson(j, "sg.json")), j);
}

TEST(SceneGraphJson, DanglingReferencesAreNamedWithTheirPath) {
  const json good = sceneGraphToJson(graphOfEveryLayer());
  struct Case {
    const char* array;
    const char* key;
    const char* value;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"doors", "wall", "w9", "sg.json: doors[0].wall: no wall 'w9' in the graph"},
      {"passages", "wall", "w9", "sg.json: passages[0].wall: no wall 'w9' in the graph"},
      {"passages", "wall", "d0", "sg.json: passages[0].wall: no wall 'd0' in the graph"},
      {"passages", "door", "d7", "sg.json: passages[0].door: no door 'd7' in the graph"},
      {"windows", "wall", "w2", "sg.json: windows[0].wall: no wall 'w2' in the graph"},
      {"edges", "from", "q5", "sg.json: edges[0].from: no node 'q5' in the graph"},
      {"edges", "to", "r7", "sg.json: edges[0].to: no node 'r7' in the graph"},
  };
  for (const Case& c : cases) {
    json bad = good;
    bad[c.array][0][c.key] = c.value;
    if (std::string(c.key) == "door") bad[c.array][0]["evidence"]["door"] = true;
    expectErrorMentions<DataError>([&] { sceneGraphFromJson(bad, "sg.json"); }, {c.message});
  }
}

TEST(SceneGraphJson, ADoorsEvidenceIsWrittenAsWordsInOrderAndReadBack) {
  SceneGraph g = graphOfEveryLayer();
  g.doors[0].evidence = bit(DoorEvidence::kHandle) | bit(DoorEvidence::kDepth);
  const json j = sceneGraphToJson(g);
  EXPECT_EQ(j["doors"][0]["evidence"], json({"depth", "handle"}));
  EXPECT_EQ(sceneGraphFromJson(j, "sg.json").doors[0].evidence, g.doors[0].evidence);
  // Files written before doors had evidence read as none recorded.
  json old = j;
  old["doors"][0].erase("evidence");
  EXPECT_EQ(sceneGraphFromJson(old, "sg.json").doors[0].evidence, 0u);
}

TEST(SceneGraphJson, AnUnknownOrRepeatedEvidenceWordIsNamed) {
  json bad = sceneGraphToJson(graphOfEveryLayer());
  bad["doors"][0]["evidence"] = {"depth", "smell"};
  expectErrorMentions<Error>([&] { sceneGraphFromJson(bad, "sg.json"); },
                             {"sg.json", "doors[0].evidence[1]", "labels, depth, colour"});
  bad["doors"][0]["evidence"] = {"depth", "depth"};
  expectErrorMentions<Error>([&] { sceneGraphFromJson(bad, "sg.json"); },
                             {"doors[0].evidence[1]", "repeats \"depth\""});
}

TEST(SceneGraphJson, DuplicateIdsAreNamedWithBothPaths) {
  const json good = sceneGraphToJson(graphOfEveryLayer());
  json bad = good;
  bad["walls"].push_back(bad["walls"][0]);
  expectErrorMentions<DataError>([&] { sceneGraphFromJson(bad, "sg.json"); },
                                 {"sg.json: walls[1].id: duplicate id 'w0' (also walls[0])"});
  // Across layers too: edges could not tell the two apart.
  bad = good;
  bad["rooms"][1]["id"] = "q0";
  expectErrorMentions<DataError>([&] { sceneGraphFromJson(bad, "sg.json"); },
                                 {"sg.json: rooms[1].id: duplicate id 'q0' (also passages[0])"});
}

// Every node an edge of the picture names is declared (windows and floors were not).
TEST(SceneGraphDot, DeclaresEveryEdgeEnd) {
  test::TempDir dir;
  writeSceneGraphDot(dir / "sg.dot", graphOfEveryLayer());
  std::ifstream in(dir / "sg.dot");
  const std::regex node(R"(^  (\w+) \[)"), edge(R"(^  (\w+) -> (\w+) )");
  std::set<std::string> declared;
  std::vector<std::string> ends;
  std::smatch m;
  for (std::string line; std::getline(in, line);) {
    if (std::regex_search(line, m, edge)) {
      ends.push_back(m[1].str()), ends.push_back(m[2].str());
    } else if (std::regex_search(line, m, node) && m[1] != "node") {  // not `node [fontname=...]`
      declared.insert(m[1].str());
    }
  }
  EXPECT_EQ(declared, (std::set<std::string>{"w0", "g0", "d0", "q0", "n0", "r0", "r1", "f0"}));
  // Ten edges, two of them from the keyframe k0 (left out with the keyframes).
  EXPECT_EQ(ends.size(), 16u);
  for (const auto& id : ends) EXPECT_TRUE(declared.contains(id)) << id << " is not declared";
}

}  // namespace
}  // namespace lintel::io
