#include "lintel/io/scene_graph_json.hpp"

#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "lintel/io/atomic_write.hpp"
#include "lintel/io/json_fields.hpp"
#include "lintel/io/json_io.hpp"

namespace lintel::io {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
json plane(const Plane& p) { return {p.n.x(), p.n.y(), p.n.z(), p.d}; }
Plane readPlane(const JsonFields& f, const std::string& key) {
  const auto v = f.numbers(key, 4);
  return Plane::fromCoefficients(v[0], v[1], v[2], v[3]);
}
json word(std::string_view w) { return std::string(w); }
json nullable(const std::string& s) { return s.empty() ? json(nullptr) : json(s); }
json nullable(const std::optional<std::string>& s) { return s ? json(*s) : json(nullptr); }

// A door's evidence bits as the words of docs/scene_graph.md, in their fixed order.
json evidenceWords(unsigned bits) {
  json words = json::array();
  for (const DoorEvidence e : kDoorEvidences) {
    if (bits & bit(e)) words.push_back(std::string(toString(e)));
  }
  return words;
}

// Optional (files written before it have none): a list of distinct evidence words.
unsigned readDoorEvidence(const JsonFields& f) {
  unsigned bits = 0;
  const json& words = f.array("evidence");
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string key = "evidence[" + std::to_string(i) + "]";
    const std::optional<DoorEvidence> e =
        words[i].is_string() ? parseDoorEvidence(words[i].get<std::string>()) : std::nullopt;
    if (!e) f.fail(key, "must be labels, depth, colour, casing, handle or leaf");
    if (bits & bit(*e)) f.fail(key, "repeats \"" + std::string(toString(*e)) + "\"");
    bits |= bit(*e);
  }
  return bits;
}

// Every node of a graph by id, with its layer and JSON path: ids are unique across layers
// because edges name their ends by id alone.
class NodeIndex {
 public:
  explicit NodeIndex(fs::path file) : file_(std::move(file)) {}

  template <typename Node>
  void addAll(const char* layer, const std::vector<Node>& nodes) {
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const std::string path = std::string(layer) + "[" + std::to_string(i) + "]";
      const auto [it, added] = nodes_.emplace(nodes[i].id, Entry{layer, path});
      if (!added) {
        fail(path + ".id", "duplicate id '" + nodes[i].id + "' (also " + it->second.path + ")");
      }
    }
  }

  /// Throws unless `id` names a node of `layer` (any layer when null).
  void requireNode(const std::string& path, const std::string& id, const char* layer,
                   const char* what) const {
    const auto it = nodes_.find(id);
    if (it == nodes_.end() || (layer && it->second.layer != layer)) {
      fail(path, std::string("no ") + what + " '" + id + "' in the graph");
    }
  }

 private:
  struct Entry {
    std::string layer, path;
  };
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw DataError(where(file_) + ": " + path + ": " + what);
  }
  fs::path file_;
  std::map<std::string, Entry> nodes_;
};

// References between nodes must resolve: a door's, passage's or window's wall, a passage's
// door, both ends of every edge. A dangling one would send routes and eval into walls that do
// not exist.
void checkReferences(const SceneGraph& g, const fs::path& file) {
  NodeIndex index(file);
  index.addAll("keyframes", g.keyframes);
  index.addAll("walls", g.walls);
  index.addAll("grounds", g.grounds);
  index.addAll("doors", g.doors);
  index.addAll("passages", g.passages);
  index.addAll("windows", g.windows);
  index.addAll("rooms", g.rooms);
  index.addAll("floors", g.floors);
  auto at = [](const char* layer, std::size_t i, const char* key) {
    return std::string(layer) + "[" + std::to_string(i) + "]." + key;
  };
  for (std::size_t i = 0; i < g.doors.size(); ++i) {
    if (!g.doors[i].wall.empty()) {
      index.requireNode(at("doors", i, "wall"), g.doors[i].wall, "walls", "wall");
    }
  }
  for (std::size_t i = 0; i < g.passages.size(); ++i) {
    const SgPassage& p = g.passages[i];
    index.requireNode(at("passages", i, "wall"), p.wall, "walls", "wall");
    if (p.door) index.requireNode(at("passages", i, "door"), *p.door, "doors", "door");
  }
  for (std::size_t i = 0; i < g.windows.size(); ++i) {
    index.requireNode(at("windows", i, "wall"), g.windows[i].wall, "walls", "wall");
  }
  for (std::size_t i = 0; i < g.edges.size(); ++i) {
    index.requireNode(at("edges", i, "from"), g.edges[i].from, nullptr, "node");
    index.requireNode(at("edges", i, "to"), g.edges[i].to, nullptr, "node");
  }
}

}  // namespace

