#include "lintel/io/floorplan_svg.hpp"

#include "lintel/core/plan_frame.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <locale>
#include <optional>
#include <sstream>

#include "lintel/io/atomic_write.hpp"

namespace lintel::io {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// Colours (docs/floorplan_svg.md). Openings are told apart by hue; red always means "cannot pass".
constexpr const char* kWallColour = "#3b3b3b";
constexpr const char* kWindowLine = "#3a8fd0";
constexpr const char* kWindowFill = "#dcefff";
constexpr const char* kDoorwayColour = "#2e9e44";
constexpr const char* kArchwayColour = "#0f8b8d";
constexpr const char* kUnknownColour = "#f08c00";
constexpr const char* kBlockedColour = "#d62728";
constexpr const char* kClosedDoorFill = "#d62728";
constexpr const char* kClosedDoorEdge = "#7a0c0c";
constexpr const char* kOpenDoorColour = "#8c510a";
constexpr const char* kTrajectoryColour = "#8a8a8a";
constexpr const char* kRouteColour = "#c2187a";
constexpr const char* kTextColour = "#1a1a1a";
constexpr const char* kFont = "DejaVu Sans, Helvetica, Arial, sans-serif";
// A qualitative palette: ColorBrewer Set3 mixed 3:1 with white, salmon last so it rarely sits
// beside a red door. Drawn at 60 % opacity; renderers without opacity still get pale fills.
constexpr std::array<const char*, 12> kRoomPalette = {"#aaded5", "#ffffc6", "#cecbe3", "#a0c4de",
                                                      "#fec789", "#c6e68e", "#fddaec", "#e2e2e2",
                                                      "#cda0ce", "#d9f0d4", "#fff293", "#fca095"};

constexpr double kHeaderPx = 64;         // title and summary line
constexpr double kMinPageWidthPx = 720;  // room for the legend under a small drawing
constexpr double kLegendRowPx = 26;
constexpr double kLegendSymbolPx = 36;
constexpr double kLabelFontPx = 12;
constexpr double kRoomFontPx = 16;

std::string escapeXml(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:  // XML 1.0 allows no control characters but tab and newline
        out += static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' ? '?' : c;
    }
  }
  return out;
}

std::string metres(double v) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << std::fixed << std::setprecision(2) << v << " m";
  return s.str();
}

std::string area(double m2) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << std::fixed << std::setprecision(1) << m2 << " m\u00b2";
  return s.str();
}

double textWidth(const std::string& text, double font_px, bool bold = false) {
  return (bold ? 0.64 : 0.58) * font_px * static_cast<double>(text.size());
}

