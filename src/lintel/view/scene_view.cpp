#include "lintel/view/scene_view.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <tbb/parallel_for.h>

#include "lintel/core/error.hpp"
#include "lintel/core/plan_frame.hpp"
#include "lintel/io/scene_graph_json.hpp"
#include "lintel/topology/route.hpp"

namespace lintel::view {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using nlohmann::json;

// Millimetres are finer than anything drawn, and they keep a 10,000-keyframe page small.
double mm(double v) { return std::round(v * 1000.0) / 1000.0; }

json point(const Vector3d& p) { return json::array({mm(p.x()), mm(p.y()), mm(p.z())}); }

json points(const std::vector<Vector3d>& ps) {
  json out = json::array();
  for (const auto& p : ps) out.push_back(point(p));
  return out;
}

// Grows as the geometry is made, so the page can frame the map and size its scale bar.
struct Bounds {
  Vector3d lo = Vector3d::Constant(1e300), hi = Vector3d::Constant(-1e300);
  void add(const Vector3d& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
  void add(const std::vector<Vector3d>& ps) {
    for (const auto& p : ps) add(p);
  }
  bool empty() const { return lo.x() > hi.x(); }
};

// The world point of plan coordinates `p` at `height` along up.
Vector3d lift(const PlanFrame& plan, const Vector2d& p, double height) {
  return plan.e1 * p.x() + plan.e2 * p.y() + plan.up * height;
}

// A rectangle centred at `c`, `width` along `along` and `height` along up, counter-clockwise
// from its bottom-left corner as seen from the side `along x up` points to.
std::vector<Vector3d> upright(const Vector3d& c, const Vector3d& along, const Vector3d& up,
                              double width, double height) {
  const Vector3d a = along * (width / 2), u = up * (height / 2);
  return {c - a - u, c + a - u, c + a + u, c - a + u};
}

// The horizontal direction of a wall, from its bottom edge (e1 for a wall with no length).
Vector3d wallDirection(const SgWall* wall, const PlanFrame& plan) {
  if (!wall) return plan.e1;
  Vector3d d = wall->segment[1] - wall->segment[0];
  d -= plan.up * plan.up.dot(d);
  return d.norm() > 1e-9 ? Vector3d(d.normalized()) : plan.e1;
}

// The horizontal line of a leaf's plane (a leaf lying flat would have none: then e1).
Vector3d leafDirection(const Plane& leaf, const PlanFrame& plan) {
  const Vector3d d = plan.up.cross(leaf.n);
  return d.norm() > 1e-6 ? Vector3d(d.normalized()) : plan.e1;
}

// A horizontal band from a to b (at their height), `depth` wide across: how a wall, an opening
// or a leaf looks from above, as floorplan.svg draws it.
std::vector<Vector3d> band(const Vector3d& a, const Vector3d& b, double depth, const PlanFrame& plan) {
  Vector3d across = plan.up.cross(b - a);
  across = across.norm() > 1e-9 ? Vector3d(across.normalized() * (depth / 2)) : Vector3d(plan.e2 * (depth / 2));
  return {a - across, b - across, b + across, a + across};
}

// The openings of a wall as intervals along it (m from its first end), each with the height
// along up where it ends. Where passages overlap, each stretch is open to the highest top of the
// passages over it: the intervals are cut at every passage's ends, so the ones that do not
// overlap keep their own top.
struct Opening {
  double t0 = 0, t1 = 0, top = 0;
};

std::vector<Opening> wallOpenings(const SceneGraph& g, const SgWall& w, const PlanFrame& plan) {
  const Vector3d along = wallDirection(&w, plan);
  const double length = along.dot(w.segment[1] - w.segment[0]);
  std::vector<Opening> passages;
  std::vector<double> cuts;
  for (const auto& p : g.passages) {
    if (p.wall != w.id) continue;
    const double t = along.dot(p.centroid - w.segment[0]);
    Opening o{std::max(0.0, t - p.width / 2), std::min(length, t + p.width / 2),
              std::min(w.top, plan.up.dot(p.centroid) + p.height / 2)};
    if (o.t1 <= o.t0) continue;  // outside the wall's extent
    passages.push_back(o);
    cuts.push_back(o.t0), cuts.push_back(o.t1);
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<Opening> out;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = cuts[i], b = cuts[i + 1];
    if (b - a < 1e-9) continue;
    double top = -1e300;
    for (const auto& o : passages)
      if (o.t0 <= a && o.t1 >= b) top = std::max(top, o.top);
    if (top == -1e300) continue;  // between two passages: wall
    if (!out.empty() && std::abs(out.back().t1 - a) < 1e-9 && out.back().top == top)
      out.back().t1 = b;
    else
      out.push_back({a, b, top});
  }
  return out;
}

// A wall as drawn: its face cut by its passages (full-height panels between them, a lintel
// over each), and its top as a band as thick as the wall, broken at the openings.
struct WallShape {
  std::vector<Vector3d> extent;  // the whole face, openings and all
  std::vector<std::vector<Vector3d>> panels, caps;
};

WallShape wallShape(const SceneGraph& g, const SgWall& w, const PlanFrame& plan) {
  const Vector3d along = wallDirection(&w, plan);
  const double length = std::max(0.0, along.dot(w.segment[1] - w.segment[0]));
  const Vector3d base = w.segment[0] - plan.up * plan.up.dot(w.segment[0]);
  auto at = [&](double t, double h) -> Vector3d { return base + along * t + plan.up * h; };
  auto rect = [&](double t0, double t1, double h0, double h1) {
    return std::vector<Vector3d>{at(t0, h0), at(t1, h0), at(t1, h1), at(t0, h1)};
  };
  constexpr double kMinThickness = 0.1;  // an unmeasured wall (thickness 0) still shows from above
  const double depth = std::max(kMinThickness, w.thickness);
  WallShape shape;
  shape.extent = rect(0, length, w.bottom, w.top);
  double from = 0;
  auto solid = [&](double to) {
    if (to - from < 1e-6) return;
    shape.panels.push_back(rect(from, to, w.bottom, w.top));
    shape.caps.push_back(band(at(from, w.top), at(to, w.top), depth, plan));
  };
  for (const auto& o : wallOpenings(g, w, plan)) {
    solid(o.t0);
    if (o.top < w.top - 1e-6) shape.panels.push_back(rect(o.t0, o.t1, o.top, w.top));
    from = o.t1;
  }
  solid(length);
  return shape;
}

// Each node's JSON as scene_graph.json writes it, by id: the side panel shows exactly that.
std::map<std::string, json> attributesById(const json& graph_json) {
  std::map<std::string, json> out;
  for (const char* layer : {"walls", "grounds", "doors", "passages", "windows", "rooms", "floors"})
    for (const auto& node : graph_json.at(layer)) out[node.at("id").get<std::string>()] = node;
  return out;
}

// The height along up of each room's storey: its floor (floor_has_room), else the lowest floor,
// else the first ground, else 0.
std::map<std::string, std::string> floorOfRoom(const SceneGraph& g) {
  std::map<std::string, std::string> out;
  for (const auto& e : g.edges)
    if (e.relation == Relation::kFloorHasRoom) out[e.to] = e.from;
  return out;
}

double defaultFloorHeight(const SceneGraph& g) {
  if (!g.floors.empty()) {
    double h = g.floors.front().height;
    for (const auto& f : g.floors) h = std::min(h, f.height);
    return h;
  }
  return g.grounds.empty() ? 0.0 : g.grounds.front().height;
}

class ViewBuilder {
 public:
  ViewBuilder(const SceneGraph& g, const ViewInputs& in)
      : g_(g),
        in_(in),
        plan_(g.up()),
        graph_json_(io::sceneGraphToJson(g)),
        attributes_(attributesById(graph_json_)) {}