json sceneGraphToJson(const SceneGraph& g) {
  json j = {{"format", kSceneGraphFormat}, {"version", kSceneGraphVersion}};
  if (g.gravity_up) j["up"] = vec3(*g.gravity_up);
  j["keyframes"] = json::array();
  for (const auto& k : g.keyframes) {
    const Eigen::Quaterniond q(k.T_world_cam.linear());
    j["keyframes"].push_back({{"id", k.id},
                              {"timestamp", k.timestamp},
                              {"position", vec3(k.T_world_cam.translation())},
                              {"orientation", {q.x(), q.y(), q.z(), q.w()}}});
  }
  j["walls"] = json::array();
  for (const auto& w : g.walls) {
    j["walls"].push_back({{"id", w.id},
                          {"plane", plane(w.plane)},
                          {"segment", {vec3(w.segment[0]), vec3(w.segment[1])}},
                          {"bottom", w.bottom},
                          {"top", w.top},
                          {"length", w.length},
                          {"thickness", w.thickness},
                          {"support_cells", w.support_cells},
                          {"keyframes", w.keyframes}});
  }
  j["grounds"] = json::array();
  for (const auto& gr : g.grounds) {
    j["grounds"].push_back({{"id", gr.id},
                            {"plane", plane(gr.plane)},
                            {"height", gr.height},
                            {"area", gr.area},
                            {"keyframes", gr.keyframes}});
  }
  j["doors"] = json::array();
  for (const auto& d : g.doors) {
    j["doors"].push_back({{"id", d.id},
                          {"centroid", vec3(d.centroid)},
                          {"width", d.width},
                          {"height", d.height},
                          {"state", word(toString(d.state))},
                          {"wall", nullable(d.wall)},
                          {"plane", plane(d.plane)},
                          {"closed_votes", d.closed_votes},
                          {"open_votes", d.open_votes},
                          {"keyframes", d.keyframes},
                          {"evidence", evidenceWords(d.evidence)}});
  }
  j["passages"] = json::array();
  for (const auto& p : g.passages) {
    j["passages"].push_back(
        {{"id", p.id},
         {"centroid", vec3(p.centroid)},
         {"width", p.width},
         {"height", p.height},
         {"kind", word(toString(p.kind))},
         {"traversable", p.traversable},
         {"wall", p.wall},
         {"door", nullable(p.door)},
         {"confidence", p.confidence},
         {"evidence",
          {{"traversals", p.traversals}, {"opening", p.opening}, {"door", p.door.has_value()}}}});
    if (p.bim_id) j["passages"].back()["bim_id"] = *p.bim_id;
  }
  j["windows"] = json::array();
  for (const auto& w : g.windows) {
    j["windows"].push_back({{"id", w.id},
                            {"centroid", vec3(w.centroid)},
                            {"width", w.width},
                            {"height", w.height},
                            {"wall", w.wall}});
  }
  j["rooms"] = json::array();
  for (const auto& r : g.rooms) {
    json poly = json::array();
    for (const auto& p : r.polygon) poly.push_back({p.x(), p.y()});
    j["rooms"].push_back({{"id", r.id},
                          {"polygon", poly},
                          {"centroid", {r.centroid.x(), r.centroid.y()}},
                          {"area", r.area},
                          {"kind", word(toString(r.kind))},
                          {"name", nullable(r.name)}});
  }
  j["floors"] = json::array();
  for (const auto& f : g.floors) j["floors"].push_back({{"id", f.id}, {"height", f.height}});
  j["edges"] = json::array();
  for (const auto& e : g.edges)
    j["edges"].push_back(
        {{"from", e.from}, {"to", e.to}, {"relation", word(toString(e.relation))}});
  return j;
}