bool finite(const Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

// --- geometry in the horizontal plane ------------------------------------------------------

std::optional<Vector2d> unitOrNone(const Vector2d& v) {
  const double n = v.norm();
  if (!(n > 1e-9) || !std::isfinite(n)) return std::nullopt;
  return v / n;
}

/// A wall's drawn line in horizontal coordinates.
struct WallLine {
  Vector2d a, b;  // end points
  Vector2d t;     // unit direction a -> b
  Vector2d m;     // unit normal (t turned +90 degrees)
  Vector2d onLine(const Vector2d& p) const { return a + t * t.dot(p - a); }
  double distance(const Vector2d& p) const { return std::abs(m.dot(p - a)); }
};

std::optional<WallLine> wallLine(const SgWall& w, const SvgProjection& pr) {
  WallLine line;
  line.a = pr.horizontal(w.segment[0]);
  line.b = pr.horizontal(w.segment[1]);
  auto t = unitOrNone(line.b - line.a);
  if (!t) t = unitOrNone(pr.horizontal(pr.up.cross(w.plane.n)));  // a point-like wall: its plane
  if (!t || !finite(line.a) || !finite(line.b)) return std::nullopt;
  line.t = *t;
  line.m = {-t->y(), t->x()};
  return line;
}

std::optional<WallLine> hostLine(const SceneGraph& g, const std::string& wall_id,
                                 const SvgProjection& pr) {
  if (wall_id.empty()) return std::nullopt;
  const SgWall* w = g.findWall(wall_id);
  return w ? wallLine(*w, pr) : std::nullopt;
}

/// The horizontal direction within a vertical plane (a door leaf): up x n.
std::optional<Vector2d> inPlaneDirection(const Plane& plane, const SvgProjection& pr) {
  return unitOrNone(pr.horizontal(pr.up.cross(plane.n)));
}

/// An open door leaf: hinge (the end nearer the host wall), free edge, and where the free edge
/// lies when the door is shut (for the swing arc); no `closed` without a host wall.
struct Leaf {
  Vector2d hinge, free;
  std::optional<Vector2d> closed;
};

std::optional<Leaf> openLeaf(const SceneGraph& g, const SgDoor& d, const SvgProjection& pr) {
  const auto dir = inPlaneDirection(d.plane, pr);
  const Vector2d c = pr.horizontal(d.centroid);
  if (!dir || !finite(c) || !(d.width > 0)) return std::nullopt;
  Leaf leaf{c - *dir * d.width / 2, c + *dir * d.width / 2, std::nullopt};
  const auto host = hostLine(g, d.wall, pr);
  if (!host) return leaf;
  if (host->distance(leaf.free) < host->distance(leaf.hinge)) std::swap(leaf.hinge, leaf.free);
  // Shut, the leaf lies along the wall over the opening: towards the passage the door fills when
  // the graph has one, else on the side the leaf leans to.
  double side = (leaf.free - leaf.hinge).dot(host->t);
  for (const auto& q : g.passages) {
    if (q.door && *q.door == d.id) side = (pr.horizontal(q.centroid) - leaf.hinge).dot(host->t);
  }
  leaf.closed = leaf.hinge + host->t * (side < 0 ? -d.width : d.width);
  return leaf;
}

// --- what is drawn, and where ---------------------------------------------------------------

std::string passageKind(const SgPassage& q) { return std::string(toString(q.kind)); }

/// The threshold line's pattern tells the kinds apart without colour: doorway solid, archway
/// dashed, unknown dotted.
std::string thresholdDash(const std::string& kind) {
  if (kind == "doorway") return "";
  return kind == "archway" ? " stroke-dasharray=\"6,4\"" : " stroke-dasharray=\"2,3\"";
}

const char* passageColour(const SgPassage& q) {
  if (!q.traversable) return kBlockedColour;
  if (q.kind == PassageKind::kDoorway) return kDoorwayColour;
  if (q.kind == PassageKind::kArchway) return kArchwayColour;
  return kUnknownColour;
}

struct LegendItem {
  std::string symbol, text;
};

std::vector<LegendItem> legendItems(const SceneGraph& g, const SvgOptions& o) {
  std::vector<LegendItem> items;
  const auto any = [](const auto& nodes, auto pred) {
    return std::any_of(nodes.begin(), nodes.end(), pred);
  };
  if (!g.rooms.empty()) items.push_back({"room", "room"});
  items.push_back({"wall", "wall"});
  if (!g.windows.empty()) items.push_back({"window", "window"});
  const auto passage = [&](const char* kind) {
    return any(g.passages,
               [&](const SgPassage& q) { return q.traversable && passageKind(q) == kind; });
  };
  if (passage("doorway")) items.push_back({"doorway", "doorway"});
  if (passage("archway")) items.push_back({"archway", "archway"});
  if (passage("unknown")) items.push_back({"unknown", "passage (kind unknown)"});
  if (any(g.passages, [](const SgPassage& q) { return !q.traversable; })) {
    items.push_back({"blocked", "not traversable"});
  }
  if (any(g.doors, [](const SgDoor& d) { return d.state == DoorState::kClosed; }))
    items.push_back({"door-closed", "closed door"});
  if (any(g.doors, [](const SgDoor& d) { return d.state != DoorState::kClosed; }))
    items.push_back({"door-open", "open door (leaf, swing)"});
  if (o.trajectory && !g.keyframes.empty())
    items.push_back({"trajectory", "camera path (dot: start)"});
  if (o.route.size() >= 2) items.push_back({"route", "route"});
  return items;
}

struct PlacedItem {
  LegendItem item;
  Vector2d at;  // left end of the symbol, vertical centre of the row
};

struct Layout {
  SvgProjection projection;
  std::vector<PlacedItem> legend;
  Vector2d legend_min = Vector2d::Zero(), legend_max = Vector2d::Zero();
  double scale_bar_m = 1;
  Vector2d scale_bar_at = Vector2d::Zero();  // left end of the bar
};

void axesFor(const Vector3d& up, SvgProjection& pr) {
  const PlanFrame plan(up);  // the frame room polygons are in
  pr.up = plan.up;
  pr.right = plan.e1;
  pr.forward = plan.e2;
}

std::vector<Vector2d> drawnPoints(const SceneGraph& g, const SvgOptions& o,
                                  const SvgProjection& pr) {
  std::vector<Vector2d> pts;
  for (const auto& w : g.walls) {
    pts.push_back(pr.horizontal(w.segment[0]));
    pts.push_back(pr.horizontal(w.segment[1]));
  }
  const auto around = [&](const Vector3d& c, double radius) {
    const Vector2d h = pr.horizontal(c);
    const double r = std::isfinite(radius) ? std::clamp(radius, 0.0, 10.0) : 0.0;
    for (const Vector2d& d : {Vector2d(r, r), Vector2d(-r, -r)}) pts.push_back(h + d);
  };
  for (const auto& d : g.doors) around(d.centroid, d.width);  // the swing reaches a width away
  for (const auto& q : g.passages) around(q.centroid, q.width / 2);
  for (const auto& n : g.windows) around(n.centroid, n.width / 2);
  for (const auto& r : g.rooms) pts.insert(pts.end(), r.polygon.begin(), r.polygon.end());
  if (o.trajectory) {
    for (const auto& k : g.keyframes) pts.push_back(pr.horizontal(k.T_world_cam.translation()));
  }
  for (const auto& p : o.route) pts.push_back(pr.horizontal(p));
  pts.erase(std::remove_if(pts.begin(), pts.end(), [](const Vector2d& p) { return !finite(p); }),
            pts.end());
  return pts;
}

Layout layoutPage(const SceneGraph& g, const SvgOptions& o) {
  Layout lay;
  SvgProjection& pr = lay.projection;
  axesFor(floorPlanUp(g), pr);
  const auto pts = drawnPoints(g, o, pr);
  Vector2d lo(-1, -1), hi(1, 1);
  if (!pts.empty()) {
    lo = hi = pts.front();
    for (const auto& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  for (int i = 0; i < 2; ++i) {  // at least 2 m either way, so a lone room still has a scale
    const double mid = (lo[i] + hi[i]) / 2, half = std::max((hi[i] - lo[i]) / 2, 1.0);
    lo[i] = mid - half;
    hi[i] = mid + half;
  }
  const Vector2d size_m = hi - lo;
  const double margin = std::max(o.margin_px, 0.0);
  double s = o.pixels_per_metre > 0 ? o.pixels_per_metre : 80.0;
  if (o.max_width_px > 2 * margin) s = std::min(s, (o.max_width_px - 2 * margin) / size_m.x());
  if (o.max_height_px > 2 * margin) s = std::min(s, (o.max_height_px - 2 * margin) / size_m.y());
  s = std::max(s, 1e-3);
  pr.scale = s;

  const Vector2d drawing_px = size_m * s + Vector2d::Constant(2 * margin);
  const double page_w = std::max(drawing_px.x(), std::min(kMinPageWidthPx, o.max_width_px));
  const double left = (page_w - drawing_px.x()) / 2;
  pr.drawing_min = {left, kHeaderPx};
  pr.drawing_max = pr.drawing_min + drawing_px;
  pr.offset = {left + margin - s * lo.x(), kHeaderPx + margin + s * hi.y()};
  pr.width_px = page_w;
  pr.height_px = pr.drawing_max.y() + 8;
  if (!o.legend) return lay;

  // Scale bar on the right: the longest of 1, 5, 10, 20, 50 m that stays modest.
  const double bar_cap = std::min(0.35 * page_w, 420.0);
  for (const double m : {1.0, 5.0, 10.0, 20.0, 50.0}) {
    if (m * s <= bar_cap || m == 1.0) lay.scale_bar_m = m;
  }
  const double scale_block = lay.scale_bar_m * s + 110;  // bar, its unit label and the axes
  // Legend items flow in rows on the left.
  const double pad = 10, x0 = 16;
  const double top = pr.drawing_max.y() + 4;
  const double avail = page_w - 2 * x0 - scale_block - 2 * pad;
  double x = x0 + pad, y = top + pad + kLegendRowPx / 2, widest = 0;
  for (const auto& item : legendItems(g, o)) {
    const double w = kLegendSymbolPx + 8 + textWidth(item.text, kLabelFontPx) + 18;
    if (x > x0 + pad && x + w > x0 + pad + avail) {
      x = x0 + pad;
      y += kLegendRowPx;
    }
    lay.legend.push_back({item, {x, y}});
    x += w;
    widest = std::max(widest, x);
  }
  lay.legend_min = {x0, top};
  lay.legend_max = {std::max(widest, x0 + 2 * pad) + pad - 18, y + kLegendRowPx / 2 + pad};
  lay.scale_bar_at = {page_w - x0 - scale_block + 20, top + pad + 14};
  pr.height_px = std::max(lay.legend_max.y(), top + 64) + 8;
  return lay;
}

// --- SVG text -------------------------------------------------------------------------------

struct Box {
  Vector2d lo, hi;
  bool overlaps(const Box& b) const {
    return lo.x() < b.hi.x() && b.lo.x() < hi.x() && lo.y() < b.hi.y() && b.lo.y() < hi.y();
  }
  bool inside(const Box& b) const {
    return lo.x() >= b.lo.x() && lo.y() >= b.lo.y() && hi.x() <= b.hi.x() && hi.y() <= b.hi.y();
  }
};

class SvgWriter {
 public:
  explicit SvgWriter(const SvgProjection& pr) : pr_(pr) {
    out_.imbue(std::locale::classic());
    out_ << std::fixed << std::setprecision(1);
  }

  std::ostringstream& out() { return out_; }
  void pt(const Vector2d& px) { out_ << px.x() << ',' << px.y(); }
  Vector2d px(const Vector2d& h) const { return pr_.pixelOfHorizontal(h); }

  void line(const Vector2d& a, const Vector2d& b, const char* stroke, double width,
            const std::string& extra = "") {
    out_ << "<line x1=\"" << a.x() << "\" y1=\"" << a.y() << "\" x2=\"" << b.x() << "\" y2=\""
         << b.y() << "\" stroke=\"" << stroke << "\" stroke-width=\"" << width << '"' << extra
         << "/>\n";
  }
  void polygon(const std::vector<Vector2d>& px, const std::string& attrs) {
    out_ << "<polygon points=\"";
    for (std::size_t i = 0; i < px.size(); ++i) {
      if (i) out_ << ' ';
      pt(px[i]);
    }
    out_ << "\" " << attrs << "/>\n";
  }
  /// A band of `across` pixels centred on a -> b (pixel coordinates).
  void band(const Vector2d& a, const Vector2d& b, double across, const std::string& attrs) {
    const auto t = unitOrNone(b - a);
    if (!t) return;
    const Vector2d m = Vector2d(-t->y(), t->x()) * across / 2;
    polygon({a + m, b + m, b - m, a - m}, attrs);
  }
  void circle(const Vector2d& c, double r, const std::string& attrs) {
    out_ << "<circle cx=\"" << c.x() << "\" cy=\"" << c.y() << "\" r=\"" << r << "\" " << attrs
         << "/>\n";
  }
  /// Text with a white halo behind it, centred on `c` unless `anchor` says otherwise.
  void text(const Vector2d& c, const std::string& s, double font_px, bool bold = false,
            const char* anchor = "middle", const char* fill = kTextColour) {
    const double baseline = c.y() + 0.36 * font_px;
    for (int pass = 0; pass < 2; ++pass) {
      out_ << "<text x=\"" << c.x() << "\" y=\"" << baseline << "\" font-family=\"" << kFont
           << "\" font-size=\"" << font_px << "\" text-anchor=\"" << anchor << '"'
           << (bold ? " font-weight=\"bold\"" : "");
      if (pass == 0) {
        out_ << " fill=\"#ffffff\" stroke=\"#ffffff\" stroke-width=\"3.5\" "
                "stroke-linejoin=\"round\"";
      } else {
        out_ << " fill=\"" << fill << '"';
      }
      out_ << '>' << escapeXml(s) << "</text>\n";
    }
  }

  /// Keeps labels off a marker (pixel box).
  void avoid(const Vector2d& c, double half) {
    placed_.push_back({c - Vector2d::Constant(half), c + Vector2d::Constant(half)});
  }

  /// A line of label text: what, its size, bold or not.
  struct Line {
    std::string text;
    double font_px;
    bool bold = false;
  };

  /// Places lines of text one under the other near `anchor` (pixels): the first line's centre at
  /// the first of `offsets` where no line's box hits an earlier label and all stay in the
  /// drawing (the first offset when none does), each next line just under the one before (the
  /// boxes' half heights apart). The lines move together, so their order never changes. Returns
  /// where the first line went.
  Vector2d labelLines(const Vector2d& anchor, const std::vector<Vector2d>& offsets,
                      const std::vector<Line>& lines) {
    const Box area{pr_.drawing_min, pr_.drawing_max};
    auto boxesAt = [&](const Vector2d& first) {
      std::vector<std::pair<Vector2d, Box>> out;
      Vector2d c = first;
      for (std::size_t i = 0; i < lines.size(); ++i) {
        const Vector2d half(textWidth(lines[i].text, lines[i].font_px, lines[i].bold) / 2 + 2,
                            lines[i].font_px * 0.62);
        if (i > 0) c.y() += lines[i - 1].font_px * 0.62 + half.y() + 1;
        out.push_back({c, Box{c - half, c + half}});
      }
      return out;
    };
    auto fits = [&](const std::vector<std::pair<Vector2d, Box>>& boxes) {
      return std::all_of(boxes.begin(), boxes.end(), [&](const auto& cb) {
        return cb.second.inside(area) &&
               std::none_of(placed_.begin(), placed_.end(),
                            [&](const Box& p) { return p.overlaps(cb.second); });
      });
    };
    Vector2d at = anchor + (offsets.empty() ? Vector2d::Zero() : offsets.front());
    for (const auto& off : offsets) {
      if (fits(boxesAt(anchor + off))) {
        at = anchor + off;
        break;
      }
    }
    const auto boxes = boxesAt(at);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      placed_.push_back(boxes[i].second);
      out_ << "<g class=\"label\">\n";
      text(boxes[i].first, lines[i].text, lines[i].font_px, lines[i].bold);
      out_ << "</g>\n";
    }
    return at;
  }

  /// Places a label near `anchor` (pixels) at the first of `offsets` whose box hits no earlier
  /// label and stays in the drawing; the first offset when none does. Returns where it went.
  Vector2d label(const Vector2d& anchor, const std::vector<Vector2d>& offsets, const std::string& s,
                 double font_px, bool bold = false) {
    return labelLines(anchor, offsets, {{s, font_px, bold}});
  }

 private:
  const SvgProjection& pr_;
  std::ostringstream out_;
  std::vector<Box> placed_;
};

/// Label offsets beside an opening on a wall: off either face, then further out, then along.
std::vector<Vector2d> besideWall(const Vector2d& t_px, double wall_px, double font_px) {
  const Vector2d m(-t_px.y(), t_px.x());
  std::vector<Vector2d> offs;
  for (const double k : {1.0, 2.2}) {
    const double d = wall_px / 2 + 4 + k * font_px * 0.75;
    offs.push_back(m * d);
    offs.push_back(-m * d);
  }
  for (const double along : {1.0, -1.0})
    offs.push_back(m * (wall_px / 2 + 10) + t_px * along * 3 * font_px);
  return offs;
}

std::string title(const std::string& id, const std::string& what) {
  return "<title>" + escapeXml(id + ": " + what) + "</title>\n";
}

// --- the layers -----------------------------------------------------------------------------

void drawRooms(SvgWriter& w, const SceneGraph& g) {
  w.out() << "<g id=\"rooms\">\n";
  for (std::size_t i = 0; i < g.rooms.size(); ++i) {
    const SgRoom& r = g.rooms[i];
    std::vector<Vector2d> px;
    for (const auto& p : r.polygon) {
      if (finite(p)) px.push_back(w.px(p));
    }
    if (px.size() < 3) continue;
    const char* colour = kRoomPalette[i % kRoomPalette.size()];
    w.out() << "<g id=\"" << escapeXml(r.id) << "\" class=\"room"
            << (r.kind == RoomKind::kCorridor ? " corridor" : "") << "\">\n"
            << title(r.id, std::string(toString(r.kind)) + ", " + area(r.area));
    w.polygon(px, std::string("fill=\"") + colour + "\" fill-opacity=\"0.6\" stroke=\"" + colour +
                      "\" stroke-width=\"1.5\"");
    w.out() << "</g>\n";
  }
  w.out() << "</g>\n";
}

void labelRooms(SvgWriter& w, const SceneGraph& g) {
  for (const SgRoom& r : g.rooms) {
    if (r.polygon.size() < 3) continue;
    Vector2d c = r.centroid;
    if (!finite(c) || c.isZero()) {  // not filled in: the vertex mean
      c = Vector2d::Zero();
      for (const auto& p : r.polygon) c += p;
      c /= static_cast<double>(r.polygon.size());
    }
    if (!finite(c)) continue;
    const Vector2d at = w.px(c);
    const std::vector<Vector2d> offs = {{0, 0},  {0, -18}, {0, 18}, {-40, 0},
                                        {40, 0}, {0, -36}, {0, 36}};
    // A corridor's kind sits under its id: the two move together, so it never goes above.
    std::vector<SvgWriter::Line> lines = {{r.id, kRoomFontPx, true}};
    if (r.kind == RoomKind::kCorridor) lines.push_back({"corridor", kLabelFontPx});
    w.labelLines(at, offs, lines);
  }
}

void drawWalls(SvgWriter& w, const SceneGraph& g, const SvgProjection& pr, double wall_px) {
  w.out() << "<g id=\"walls\">\n";
  for (const SgWall& wall : g.walls) {
    const auto line = wallLine(wall, pr);
    if (!line) continue;
    w.out() << "<g id=\"" << escapeXml(wall.id) << "\" class=\"wall\">\n"
            << title(wall.id, "wall, " + metres(wall.length));
    w.line(w.px(line->a), w.px(line->b), kWallColour, wall_px, " stroke-linecap=\"square\"");
    w.out() << "</g>\n";
  }
  w.out() << "</g>\n";
}

/// The span of an opening of `width` centred at `c`, on its host wall: pixel end points.
std::pair<Vector2d, Vector2d> spanOnWall(const SvgWriter& w, const WallLine& host,
                                         const Vector3d& c_world, double width,
                                         const SvgProjection& pr) {
  const Vector2d c = host.onLine(pr.horizontal(c_world));
  return {w.px(c - host.t * width / 2), w.px(c + host.t * width / 2)};
}

void drawWindows(SvgWriter& w, const SceneGraph& g, const SvgProjection& pr, double wall_px) {
  w.out() << "<g id=\"windows\">\n";
  for (const SgWindow& n : g.windows) {
    const auto host = hostLine(g, n.wall, pr);
    if (!host || !(n.width > 0)) continue;
    const auto [a, b] = spanOnWall(w, *host, n.centroid, n.width, pr);
    const auto t = unitOrNone(b - a);
    if (!t) continue;
    const Vector2d m = Vector2d(-t->y(), t->x()) * (wall_px * 0.28);
    w.out() << "<g id=\"" << escapeXml(n.id) << "\" class=\"window\">\n"
            << title(n.id, "window, " + metres(n.width) + " wide, wall " + n.wall);
    w.band(a, b, wall_px + 1, std::string("fill=\"") + kWindowFill + "\" stroke=\"none\"");
    w.line(a + m, b + m, kWindowLine, 1.6);
    w.line(a - m, b - m, kWindowLine, 1.6);
    w.out() << "</g>\n";
  }
  w.out() << "</g>\n";
}

void drawPassages(SvgWriter& w, const SceneGraph& g, const SvgProjection& pr, double wall_px) {
  w.out() << "<g id=\"passages\">\n";
  for (const SgPassage& q : g.passages) {
    const auto host = hostLine(g, q.wall, pr);
    if (!host || !(q.width > 0)) continue;
    const auto [a, b] = spanOnWall(w, *host, q.centroid, q.width, pr);
    const auto t = unitOrNone(b - a);
    if (!t) continue;
    const Vector2d m = Vector2d(-t->y(), t->x()) * (wall_px / 2 + 4);
    const char* colour = passageColour(q);
    w.out() << "<g id=\"" << escapeXml(q.id) << "\" class=\"passage passage-" << passageKind(q)
            << (q.traversable ? "" : " passage-blocked") << "\">\n"
            << title(q.id, passageKind(q) + (q.traversable ? "" : ", not traversable") + ", " +
                               metres(q.width) + " wide, wall " + q.wall +
                               (q.door ? ", door " + *q.door : ""));
    w.band(a, b, wall_px + 2, "fill=\"#ffffff\" stroke=\"none\"");  // the gap in the wall
    w.line(a, b, colour, 2, thresholdDash(passageKind(q)));
    w.line(a + m, a - m, colour, 3.5, " stroke-linecap=\"round\"");  // jambs
    w.line(b + m, b - m, colour, 3.5, " stroke-linecap=\"round\"");
    w.out() << "</g>\n";
  }
  w.out() << "</g>\n";
}

void drawDoors(SvgWriter& w, const SceneGraph& g, const SvgProjection& pr, double wall_px) {
  w.out() << "<g id=\"doors\">\n";
  for (const SgDoor& d : g.doors) {
    if (!(d.width > 0)) continue;
    const std::string what = "door " + std::string(toString(d.state)) + ", " + metres(d.width) +
                             " wide" + (d.wall.empty() ? "" : ", wall " + d.wall);
    if (d.state == DoorState::kClosed) {
      const auto host = hostLine(g, d.wall, pr);
      std::pair<Vector2d, Vector2d> span;
      if (host) {
        span = spanOnWall(w, *host, d.centroid, d.width, pr);
      } else {  // no host: along its own plane
        const auto dir = inPlaneDirection(d.plane, pr);
        const Vector2d c = pr.horizontal(d.centroid);
        if (!dir || !finite(c)) continue;
        span = {w.px(c - *dir * d.width / 2), w.px(c + *dir * d.width / 2)};
      }
      w.out() << "<g id=\"" << escapeXml(d.id) << "\" class=\"door door-closed\">\n"
              << title(d.id, what);
      w.band(span.first, span.second, std::max(wall_px * 0.75, 5.0),
             std::string("fill=\"") + kClosedDoorFill + "\" stroke=\"" + kClosedDoorEdge +
                 "\" stroke-width=\"1\"");
      w.out() << "</g>\n";
      continue;
    }
    const auto leaf = openLeaf(g, d, pr);
    if (!leaf) continue;
    const Vector2d hinge = w.px(leaf->hinge), free = w.px(leaf->free);
    w.out() << "<g id=\"" << escapeXml(d.id) << "\" class=\"door door-open\">\n"
            << title(d.id, what);
    if (leaf->closed) {  // the swing: a dashed arc about the hinge from shut to open
      const Vector2d shut = w.px(*leaf->closed);
      const Vector2d u = shut - hinge, v = free - hinge;
      const bool sweep = u.x() * v.y() - u.y() * v.x() > 0;  // SVG angles grow towards +y (down)
      const double r = d.width * pr.scale;
      w.out() << "<path d=\"M";
      w.pt(shut);
      w.out() << " A" << r << ',' << r << " 0 0," << (sweep ? 1 : 0) << ' ';
      w.pt(free);
      w.out() << "\" fill=\"none\" stroke=\"" << kOpenDoorColour
              << "\" stroke-width=\"1.3\" stroke-dasharray=\"5,4\"/>\n";
    }
    w.line(hinge, free, kOpenDoorColour, 4, " stroke-linecap=\"round\"");
    w.circle(hinge, 3, std::string("fill=\"") + kOpenDoorColour + "\"");
    w.out() << "</g>\n";
  }
  w.out() << "</g>\n";
}

void labelOpenings(SvgWriter& w, const SceneGraph& g, const SvgProjection& pr, double wall_px) {
  const auto on = [&](const std::string& id, const std::string& wall, const Vector3d& c_world) {
    const auto host = hostLine(g, wall, pr);
    const Vector2d c = host ? host->onLine(pr.horizontal(c_world)) : pr.horizontal(c_world);
    const Vector2d t_px = host ? Vector2d(host->t.x(), -host->t.y()) : Vector2d(1, 0);
    if (finite(c)) w.label(w.px(c), besideWall(t_px, wall_px, kLabelFontPx), id, kLabelFontPx);
  };
  // A passage filled by a door is named by both ids, so the door gets no label of its own.
  std::vector<std::string> named;
  for (const SgPassage& q : g.passages) {
    if (!hostLine(g, q.wall, pr)) continue;
    std::string text = q.id;
    if (q.door && g.findDoor(*q.door)) {
      text += " / " + *q.door;
      named.push_back(*q.door);
    }
    on(text, q.wall, q.centroid);
  }
  for (const SgDoor& d : g.doors) {
    if (std::find(named.begin(), named.end(), d.id) == named.end()) on(d.id, d.wall, d.centroid);
  }
  for (const SgWindow& n : g.windows) {
    if (hostLine(g, n.wall, pr)) on(n.id, n.wall, n.centroid);
  }
}

void drawTrajectory(SvgWriter& w, const SceneGraph& g, const SvgProjection& pr) {
  std::vector<Vector2d> px;
  for (const auto& k : g.keyframes) {
    const Vector2d p = pr.pixel(k.T_world_cam.translation());
    if (!finite(p)) continue;
    if (px.empty() || (p - px.back()).norm() >= 1.0)
      px.push_back(p);  // sub-pixel steps add nothing
  }
  if (px.empty()) return;
  w.out() << "<g id=\"trajectory\" class=\"trajectory\">\n"
          << title("trajectory", std::to_string(g.keyframes.size()) + " keyframes");
  if (px.size() >= 2) {
    w.out() << "<polyline points=\"";
    for (std::size_t i = 0; i < px.size(); ++i) {
      if (i) w.out() << ' ';
      w.pt(px[i]);
    }
    w.out() << "\" fill=\"none\" stroke=\"" << kTrajectoryColour
            << "\" stroke-width=\"1.4\" stroke-opacity=\"0.85\" stroke-linejoin=\"round\"/>\n";
  }
  w.circle(px.front(), 5,
           std::string("class=\"trajectory-start\" fill=\"") + kTrajectoryColour +
               "\" stroke=\"#ffffff\" stroke-width=\"1.5\"");
  w.out() << "</g>\n";
}

void arrowHead(SvgWriter& w, const Vector2d& tip, const Vector2d& dir, double size,
               const char* colour) {
  const Vector2d m(-dir.y(), dir.x());
  w.polygon({tip, tip - dir * size + m * size * 0.55, tip - dir * size - m * size * 0.55},
            std::string("fill=\"") + colour + "\" stroke=\"#ffffff\" stroke-width=\"1\"");
}

void drawRoute(SvgWriter& w, const SvgOptions& o, const SvgProjection& pr) {
  std::vector<Vector2d> px;
  for (const auto& p : o.route) {
    const Vector2d q = pr.pixel(p);
    if (finite(q) && (px.empty() || (q - px.back()).norm() >= 0.5)) px.push_back(q);
  }
  if (px.size() < 2) return;
  w.out() << "<g id=\"route\" class=\"route\">\n"
          << title("route", std::to_string(o.route.size()) + " points");
  w.out() << "<polyline points=\"";
  for (std::size_t i = 0; i < px.size(); ++i) {
    if (i) w.out() << ' ';
    w.pt(px[i]);
  }
  w.out() << "\" fill=\"none\" stroke=\"" << kRouteColour
          << "\" stroke-width=\"5\" stroke-opacity=\"0.9\" stroke-linejoin=\"round\" "
             "stroke-linecap=\"round\"/>\n";
  w.circle(px.front(), 7,
           std::string("fill=\"") + kRouteColour + "\" stroke=\"#ffffff\" stroke-width=\"2\"");
  arrowHead(w, px.back(), (px.back() - px[px.size() - 2]).normalized(), 18, kRouteColour);
  w.out() << "</g>\n";
}

// --- legend, scale bar, title ---------------------------------------------------------------

void legendSymbol(SvgWriter& w, const std::string& symbol, const Vector2d& at) {
  const double x = at.x(), y = at.y(), s = kLegendSymbolPx;
  const auto wallStubs = [&] {
    w.line({x, y}, {x + 8, y}, kWallColour, 8);
    w.line({x + s - 8, y}, {x + s, y}, kWallColour, 8);
  };
  const auto passage = [&](const char* colour, const std::string& kind) {
    wallStubs();
    w.line({x + 8, y}, {x + s - 8, y}, colour, 2, thresholdDash(kind));
    w.line({x + 8, y - 8}, {x + 8, y + 8}, colour, 3.5, " stroke-linecap=\"round\"");
    w.line({x + s - 8, y - 8}, {x + s - 8, y + 8}, colour, 3.5, " stroke-linecap=\"round\"");
  };
  if (symbol == "room") {
    w.out() << "<rect x=\"" << x << "\" y=\"" << y - 8 << "\" width=\"" << s
            << "\" height=\"16\" fill=\"" << kRoomPalette[0] << "\" fill-opacity=\"0.6\" stroke=\""
            << kRoomPalette[0] << "\"/>\n";
  } else if (symbol == "wall") {
    w.line({x, y}, {x + s, y}, kWallColour, 8);
  } else if (symbol == "window") {
    wallStubs();
    w.band({x + 8, y}, {x + s - 8, y}, 9,
           std::string("fill=\"") + kWindowFill + "\" stroke=\"none\"");
    w.line({x + 8, y - 2.5}, {x + s - 8, y - 2.5}, kWindowLine, 1.6);
    w.line({x + 8, y + 2.5}, {x + s - 8, y + 2.5}, kWindowLine, 1.6);
  } else if (symbol == "doorway") {
    passage(kDoorwayColour, "doorway");
  } else if (symbol == "archway") {
    passage(kArchwayColour, "archway");
  } else if (symbol == "unknown") {
    passage(kUnknownColour, "unknown");
  } else if (symbol == "blocked") {
    passage(kBlockedColour, "doorway");
  } else if (symbol == "door-closed") {
    wallStubs();
    w.band({x + 8, y}, {x + s - 8, y}, 6,
           std::string("fill=\"") + kClosedDoorFill + "\" stroke=\"" + kClosedDoorEdge +
               "\" stroke-width=\"1\"");
  } else if (symbol == "door-open") {  // a wall stub, the leaf standing open, the swing
    const double r = 16;
    const Vector2d hinge(x + 10, y + 8), shut = hinge + Vector2d(r, 0),
                                         free = hinge - Vector2d(0, r);
    w.line({x, y + 8}, hinge, kWallColour, 6);
    w.line(shut, {x + s, y + 8}, kWallColour, 6);
    w.out() << "<path d=\"M";
    w.pt(shut);
    w.out() << " A" << r << ',' << r << " 0 0,0 ";
    w.pt(free);
    w.out() << "\" fill=\"none\" stroke=\"" << kOpenDoorColour
            << "\" stroke-width=\"1.3\" stroke-dasharray=\"4,3\"/>\n";
    w.line(hinge, free, kOpenDoorColour, 4, " stroke-linecap=\"round\"");
  } else if (symbol == "trajectory") {
    w.out() << "<polyline points=\"" << x + 4 << ',' << y + 3 << ' ' << x + 14 << ',' << y - 5
            << ' ' << x + 24 << ',' << y + 4 << ' ' << x + s << ',' << y - 4
            << "\" fill=\"none\" stroke=\"" << kTrajectoryColour << "\" stroke-width=\"1.4\"/>\n";
    w.circle(
        {x + 4, y + 3}, 5,
        std::string("fill=\"") + kTrajectoryColour + "\" stroke=\"#ffffff\" stroke-width=\"1.5\"");
  } else if (symbol == "route") {
    w.line({x + 4, y}, {x + s - 10, y}, kRouteColour, 5, " stroke-linecap=\"round\"");
    w.circle({x + 4, y}, 5, std::string("fill=\"") + kRouteColour + "\"");
    arrowHead(w, {x + s, y}, {1, 0}, 14, kRouteColour);
  }
}

void drawLegend(SvgWriter& w, const Layout& lay) {
  const SvgProjection& pr = lay.projection;
  w.out() << "<g id=\"legend\" class=\"legend\">\n";
  if (!lay.legend.empty()) {
    const Vector2d size = lay.legend_max - lay.legend_min;
    w.out() << "<rect x=\"" << lay.legend_min.x() << "\" y=\"" << lay.legend_min.y()
            << "\" width=\"" << size.x() << "\" height=\"" << size.y()
            << "\" rx=\"6\" fill=\"#ffffff\" stroke=\"#bdbdbd\"/>\n";
  }
  for (const auto& placed : lay.legend) {
    legendSymbol(w, placed.item.symbol, placed.at);
    w.text({placed.at.x() + kLegendSymbolPx + 8, placed.at.y()}, placed.item.text, kLabelFontPx,
           false, "start");
  }
  w.out() << "</g>\n";

  // Scale bar: metre cells alternating dark and white, labelled 0, 1 and the full length.
  const double s = pr.scale, m = lay.scale_bar_m;
  const Vector2d o = lay.scale_bar_at;
  w.out() << "<g id=\"scale-bar\" class=\"scale-bar\">\n";
  const int cells = m <= 5 ? static_cast<int>(m) : 5;
  const double cell_px = m * s / cells;
  for (int i = 0; i < cells; ++i) {
    w.out() << "<rect x=\"" << o.x() + i * cell_px << "\" y=\"" << o.y() << "\" width=\"" << cell_px
            << "\" height=\"8\" fill=\"" << (i % 2 ? "#ffffff" : kWallColour) << "\" stroke=\""
            << kWallColour << "\" stroke-width=\"1\"/>\n";
  }
  const auto tick = [&](double metres_at, const std::string& text) {
    w.text({o.x() + metres_at * s, o.y() + 22}, text, kLabelFontPx);
  };
  tick(0, "0");
  std::ostringstream full;
  full << m << " m";
  if (cells == static_cast<int>(m) && m > 1) tick(1, "1");
  tick(m, full.str());
  // Axes: which world directions the page's right and up are.
  const auto name = [](const Vector3d& v) -> std::string {
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      if (std::abs(v[i]) > 0.996) return std::string(v[i] < 0 ? "-" : "") + axes[i];
    }
    return "";
  };
  const Vector2d a(o.x() + m * s + 52, o.y() + 18);
  w.line(a, a + Vector2d(26, 0), kTextColour, 1.5);
  w.line(a, a - Vector2d(0, 26), kTextColour, 1.5);
  arrowHead(w, a + Vector2d(30, 0), {1, 0}, 8, kTextColour);
  arrowHead(w, a - Vector2d(0, 30), {0, -1}, 8, kTextColour);
  w.text(a + Vector2d(38, 0), name(pr.right), 11, false, "start");
  w.text(a - Vector2d(0, 38), name(pr.forward), 11);
  w.out() << "</g>\n";
}

void drawHeader(SvgWriter& w, const SceneGraph& g, const SvgOptions& o, const SvgProjection& pr) {
  w.text({16, 22}, o.title, 18, true, "start");
  const auto count = [](std::size_t n, const std::string& what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
  };
  std::ostringstream line;
  line.imbue(std::locale::classic());
  line << "top view  |  " << count(g.rooms.size(), "room") << ", " << count(g.walls.size(), "wall")
       << ", " << count(g.doors.size(), "door") << ", " << count(g.passages.size(), "passage")
       << ", " << count(g.windows.size(), "window") << ", " << count(g.keyframes.size(), "keyframe")
       << "  |  " << std::fixed << std::setprecision(0) << pr.scale << " px per m";
  w.text({16, 46}, line.str(), kLabelFontPx, false, "start", "#555555");
}

}  // namespace