  // The storey an item standing at `height` (along up) is on: the highest floor at most half a
  // metre above it, else the lowest floor; null when the graph has no floors.
  json storeyAt(double height) const {
    const SgFloor* best = nullptr;
    const SgFloor* lowest = nullptr;
    for (const auto& f : g_.floors) {
      if (!lowest || f.height < lowest->height) lowest = &f;
      if (f.height <= height + 0.5 && (!best || f.height > best->height)) best = &f;
    }
    if (!best) best = lowest;
    return best ? json(best->id) : json();
  }

  // The storey of an upright item (door, window, passage) from where its bottom is.
  json storeyOfUpright(const Vector3d& centroid, double height) const {
    return storeyAt(plan_.up.dot(centroid) - height / 2);
  }

  // The rectangle of an opening or a window in the direction of its host wall.
  std::vector<Vector3d> inWall(const Vector3d& centroid, const std::string& wall, double width,
                               double height) const {
    return upright(centroid, wallDirection(g_.findWall(wall), plan_), plan_.up, width, height);
  }

  json build() {
    json data{{"format", kViewFormat},
              {"version", kViewVersion},
              {"title", in_.title},
              {"frame", {{"up", point(plan_.up)}, {"e1", point(plan_.e1)}, {"e2", point(plan_.e2)}}}};
    data["walls"] = walls();
    data["doors"] = doors();
    data["windows"] = windows();
    data["passages"] = passages();
    data["floors"] = floors();
    data["rooms"] = rooms();
    data["keyframes"] = keyframes();
    data["trajectory"] = trajectory();
    data["points"] = cloud();
    data["grounds"] = grounds();  // last: a ground spans everything else
    data["nodes"] = nodes();
    data["edges"] = graph_json_.at("edges");
    data["routes"] = routes(data["route_note"]);
    if (bounds_.empty()) bounds_.add(Vector3d::Zero());
    data["bounds"] = {{"min", point(bounds_.lo)}, {"max", point(bounds_.hi)}};
    return data;
  }

