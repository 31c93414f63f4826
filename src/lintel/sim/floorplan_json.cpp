#include "lintel/sim/floorplan_json.hpp"

#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "lintel/io/json_fields.hpp"
#include "lintel/io/json_io.hpp"

namespace lintel::sim {
namespace fs = std::filesystem;
using io::forEachObject;
using io::JsonFields;
using nlohmann::json;

namespace {

constexpr const char* kFormat = "lintel-floorplan";
constexpr int kVersion = 1;

// Ranges of every number in a plan (docs/floorplan.md): a building, not a continent. Beyond
// them the simulator's ray caster fails (a vertex at -1e308 aborted inside Embree).
struct Range {
  double lo, hi;
  bool lo_open;  // lo itself is out of range
};
constexpr double kMaxCoordinate = 1e4;                                // m
constexpr Range kCoordinate{-kMaxCoordinate, kMaxCoordinate, false};  // x, y, elevation, offsets
constexpr Range kSize{0.0, 100.0, true};       // m: thicknesses, heights, widths, object sizes
constexpr Range kHeight{0.0, 100.0, false};    // m above the floor: sills, spring heights, bottoms
constexpr Range kAngle{-360.0, 360.0, false};  // degrees: yaw, leaf angle
constexpr Range kColor{0.0, 255.0, false};     // paint RGB
constexpr Range kTrim{0.0, 0.3, true};         // m: casing width and how far it stands proud

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

double checkRange(const JsonFields& f, const std::string& key, double v, Range r) {
  if ((r.lo_open ? v <= r.lo : v < r.lo) || v > r.hi) {
    f.fail(key, "must be " + std::string(r.lo_open ? "> " : ">= ") + number(r.lo) +
                    " and <= " + number(r.hi) + ", got " + number(v));
  }
  return v;
}
double ranged(const JsonFields& f, const std::string& key, Range r) {
  return checkRange(f, key, f.number(key), r);
}
double ranged(const JsonFields& f, const std::string& key, double fallback, Range r) {
  return checkRange(f, key, f.number(key, fallback), r);
}

// [x, y] points, each coordinate within range; a bad one is named ("rooms[2].polygon[1]").
std::vector<Eigen::Vector2d> points(const JsonFields& f, const std::string& key) {
  std::vector<Eigen::Vector2d> out = f.points2d(key);
  for (std::size_t k = 0; k < out.size(); ++k) {
    const Eigen::Vector2d& p = out[k];
    if (!p.allFinite() || p.cwiseAbs().maxCoeff() > kMaxCoordinate) {
      f.fail(key + "[" + std::to_string(k) + "]", "coordinates must be within +/- " +
                                                      number(kMaxCoordinate) + " m, got [" +
                                                      number(p.x()) + ", " + number(p.y()) + "]");
    }
  }
  return out;
}

std::string item(const char* array, std::size_t i) {
  return std::string(array) + "[" + std::to_string(i) + "]";
}

// Resolves "id" references to indices, naming the JSON path of a dangling one.
struct IdIndex {
  std::map<std::string, std::size_t> index;
  void add(const JsonFields& f, const std::string& id, std::size_t i) {
    if (!index.emplace(id, i).second) f.fail("id", "duplicate id '" + id + "'");
  }
  std::size_t find(const JsonFields& f, const std::string& key, const std::string& id) const {
    auto it = index.find(id);
    if (it == index.end()) f.fail(key, "no element with id '" + id + "'");
    return it->second;
  }
};

int sideFrom(const JsonFields& f, const std::string& key, const std::string& fallback) {
  const std::string s = f.text(key, fallback);
  if (s == "left") return +1;
  if (s == "right") return -1;
  f.fail(key, "must be \"left\" or \"right\" (of the wall's start -> end direction)");
}

OpeningKind kindFrom(const JsonFields& f) {
  const std::string k = f.text("kind");
  for (auto kind :
       {OpeningKind::kDoor, OpeningKind::kDoorway, OpeningKind::kArchway, OpeningKind::kWindow}) {
    if (openingKindName(kind) == k) return kind;
  }
  f.fail("kind", "unknown opening kind '" + k + "' (door, doorway, archway, window)");
}

// "finish" (default `fallback`) and, for paint only, "color" [r, g, b] in 0-255.
Finish finishFrom(const JsonFields& f, FinishKind fallback) {
  Finish finish;
  const std::string name = f.text("finish", std::string(finishKindName(fallback)));
  bool known = false;
  for (auto k : {FinishKind::kWood, FinishKind::kDarkWood, FinishKind::kLightWood,
                 FinishKind::kPaint, FinishKind::kWallPaint}) {
    if (finishKindName(k) == name) finish.kind = k, known = true;
  }
  if (!known) {
    f.fail("finish",
           "unknown finish '" + name + "' (wood, dark-wood, light-wood, paint, wall-paint)");
  }
  if (!f.has("color")) return finish;
  if (finish.kind != FinishKind::kPaint) f.fail("color", "only a \"paint\" finish has a colour");
  const auto c = f.numbers("color", 3);
  for (int k = 0; k < 3; ++k) {
    finish.color[k] = checkRange(f, "color[" + std::to_string(k) + "]", c[k], kColor);
  }
  return finish;
}

json finishToJson(const Finish& finish, json j) {
  j["finish"] = finishKindName(finish.kind);
  if (finish.kind == FinishKind::kPaint) {
    j["color"] = {finish.color.x(), finish.color.y(), finish.color.z()};
  }
  return j;
}

Casing casingFrom(const json& j, const std::string& path, const fs::path& file) {
  JsonFields f(j, path, file);
  Casing casing;
  casing.width = ranged(f, "width", kTrim);
  casing.proud = ranged(f, "proud", casing.proud, kTrim);
  casing.finish = finishFrom(f, FinishKind::kPaint);
  f.rejectUnknownKeys();
  return casing;
}

DoorLeaf leafFrom(const json& j, const std::string& path, const fs::path& file) {
  JsonFields f(j, path, file);
  DoorLeaf leaf;
  const std::string state = f.text("state");
  if (state != "open" && state != "closed") f.fail("state", "must be \"open\" or \"closed\"");
  leaf.state = state == "open" ? DoorState::kOpen : DoorState::kClosed;
  leaf.angle_deg = ranged(f, "angle_deg", leaf.state == DoorState::kOpen ? 90.0 : 0.0, kAngle);
  const std::string hinge = f.text("hinge", "start");
  if (hinge != "start" && hinge != "end") f.fail("hinge", "must be \"start\" or \"end\"");
  leaf.hinge_at_end = hinge == "end";
  leaf.swing_side = sideFrom(f, "swing", "left");
  leaf.finish = finishFrom(f, FinishKind::kWood);
  leaf.handle_height = ranged(f, "handle_height", 0.0, kHeight);
  f.rejectUnknownKeys();
  return leaf;
}

std::vector<Eigen::Vector2d> ringFrom(const JsonFields& f) {
  std::vector<Eigen::Vector2d> ring = points(f, "polygon");
  if (ring.size() < 4 || !ring.front().isApprox(ring.back(), 1e-9)) {
    f.fail("polygon", "not closed: the last point must repeat the first (at least 3 corners)");
  }
  ring.pop_back();
  return ring;
}

}  // namespace

FloorPlan floorPlanFromJson(const json& j, const fs::path& file) {
  JsonFields top(j, "", file);
  if (top.text("format") != kFormat) top.fail("format", std::string("must be \"") + kFormat + "\"");
  if (top.integer("version", 0) != kVersion) top.fail("version", "must be 1");
  FloorPlan plan;
  plan.name = top.text("name", "");

  IdIndex storeys, walls;
  const json& js = top.array("storeys");
  if (!js.empty()) plan.storeys.clear();
  for (std::size_t i = 0; i < js.size(); ++i) {
    JsonFields f(js[i], item("storeys", i), file);
    Storey s;
    s.id = f.text("id");
    s.elevation = ranged(f, "elevation", 0.0, kCoordinate);
    s.ceiling_height = ranged(f, "ceiling_height", 2.7, kSize);
    storeys.add(f, s.id, plan.storeys.size());
    plan.storeys.push_back(s);
    f.rejectUnknownKeys();
  }
  if (storeys.index.empty()) storeys.index[plan.storeys[0].id] = 0;
  auto storeyOf = [&](const JsonFields& f) {
    return f.has("storey") ? storeys.find(f, "storey", f.text("storey")) : std::size_t{0};
  };

  const json& jw = top.array("walls", true);
  for (std::size_t i = 0; i < jw.size(); ++i) {
    JsonFields f(jw[i], item("walls", i), file);
    Wall w;
    w.id = f.text("id");
    w.start = {ranged(f, "x0", kCoordinate), ranged(f, "y0", kCoordinate)};
    w.end = {ranged(f, "x1", kCoordinate), ranged(f, "y1", kCoordinate)};
    w.thickness = ranged(f, "thickness", 0.12, kSize);
    w.storey = storeyOf(f);
    w.height = ranged(f, "height", plan.storeys[w.storey].ceiling_height, kSize);
    walls.add(f, w.id, plan.walls.size());
    plan.walls.push_back(w);
    f.rejectUnknownKeys();
  }

  const json& jo = top.array("openings");
  for (std::size_t i = 0; i < jo.size(); ++i) {
    JsonFields f(jo[i], item("openings", i), file);
    Opening o;
    o.id = f.text("id");
    o.wall = walls.find(f, "wall", f.text("wall"));
    o.kind = kindFrom(f);
    o.offset = ranged(f, "offset", kCoordinate);
    o.width = ranged(f, "width", kSize);
    o.height = ranged(f, "height", kSize);
    if (o.kind == OpeningKind::kWindow) o.sill = ranged(f, "sill", kHeight);
    if (o.kind == OpeningKind::kArchway) o.spring_height = ranged(f, "spring_height", 0.0, kHeight);
    if (o.kind == OpeningKind::kDoor) o.leaf = leafFrom(f.object("leaf"), f.pathOf("leaf"), file);
    if (f.has("casing")) o.casing = casingFrom(f.object("casing"), f.pathOf("casing"), file);
    plan.openings.push_back(o);
    f.rejectUnknownKeys();
  }

  const json& jr = top.array("rooms");
  for (std::size_t i = 0; i < jr.size(); ++i) {
    JsonFields f(jr[i], item("rooms", i), file);
    Room r;
    r.id = f.text("id");
    r.name = f.text("name", r.id);
    r.storey = storeyOf(f);
    r.polygon = ringFrom(f);
    plan.rooms.push_back(r);
    f.rejectUnknownKeys();
  }

  const json& jb = top.array("objects");
  for (std::size_t i = 0; i < jb.size(); ++i) {
    JsonFields f(jb[i], item("objects", i), file);
    Object b;
    b.id = f.text("id");
    const std::string cls = f.text("class");
    bool known = false;
    for (auto c : {ObjectClass::kCabinet, ObjectClass::kShelf, ObjectClass::kTable,
                   ObjectClass::kWardrobe, ObjectClass::kTallCabinet}) {
      if (objectClassName(c) == cls) b.cls = c, known = true;
    }
    if (!known) {
      f.fail("class",
             "unknown object class '" + cls + "' (cabinet, shelf, table, wardrobe, tall-cabinet)");
    }
    const auto c = f.numbers("center", 2);
    b.center = {checkRange(f, "center[0]", c[0], kCoordinate),
                checkRange(f, "center[1]", c[1], kCoordinate)};
    const auto s = f.numbers("size", 3);
    b.size = {checkRange(f, "size[0]", s[0], kSize), checkRange(f, "size[1]", s[1], kSize),
              checkRange(f, "size[2]", s[2], kSize)};
    b.yaw_deg = ranged(f, "yaw_deg", 0.0, kAngle);
    b.storey = storeyOf(f);
    plan.objects.push_back(b);
    f.rejectUnknownKeys();
  }

  const json& jd = top.array("decals");
  for (std::size_t i = 0; i < jd.size(); ++i) {
    JsonFields f(jd[i], item("decals", i), file);
    Decal d;
    d.id = f.text("id");
    d.kind = f.text("kind", "poster");
    d.wall = walls.find(f, "wall", f.text("wall"));
    d.side = sideFrom(f, "side", "left");
    d.offset = ranged(f, "offset", kCoordinate);
    d.bottom = ranged(f, "bottom", kHeight);
    d.width = ranged(f, "width", kSize);
    d.height = ranged(f, "height", kSize);
    plan.decals.push_back(d);
    f.rejectUnknownKeys();
  }

  const json& jn = top.array("niches");
  for (std::size_t i = 0; i < jn.size(); ++i) {
    JsonFields f(jn[i], item("niches", i), file);
    Niche n;
    n.id = f.text("id");
    n.wall = walls.find(f, "wall", f.text("wall"));
    n.side = sideFrom(f, "side", "left");
    n.offset = ranged(f, "offset", kCoordinate);
    n.bottom = ranged(f, "bottom", 0.0, kHeight);
    n.width = ranged(f, "width", kSize);
    n.height = ranged(f, "height", kSize);
    n.depth = ranged(f, "depth", kSize);
    plan.niches.push_back(n);
    f.rejectUnknownKeys();
  }
  top.rejectUnknownKeys();
  try {
    validateFloorPlan(plan);
  } catch (const DataError& e) {
    throw DataError(where(file) + ": " + e.what());
  }
  return plan;
}

FloorPlan readFloorPlan(const fs::path& file) {
  return floorPlanFromJson(io::readJson(file), file);
}

json floorPlanToJson(const FloorPlan& plan) {
  auto side = [](int s) { return s > 0 ? "left" : "right"; };
  json j = {{"format", kFormat}, {"version", kVersion}, {"name", plan.name}};
  j["storeys"] = json::array();
  for (const auto& s : plan.storeys) {
    j["storeys"].push_back(
        {{"id", s.id}, {"elevation", s.elevation}, {"ceiling_height", s.ceiling_height}});
  }
  j["walls"] = json::array();
  for (const auto& w : plan.walls) {
    j["walls"].push_back({{"id", w.id},
                          {"storey", plan.storeys[w.storey].id},
                          {"x0", w.start.x()},
                          {"y0", w.start.y()},
                          {"x1", w.end.x()},
                          {"y1", w.end.y()},
                          {"thickness", w.thickness},
                          {"height", w.height}});
  }
  j["openings"] = json::array();
  for (const auto& o : plan.openings) {
    json jo = {{"id", o.id},
               {"wall", plan.walls[o.wall].id},
               {"kind", openingKindName(o.kind)},
               {"offset", o.offset},
               {"width", o.width},
               {"height", o.height}};
    if (o.kind == OpeningKind::kWindow) jo["sill"] = o.sill;
    if (o.kind == OpeningKind::kArchway) jo["spring_height"] = o.springHeight();
    if (o.kind == OpeningKind::kDoor) {
      jo["leaf"] = finishToJson(o.leaf.finish,
                                {{"state", o.leaf.state == DoorState::kOpen ? "open" : "closed"},
                                 {"angle_deg", o.leaf.angle_deg},
                                 {"hinge", o.leaf.hinge_at_end ? "end" : "start"},
                                 {"swing", side(o.leaf.swing_side)},
                                 {"handle_height", o.leaf.handle_height}});
    }
    if (o.casing.present()) {
      jo["casing"] =
          finishToJson(o.casing.finish, {{"width", o.casing.width}, {"proud", o.casing.proud}});
    }
    j["openings"].push_back(jo);
  }
  j["rooms"] = json::array();
  for (const auto& r : plan.rooms) {
    json ring = json::array();
    for (const auto& p : r.polygon) ring.push_back({p.x(), p.y()});
    ring.push_back({r.polygon.front().x(), r.polygon.front().y()});
    j["rooms"].push_back(
        {{"id", r.id}, {"name", r.name}, {"storey", plan.storeys[r.storey].id}, {"polygon", ring}});
  }
  j["objects"] = json::array();
  for (const auto& b : plan.objects) {
    j["objects"].push_back({{"id", b.id},
                            {"class", objectClassName(b.cls)},
                            {"center", {b.center.x(), b.center.y()}},
                            {"size", {b.size.x(), b.size.y(), b.size.z()}},
                            {"yaw_deg", b.yaw_deg},
                            {"storey", plan.storeys[b.storey].id}});
  }
  j["decals"] = json::array();
  for (const auto& d : plan.decals) {
    j["decals"].push_back({{"id", d.id},
                           {"kind", d.kind},
                           {"wall", plan.walls[d.wall].id},
                           {"side", side(d.side)},
                           {"offset", d.offset},
                           {"bottom", d.bottom},
                           {"width", d.width},
                           {"height", d.height}});
  }
  j["niches"] = json::array();
  for (const auto& n : plan.niches) {
    j["niches"].push_back({{"id", n.id},
                           {"wall", plan.walls[n.wall].id},
                           {"side", side(n.side)},
                           {"offset", n.offset},
                           {"bottom", n.bottom},
                           {"width", n.width},
                           {"height", n.height},
                           {"depth", n.depth}});
  }
  return j;
}

void writeFloorPlan(const fs::path& file, const FloorPlan& plan) {
  io::writeJson(file, floorPlanToJson(plan));
}

}  // namespace lintel::sim