SceneGraph sceneGraphFromJson(const json& j, const fs::path& file) {
  JsonFields top(j, "", file);
  if (top.text("format") != kSceneGraphFormat) top.fail("format", "must be \"lintel-scene-graph\"");
  const int version = top.integer("version", 0);
  if (version != 1 && version != kSceneGraphVersion) top.fail("version", "must be 1 or 2");
  SceneGraph g;
  if (top.has("up")) g.gravity_up = top.vector3("up");
  forEachObject(top, "keyframes", file, [&](const JsonFields& f) {
    SgKeyframe k;
    k.id = f.text("id");
    k.timestamp = f.number("timestamp");
    const auto q = f.numbers("orientation", 4);
    k.T_world_cam = poseFromTranslationQuaternion(f.vector3("position"),
                                                  Eigen::Quaterniond(q[3], q[0], q[1], q[2]));
    g.keyframes.push_back(k);
  });
  forEachObject(top, "walls", file, [&](const JsonFields& f) {
    SgWall w;
    w.id = f.text("id");
    w.plane = readPlane(f, "plane");
    const json& seg = f.array("segment", true);
    if (seg.size() != 2) f.fail("segment", "must hold two points");
    for (std::size_t k = 0; k < 2; ++k) {
      const json& p = seg[k];
      if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
          !p[2].is_number()) {
        f.fail("segment", "must hold two [x, y, z] points");
      }
      w.segment[k] = {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
    }
    w.bottom = f.number("bottom");
    w.top = f.number("top");
    w.length = f.number("length");
    if (version >= 2) {  // version 1 has no thickness: unknown, as for a wall seen from one side
      w.thickness = f.number("thickness");
      if (w.thickness < 0) f.fail("thickness", "must be >= 0");
    }
    w.support_cells = f.integer("support_cells", 0);
    w.keyframes = f.integer("keyframes", 0);
    g.walls.push_back(w);
  });
  forEachObject(top, "grounds", file, [&](const JsonFields& f) {
    g.grounds.push_back({f.text("id"), readPlane(f, "plane"), f.number("height"), f.number("area"),
                         f.integer("keyframes", 0)});
  });
  forEachObject(top, "doors", file, [&](const JsonFields& f) {
    SgDoor d;
    d.id = f.text("id");
    d.centroid = f.vector3("centroid");
    d.width = f.number("width");
    d.height = f.number("height");
    d.state = vocabularyWord<DoorState>(f, "state", parseDoorState, "\"open\" or \"closed\"");
    d.wall = f.optionalText("wall").value_or("");
    d.plane = readPlane(f, "plane");
    d.closed_votes = f.integer("closed_votes", 0);
    d.open_votes = f.integer("open_votes", 0);
    d.keyframes = f.integer("keyframes", 0);
    d.evidence = readDoorEvidence(f);
    g.doors.push_back(d);
  });
  forEachObject(top, "passages", file, [&](const JsonFields& f) {
    SgPassage p;
    p.id = f.text("id");
    p.centroid = f.vector3("centroid");
    p.width = f.number("width");
    p.height = f.number("height");
    p.kind =
        vocabularyWord<PassageKind>(f, "kind", parsePassageKind, "doorway, archway or unknown");
    p.traversable = f.boolean("traversable", false);
    p.wall = f.text("wall");
    p.door = f.optionalText("door");
    p.confidence = f.number("confidence", 0.0);
    if (f.has("bim_id")) p.bim_id = f.optionalText("bim_id");
    if (f.has("evidence")) {
      // "door" repeats whether `door` is set, for readers of the evidence alone; it must agree.
      const JsonFields ev(f.object("evidence"), f.pathOf("evidence"), file);
      p.traversals = ev.integer("traversals", 0);
      if (p.traversals < 0) ev.fail("traversals", "must be >= 0");
      p.opening = ev.boolean("opening", false);
      if (ev.has("door") && ev.boolean("door", false) != p.door.has_value()) {
        ev.fail("door", p.door ? "must be true: the passage has a door"
                               : "must be false: the passage has no door");
      }
      ev.rejectUnknownKeys();
    }
    g.passages.push_back(p);
  });
  forEachObject(top, "windows", file, [&](const JsonFields& f) {
    g.windows.push_back({f.text("id"), f.vector3("centroid"), f.number("width"), f.number("height"),
                         f.text("wall")});
  });
  forEachObject(top, "rooms", file, [&](const JsonFields& f) {
    SgRoom r;
    r.id = f.text("id");
    r.polygon = f.points2d("polygon");
    const auto c = f.numbers("centroid", 2);
    r.centroid = {c[0], c[1]};
    r.area = f.number("area");
    r.kind = vocabularyWord<RoomKind>(f, "kind", parseRoomKind, "room or corridor");
    if (f.has("name")) r.name = f.optionalText("name").value_or("");
    g.rooms.push_back(r);
  });
  forEachObject(top, "floors", file, [&](const JsonFields& f) {
    g.floors.push_back({f.text("id"), f.number("height")});
  });
  forEachObject(top, "edges", file, [&](const JsonFields& f) {
    g.edges.push_back({f.text("from"), f.text("to"),
                       vocabularyWord<Relation>(
                           f, "relation", parseRelation,
                           "observes, door_in_wall, passage_in_wall, passage_door, window_in_wall, "
                           "joins, room_bounded_by or floor_has_room")});
  });
  top.rejectUnknownKeys();
  checkReferences(g, file);
  return g;
}