 private:
  json walls() {
    json out = json::array();
    for (const auto& w : g_.walls) {
      const WallShape shape = wallShape(g_, w, plan_);
      json panels = json::array(), caps = json::array();
      for (const auto& quad : shape.panels) bounds_.add(quad), panels.push_back(points(quad));
      for (const auto& quad : shape.caps) caps.push_back(points(quad));
      const Vector3d mid = (w.segment[0] + w.segment[1]) / 2;
      anchor_[w.id] = mid + plan_.up * ((w.bottom + w.top) / 2 - plan_.up.dot(mid));
      out.push_back({{"id", w.id},
                     {"storey", storeyAt(w.bottom)},
                     {"corners", points(shape.extent)},
                     {"panels", panels},
                     {"caps", caps}});
      storey_extent_[out.back()["storey"].dump()].add(std::vector<Vector3d>{shape.extent[0], shape.extent[1]});
    }
    return out;
  }

  json doors() {
    json out = json::array();
    for (const auto& d : g_.doors) {
      const auto quad =
          upright(d.centroid, leafDirection(d.plane, plan_), plan_.up, d.width, d.height);
      bounds_.add(quad);
      anchor_[d.id] = d.centroid;
      constexpr double kLeafThickness = 0.05;
      const auto top = band(quad[3], quad[2], kLeafThickness, plan_);
      out.push_back({{"id", d.id},
                     {"storey", storeyOfUpright(d.centroid, d.height)},
                     {"state", toString(d.state)},
                     {"corners", points(quad)},
                     {"top", points(top)}});
    }
    return out;
  }

  json windows() {
    json out = json::array();
    for (const auto& n : g_.windows) {
      const auto quad = inWall(n.centroid, n.wall, n.width, n.height);
      anchor_[n.id] = n.centroid;
      out.push_back({{"id", n.id},
                     {"storey", storeyOfUpright(n.centroid, n.height)},
                     {"corners", points(quad)}});
    }
    return out;
  }

  json passages() {
    json out = json::array();
    for (const auto& p : g_.passages) {
      const auto quad = inWall(p.centroid, p.wall, p.width, p.height);
      anchor_[p.id] = p.centroid;
      // Its threshold, as deep as its wall: from above, the coloured gap of the floor plan; a
      // little over the room floors (drawn 2 cm up), so that they do not hide it.
      const SgWall* wall = g_.findWall(p.wall);
      const double depth = std::max(0.1, wall ? wall->thickness : 0.0) + 0.04;
      const Vector3d lift_up = plan_.up * 0.03;
      const auto sill = band(quad[0] + lift_up, quad[1] + lift_up, depth, plan_);
      out.push_back({{"id", p.id},
                     {"storey", storeyOfUpright(p.centroid, p.height)},
                     {"sill", points(sill)},
                     {"kind", toString(p.kind)},
                     {"traversable", p.traversable},
                     {"corners", points(quad)}});
    }
    return out;
  }

  double roomHeight(const std::string& room) const {
    const auto it = room_floor_.find(room);
    if (it != room_floor_.end())
      if (const SgFloor* f = g_.findFloor(it->second)) return f->height;
    return defaultFloorHeight(g_);
  }

  json floors() {
    room_floor_ = floorOfRoom(g_);
    json out = json::array();
    for (const auto& f : g_.floors) {
      json rooms = json::array();
      for (const auto& [room, floor] : room_floor_)
        if (floor == f.id) rooms.push_back(room);
      out.push_back({{"id", f.id}, {"height", mm(f.height)}, {"rooms", rooms}});
    }
    return out;
  }