Eigen::Vector3d floorPlanUp(const SceneGraph& graph) { return graph.up(); }

SvgProjection makeSvgProjection(const SceneGraph& graph, const SvgOptions& options) {
  return layoutPage(graph, options).projection;
}

std::string floorPlanSvg(const SceneGraph& graph, const SvgOptions& options) {
  const Layout lay = layoutPage(graph, options);
  const SvgProjection& pr = lay.projection;
  // Walls are drawn at least 3 px thick so they stay visible on a large building.
  const double wall_px = std::max(options.wall_thickness * pr.scale, 3.0);
  SvgWriter w(pr);
  w.out() << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << pr.width_px << "\" height=\""
          << pr.height_px << "\" viewBox=\"0 0 " << pr.width_px << ' ' << pr.height_px << "\">\n"
          << "<title>" << escapeXml(options.title) << "</title>\n"
          << "<rect x=\"0\" y=\"0\" width=\"" << pr.width_px << "\" height=\"" << pr.height_px
          << "\" fill=\"#ffffff\" stroke=\"none\"/>\n";
  drawRooms(w, graph);
  drawWalls(w, graph, pr, wall_px);
  drawWindows(w, graph, pr, wall_px);
  drawPassages(w, graph, pr, wall_px);
  drawDoors(w, graph, pr, wall_px);
  if (options.trajectory) drawTrajectory(w, graph, pr);
  drawRoute(w, options, pr);
  // Labels last, so nothing covers them; rooms first, so openings move around them.
  w.out() << "<g id=\"labels\">\n";
  if (options.trajectory && !graph.keyframes.empty()) {
    w.avoid(pr.pixel(graph.keyframes.front().T_world_cam.translation()), 7);
  }
  if (options.route.size() >= 2) {
    w.avoid(pr.pixel(options.route.front()), 9);
    w.avoid(pr.pixel(options.route.back()), 12);
  }
  labelRooms(w, graph);
  if (options.label_openings) labelOpenings(w, graph, pr, wall_px);
  w.out() << "</g>\n";
  if (options.legend) drawLegend(w, lay);
  drawHeader(w, graph, options, pr);
  w.out() << "</svg>\n";
  return w.out().str();
}

void writeFloorPlanSvg(const std::filesystem::path& path, const SceneGraph& graph,
                       const SvgOptions& options) {
  writeTextAtomically(path, floorPlanSvg(graph, options));
}

}  // namespace lintel::io