SceneGraph readSceneGraph(const fs::path& file) { return sceneGraphFromJson(readJson(file), file); }

void writeSceneGraph(const fs::path& file, const SceneGraph& graph) {
  writeJson(file, sceneGraphToJson(graph));
}

void writeSceneGraphDot(const fs::path& file, const SceneGraph& g) {
  std::ostringstream out;
  out << "// Lintel scene graph; render with: dot -Tsvg scene_graph.dot > scene_graph.svg\n"
      << "digraph lintel {\n  rankdir=BT;\n  node [fontname=\"Helvetica\"];\n";
  for (const auto& w : g.walls)
    out << "  " << w.id << " [shape=box, label=\"" << w.id << "\\nwall "
        << static_cast<int>(w.length * 100) / 100.0 << " m\"];\n";
  for (const auto& gr : g.grounds)
    out << "  " << gr.id << " [shape=box, style=filled, fillcolor=\"#e0e0e0\", label=\"" << gr.id
        << "\\nground\"];\n";
  for (const auto& d : g.doors)
    out << "  " << d.id << " [shape=box, style=filled, fillcolor=\""
        << (d.state == DoorState::kClosed ? "#f4a582" : "#92c5de") << "\", label=\"" << d.id
        << "\\ndoor " << toString(d.state) << "\"];\n";
  for (const auto& p : g.passages)
    out << "  " << p.id << " [shape=ellipse, label=\"" << p.id << "\\n"
        << toString(p.kind) << "\"];\n";
  for (const auto& r : g.rooms)
    out << "  " << r.id << " [shape=ellipse, style=filled, fillcolor=\"#d9f0a3\", label=\"" << r.id
        << "\\n"
        << toString(r.kind) << "\"];\n";
  for (const auto& w : g.windows) {
    out << "  " << w.id << " [shape=box, style=dashed, label=\"" << w.id << "\\nwindow\"];\n";
  }
  for (const auto& f : g.floors) {
    out << "  " << f.id << " [shape=house, label=\"" << f.id << "\\nfloor\"];\n";
  }
  // Keyframes are left out (their `observes` edges would drown the picture), and so is any
  // edge that names one, so that every edge's ends are declared above.
  std::set<std::string> keyframes;
  for (const auto& k : g.keyframes) keyframes.insert(k.id);
  for (const auto& e : g.edges) {
    const bool names_keyframe = keyframes.contains(e.from) || keyframes.contains(e.to);
    if (e.relation == Relation::kObserves || names_keyframe) continue;
    out << "  " << e.from << " -> " << e.to << " [label=\"" << toString(e.relation) << "\"];\n";
  }
  out << "}\n";
  writeTextAtomically(file, out.str());
}

}  // namespace lintel::io