  json rooms() {
    json out = json::array();
    for (const auto& r : g_.rooms) {
      const double h = roomHeight(r.id);
      std::vector<Vector3d> outline;
      for (const auto& p : r.polygon) outline.push_back(lift(plan_, p, h));
      bounds_.add(outline);
      anchor_[r.id] = lift(plan_, r.centroid, h);
      const auto floor = room_floor_.find(r.id);
      const json storey = floor == room_floor_.end() ? storeyAt(h) : json(floor->second);
      storey_extent_[storey.dump()].add(outline);
      out.push_back({{"id", r.id},
                     {"kind", toString(r.kind)},
                     {"name", r.name.empty() ? json() : json(r.name)},
                     {"floor", floor == room_floor_.end() ? json() : json(floor->second)},
                     {"storey", storey},
                     {"outline", points(outline)},
                     {"centre", point(anchor_[r.id])}});
    }
    // A floor's node sits amid its rooms.
    for (const auto& f : g_.floors) {
      Vector3d sum = Vector3d::Zero();
      int n = 0;
      for (const auto& [room, floor] : room_floor_)
        if (floor == f.id && anchor_.count(room)) sum += anchor_[room], ++n;
      anchor_[f.id] = n ? Vector3d(sum / n) : plan_.up * f.height;
    }
    return out;
  }

  // Arrays rather than objects: 10,000 keyframes stay a few hundred kB.
  json keyframes() {
    json ids = json::array(), stamps = json::array(), pos = json::array(), quat = json::array();
    for (const auto& k : g_.keyframes) {
      const Vector3d t = k.T_world_cam.translation();
      const Eigen::Quaterniond q(k.T_world_cam.rotation());
      bounds_.add(t);
      anchor_[k.id] = t;
      ids.push_back(k.id);
      stamps.push_back(k.timestamp);
      for (int i = 0; i < 3; ++i) pos.push_back(mm(t[i]));
      for (const double c : {q.x(), q.y(), q.z(), q.w()}) quat.push_back(std::round(c * 1e4) / 1e4);
    }
    return {{"ids", ids}, {"timestamps", stamps}, {"positions", pos}, {"orientations", quat}};
  }

  json trajectory() {
    json out = json::array();
    if (!in_.trajectory) {
      for (const auto& k : g_.keyframes)
        for (int i = 0; i < 3; ++i) out.push_back(mm(k.T_world_cam.translation()[i]));
      return out;
    }
    for (const auto& s : *in_.trajectory) {
      const Vector3d t = s.T_world_cam.translation();
      bounds_.add(t);
      for (int i = 0; i < 3; ++i) out.push_back(mm(t[i]));
    }
    return out;
  }

  json cloud() {
    json pos = json::array(), col = json::array();
    if (in_.points) {
      const auto& pc = *in_.points;
      const std::size_t stride =
          std::max<std::size_t>(1, (pc.points.size() + in_.max_points - 1) / in_.max_points);
      for (std::size_t i = 0; i < pc.points.size(); i += stride) {
        const Vector3d p = pc.points[i].cast<double>();
        if (!p.allFinite()) continue;
        bounds_.add(p);
        for (int c = 0; c < 3; ++c) pos.push_back(mm(p[c]));
        for (int c = 0; c < 3; ++c)
          col.push_back(pc.colors.empty() ? 160 : static_cast<int>(pc.colors[i][c]));
      }
    }
    return {{"positions", pos}, {"colors", col}};
  }

  // A ground has a plane and an area but no outline: it is drawn as the plan extent of its
  // storey's walls and rooms (of the whole map when its storey has none), at its height.
  json grounds() {
    json out = json::array();
    for (const auto& gr : g_.grounds) {
      const json storey = storeyAt(gr.height);
      const auto own = storey_extent_.find(storey.dump());
      const Bounds& extent = own != storey_extent_.end() ? own->second : bounds_;
      Vector2d lo(-1, -1), hi(1, 1);
      if (!extent.empty()) {
        lo = Vector2d::Constant(1e300), hi = Vector2d::Constant(-1e300);
        for (int i = 0; i < 8; ++i) {
          const Vector3d c((i & 1) ? extent.hi.x() : extent.lo.x(), (i & 2) ? extent.hi.y() : extent.lo.y(),
                           (i & 4) ? extent.hi.z() : extent.lo.z());
          lo = lo.cwiseMin(plan_.project(c)), hi = hi.cwiseMax(plan_.project(c));
        }
      }
      const std::vector<Vector3d> quad{lift(plan_, lo, gr.height), lift(plan_, {hi.x(), lo.y()}, gr.height),
                                       lift(plan_, hi, gr.height), lift(plan_, {lo.x(), hi.y()}, gr.height)};
      anchor_[gr.id] = (quad[0] + quad[2]) / 2;
      out.push_back({{"id", gr.id}, {"storey", storey}, {"corners", points(quad)}});
    }
    return out;
  }

