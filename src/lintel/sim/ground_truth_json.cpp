#include "lintel/sim/ground_truth_json.hpp"

#include <nlohmann/json.hpp>

#include "lintel/io/json_fields.hpp"
#include "lintel/io/json_io.hpp"

namespace lintel::sim {
namespace fs = std::filesystem;
using io::forEachObject;
using io::JsonFields;
using nlohmann::json;

namespace {

json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
template <std::size_t N>
json arr(const std::array<double, N>& a) {
  return json(std::vector<double>(a.begin(), a.end()));
}
json optional(const std::optional<std::string>& s) { return s ? json(*s) : json(nullptr); }

template <std::size_t N>
std::array<double, N> readArr(const JsonFields& f, const std::string& key) {
  const auto v = f.numbers(key, N);
  std::array<double, N> a{};
  std::copy(v.begin(), v.end(), a.begin());
  return a;
}
// Iterates array `key` of `top`, calling read(fields, element_json) per element.

}  // namespace

json groundTruthToJson(const GroundTruth& gt) {
  json j = {{"format", kGroundTruthFormat},
            {"version", kGroundTruthVersion},
            {"sequence", gt.sequence},
            {"frames", gt.frames}};
  j["walls"] = json::array();
  for (const auto& w : gt.walls) {
    j["walls"].push_back({{"id", w.id},
                          {"instance", w.instance},
                          {"segment", arr(w.segment)},
                          {"plane", arr(w.plane)},
                          {"height", w.height},
                          {"thickness", w.thickness},
                          {"observed_frames", w.observed_frames}});
  }
  j["doors"] = json::array();
  for (const auto& d : gt.doors) {
    j["doors"].push_back({{"id", d.id},
                          {"instance", d.instance},
                          {"wall", d.wall},
                          {"centroid", vec(d.centroid)},
                          {"opening_centroid", vec(d.opening_centroid)},
                          {"width", d.width},
                          {"height", d.height},
                          {"state", std::string(toString(d.state))},
                          {"angle_deg", d.angle_deg},
                          {"leaf_plane", arr(d.leaf_plane)},
                          {"observed_frames", d.observed_frames}});
  }
  j["passages"] = json::array();
  for (const auto& p : gt.passages) {
    j["passages"].push_back({{"id", p.id},
                             {"kind", p.kind},
                             {"centroid", vec(p.centroid)},
                             {"width", p.width},
                             {"height", p.height},
                             {"wall", p.wall},
                             {"door", optional(p.door)},
                             {"traversable", p.traversable},
                             {"rooms", {optional(p.rooms[0]), optional(p.rooms[1])}},
                             {"crossed", p.crossed},
                             {"visible_frames", p.visible_frames}});
  }
  j["windows"] = json::array();
  for (const auto& w : gt.windows) {
    j["windows"].push_back({{"id", w.id},
                            {"instance", w.instance},
                            {"wall", w.wall},
                            {"centroid", vec(w.centroid)},
                            {"width", w.width},
                            {"height", w.height},
                            {"sill", w.sill},
                            {"visible_frames", w.visible_frames}});
  }
  j["objects"] = json::array();
  for (const auto& o : gt.objects) {
    j["objects"].push_back({{"id", o.id},
                            {"instance", o.instance},
                            {"class", o.cls},
                            {"decal", o.decal},
                            {"wall", optional(o.wall)},
                            {"centroid", vec(o.centroid)},
                            {"size", vec(o.size)},
                            {"observed_frames", o.observed_frames}});
  }
  j["rooms"] = json::array();
  for (const auto& r : gt.rooms) {
    json poly = json::array();
    for (const auto& p : r.polygon) poly.push_back({p.x(), p.y()});
    j["rooms"].push_back({{"id", r.id},
                          {"name", r.name},
                          {"kind", std::string(toString(r.kind))},
                          {"polygon", poly},
                          {"area", r.area},
                          {"observed_frames", r.observed_frames}});
  }
  j["connectivity"] = json::array();
  for (const auto& e : gt.connectivity) {
    j["connectivity"].push_back(
        {{"passage", e.passage}, {"from", e.from}, {"to", e.to}, {"traversable", e.traversable}});
  }
  return j;
}

GroundTruth groundTruthFromJson(const json& j, const fs::path& file) {
  JsonFields top(j, "", file);
  if (top.text("format") != kGroundTruthFormat)
    top.fail("format", "must be \"lintel-ground-truth\"");
  if (top.integer("version", 0) != kGroundTruthVersion) top.fail("version", "must be 1");
  GroundTruth gt;
  gt.sequence = top.text("sequence", "");
  gt.frames = top.integer("frames", 0);
  forEachObject(top, "walls", file, [&](const JsonFields& f) {
    gt.walls.push_back({f.text("id"), f.integer("instance", 0), readArr<4>(f, "segment"),
                        readArr<4>(f, "plane"), f.number("height"), f.number("thickness"),
                        f.integer("observed_frames", 0)});
  });
  forEachObject(top, "doors", file, [&](const JsonFields& f) {
    GtDoor d;
    d.id = f.text("id");
    d.instance = f.integer("instance", 0);
    d.wall = f.text("wall");
    d.centroid = f.vector3("centroid");
    d.opening_centroid = f.vector3("opening_centroid");
    d.width = f.number("width");
    d.height = f.number("height");
    d.state = io::vocabularyWord<DoorState>(f, "state", parseDoorState, "\"open\" or \"closed\"");
    d.angle_deg = f.number("angle_deg");
    d.leaf_plane = readArr<4>(f, "leaf_plane");
    d.observed_frames = f.integer("observed_frames", 0);
    gt.doors.push_back(d);
  });
  forEachObject(top, "passages", file, [&](const JsonFields& f) {
    GtPassage p;
    p.id = f.text("id");
    p.kind = f.text("kind");
    p.centroid = f.vector3("centroid");
    p.width = f.number("width");
    p.height = f.number("height");
    p.wall = f.text("wall");
    p.door = f.optionalText("door");
    p.traversable = f.boolean("traversable", false);
    const json& rooms = f.array("rooms", true);
    if (rooms.size() != 2) f.fail("rooms", "must hold two room ids (or null)");
    for (int k = 0; k < 2; ++k) {
      if (!rooms[k].is_null()) p.rooms[k] = rooms[k].get<std::string>();
    }
    p.crossed = f.boolean("crossed", false);
    p.visible_frames = f.integer("visible_frames", 0);
    gt.passages.push_back(p);
  });
  forEachObject(top, "windows", file, [&](const JsonFields& f) {
    gt.windows.push_back({f.text("id"), f.integer("instance", 0), f.text("wall"),
                          f.vector3("centroid"), f.number("width"), f.number("height"),
                          f.number("sill"), f.integer("visible_frames", 0)});
  });
  forEachObject(top, "objects", file, [&](const JsonFields& f) {
    GtObject o;
    o.id = f.text("id");
    o.instance = f.integer("instance", 0);
    o.cls = f.text("class");
    o.decal = f.boolean("decal", false);
    o.wall = f.optionalText("wall");
    o.centroid = f.vector3("centroid");
    o.size = f.vector3("size");
    o.observed_frames = f.integer("observed_frames", 0);
    gt.objects.push_back(o);
  });
  forEachObject(top, "rooms", file, [&](const JsonFields& f) {
    GtRoom r;
    r.id = f.text("id");
    r.name = f.text("name");
    r.kind = io::vocabularyWord<RoomKind>(f, "kind", parseRoomKind, "room or corridor");
    r.polygon = f.points2d("polygon");
    r.area = f.number("area");
    r.observed_frames = f.integer("observed_frames", 0);
    gt.rooms.push_back(r);
  });
  forEachObject(top, "connectivity", file, [&](const JsonFields& f) {
    gt.connectivity.push_back(
        {f.text("passage"), f.text("from"), f.text("to"), f.boolean("traversable", false)});
  });
  top.rejectUnknownKeys();
  return gt;
}

GroundTruth readGroundTruth(const fs::path& file) {
  return groundTruthFromJson(io::readJson(file), file);
}

void writeGroundTruth(const fs::path& file, const GroundTruth& gt) {
  io::writeJson(file, groundTruthToJson(gt));
}

}  // namespace lintel::sim