  json nodes() const {
    json out = json::array();
    auto add = [&](const std::string& id, const char* kind, const char* layer) {
      const auto a = anchor_.find(id);
      out.push_back({{"id", id},
                     {"kind", kind},
                     {"layer", layer},
                     {"anchor", point(a == anchor_.end() ? Vector3d::Zero() : a->second)},
                     {"attributes", attributes_.at(id)}});
    };
    for (const auto& n : g_.walls) add(n.id, "wall", "building");
    for (const auto& n : g_.grounds) add(n.id, "ground", "building");
    for (const auto& n : g_.doors) add(n.id, "door", "building");
    for (const auto& n : g_.windows) add(n.id, "window", "building");
    for (const auto& n : g_.passages) add(n.id, "passage", "structure");
    for (const auto& n : g_.rooms) add(n.id, "room", "structure");
    for (const auto& n : g_.floors) add(n.id, "floor", "structure");
    return out;
  }

  // Every ordered pair, as `lintel route --from A --to B` (without closed doors) plans it; with
  // many rooms the same rooms and passages, drawn straight through the passages' centres.
  json routes(json& note) const {
    const std::size_t n = g_.rooms.size();
    if (n > in_.max_route_rooms) {
      note = std::to_string(n) + " rooms, more than the " + std::to_string(in_.max_route_rooms) +
             " whose routes a page holds: lintel route gives them";
      return json::object();
    }
    const bool metric = n <= in_.max_metric_route_rooms;
    std::vector<json> planned(n * n);
    tbb::parallel_for(std::size_t{0}, n * n, [&](std::size_t k) {
      const std::size_t i = k / n, j = k % n;
      if (i != j) planned[k] = route(g_.rooms[i].id, g_.rooms[j].id, metric);
    });
    json out = json::object();
    for (std::size_t k = 0; k < n * n; ++k)
      if (!planned[k].is_null()) out[g_.rooms[k / n].id + ">" + g_.rooms[k % n].id] = planned[k];
    note = metric ? "the path of lintel route (closed doors stay shut)"
                  : "the rooms and passages of lintel route, drawn straight through the passages (" +
                        std::to_string(n) + " rooms; lintel route gives the path round the walls)";
    return out;
  }

  json route(const std::string& from, const std::string& to, bool metric) const {
    topology::Route r;
    topology::RouteOptions options;
    options.metric_path = metric;
    try {
      r = topology::planRoute(g_, from, to, options);
    } catch (const DataError& e) {  // rooms too wide for the planner's grid
      return {{"found", false}, {"error", e.what()}};
    }
    if (!r.found) return {{"found", false}, {"through_closed_doors", r.exists_through_closed_doors}};
    // Drawn a little above the floor of its rooms' storey (a route stays on one: passages are
    // in walls), where a top-down view sees it over the room floors.
    constexpr double kAboveFloor = 0.3;
    std::vector<Vector3d> path;
    for (const auto& p : r.path) path.push_back(lift(plan_, p, roomHeight(from) + kAboveFloor));
    return {{"found", true},
            {"metric", metric},
            {"rooms", r.rooms},
            {"passages", r.passages},
            {"length", mm(r.length)},
            {"path", points(path)}};
  }

  const SceneGraph& g_;
  const ViewInputs& in_;
  PlanFrame plan_;
  json graph_json_;  // the graph as scene_graph.json writes it, made once
  std::map<std::string, json> attributes_;
  std::map<std::string, Vector3d> anchor_;
  std::map<std::string, std::string> room_floor_;
  std::map<std::string, Bounds> storey_extent_;  // by storey id (as JSON text: null too)
  Bounds bounds_;
};

// JSON inside <script>: '<', '>' and '&' appear only in strings, where \u escapes mean the same.
std::string scriptSafe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '<')
      out += "\\u003c";
    else if (c == '>')
      out += "\\u003e";
    else if (c == '&')
      out += "\\u0026";
    else
      out += c;
  }
  return out;
}

}  // namespace

json viewData(const SceneGraph& graph, const ViewInputs& inputs) {
  return ViewBuilder(graph, inputs).build();
}

std::string viewPage(std::string_view page_template, const json& data) {
  const std::size_t at = page_template.find(kDataPlaceholder);
  if (at == std::string_view::npos)
    throw DataError("the viewer's page template has no " + std::string(kDataPlaceholder));
  std::string page(page_template.substr(0, at));
  page += "<script type=\"application/json\" id=\"lintel-view-data\">";
  // Text that is not UTF-8 (a file name, say) becomes U+FFFD rather than an exception.
  page += scriptSafe(data.dump(-1, ' ', false, json::error_handler_t::replace));
  page += "</script>";
  page += page_template.substr(at + kDataPlaceholder.size());
  return page;
}

}  // namespace lintel::view
