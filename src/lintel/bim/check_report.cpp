// The check report as JSON and as an SVG plan (docs/bim.md "Checking a map against the model").
#include <cmath>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "lintel/bim/model_check.hpp"

namespace lintel::bim {
namespace {

nlohmann::json point(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

nlohmann::json summary(const CheckReport& r, bool walls) {
  nlohmann::json j;
  for (CheckStatus s : {CheckStatus::kMatched, CheckStatus::kMisaligned, CheckStatus::kMissing,
                        CheckStatus::kUnexpected, CheckStatus::kUnobserved}) {
    j[std::string(checkStatusName(s, walls))] = r.count(s, walls);
  }
  return j;
}

// Plan coordinates to SVG pixels: y up in the plan, down on the page.
struct Page {
  double min_x = 0, max_y = 0, scale = 80, margin = 48;
  double x(double px) const { return margin + (px - min_x) * scale; }
  double y(double py) const { return margin + (max_y - py) * scale; }
  std::string at(const Eigen::Vector2d& p) const {
    std::ostringstream s;
    s << x(p.x()) << ',' << y(p.y());
    return s.str();
  }
};

const char* statusColour(CheckStatus s) {
  switch (s) {
    case CheckStatus::kMatched: return "#2e9d4a";
    case CheckStatus::kMisaligned: return "#f08c00";
    case CheckStatus::kMissing: return "#d62728";
    case CheckStatus::kUnexpected: return "#9b3fd1";
    case CheckStatus::kUnobserved: return "#b0b0b0";
  }
  return "#000";
}

}  // namespace

nlohmann::json checkReportToJson(const CheckReport& r, const BuildingModel& model) {
  const PlanAlignment& a = r.alignment;
  nlohmann::json T = nlohmann::json::array();
  const Eigen::Matrix4d M = a.matrix();
  for (int row = 0; row < 4; ++row) T.push_back({M(row, 0), M(row, 1), M(row, 2), M(row, 3)});
  nlohmann::json j = {
      {"format", "lintel-bim-check"},
      {"version", 1},
      {"model", r.model_file},
      {"storey", model.storeys[r.storey].name},
      {"alignment",
       {{"automatic", a.automatic},
        {"yaw_deg", a.yaw * 180 / std::numbers::pi},
        {"translation", point(a.translation)},
        {"T_model_map", T},
        {"residual_m", a.residual_m},
        {"inlier_walls", a.inlier_walls},
        {"map_walls", a.map_walls}}},
      {"summary", {{"openings", summary(r, false)}, {"walls", summary(r, true)}}}};
  auto& visited = j["visited_spaces"] = nlohmann::json::array();
  for (std::size_t s : r.visited_spaces) visited.push_back(model.spaces[s].id);
  auto& openings = j["openings"] = nlohmann::json::array();
  for (const auto& o : r.openings) {
    nlohmann::json e = {{"status", checkStatusName(o.status)}};
    if (o.model) {
      const BimOpening& m = model.openings[*o.model];
      e["model_id"] = m.id;
      e["name"] = m.name;
      e["kind"] = openingKindName(m.kind);
      e["model_at"] = point(o.model_at);
    }
    if (!o.detected.empty()) {
      e["detected"] = o.detected;
      e["detected_at"] = point(o.detected_at);
    }
    if (o.model && !o.detected.empty()) e["offset_m"] = o.offset;
    openings.push_back(e);
  }
  auto& walls = j["walls"] = nlohmann::json::array();
  for (const auto& w : r.walls) {
    nlohmann::json e = {{"status", checkStatusName(w.status, true)}, {"detected", w.detected}};
    if (w.model) {
      e["model_id"] = model.walls[*w.model].id;
      e["name"] = model.walls[*w.model].name;
      if (!w.detected.empty()) e["offset_m"] = w.offset, e["angle_deg"] = w.angle_deg;
    }
    walls.push_back(e);
  }
  return j;
}

std::string checkReportSvg(const CheckReport& r, const BuildingModel& model,
                           const SceneGraph& map) {
  // The page spans the storey's walls.
  double min_x = INFINITY, max_x = -INFINITY, min_y = INFINITY, max_y = -INFINITY;
  for (const auto& w : model.walls) {
    if (!standsOn(model, w, r.storey)) continue;
    for (const auto& p : {w.start, w.end}) {
      min_x = std::min(min_x, p.x()), max_x = std::max(max_x, p.x());
      min_y = std::min(min_y, p.y()), max_y = std::max(max_y, p.y());
    }
  }
  Page page{min_x, max_y};
  const double width = page.x(max_x) + page.margin, height = page.y(min_y) + page.margin + 70;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << width << ' ' << height << "\" font-family=\"sans-serif\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  // Spaces: the visited ones tinted.
  for (std::size_t i = 0; i < model.spaces.size(); ++i) {
    const BimSpace& sp = model.spaces[i];
    if (sp.storey != r.storey) continue;
    const bool visited =
        std::find(r.visited_spaces.begin(), r.visited_spaces.end(), i) != r.visited_spaces.end();
    s << "<polygon points=\"";
    for (const auto& p : sp.footprint) s << page.at(p) << ' ';
    s << "\" fill=\"" << (visited ? "#e8f1fb" : "#f4f4f4") << "\" stroke=\"none\"/>\n";
  }
  // Model walls as their outlines, coloured by finding.
  for (const auto& w : r.walls) {
    if (!w.model) continue;
    const BimWall& m = model.walls[*w.model];
    const Eigen::Vector2d h = m.normal() * m.thickness / 2;
    s << "<polygon points=\"" << page.at(m.start + h) << ' ' << page.at(m.end + h) << ' '
      << page.at(m.end - h) << ' ' << page.at(m.start - h) << "\" fill=\""
      << (w.status == CheckStatus::kMatched ? "#9a9a9a" : statusColour(w.status))
      << "\" fill-opacity=\"0.6\" stroke=\"#555\" stroke-width=\"0.5\"/>\n";
  }
  // The aligned map's walls: blue, unexpected ones purple.
  for (const auto& w : map.walls) {
    bool unexpected = false;
    for (const auto& c : r.walls) {
      unexpected |= !c.model && !c.detected.empty() && c.detected[0] == w.id;
    }
    const Eigen::Vector2d a = r.alignment.toModel(w.segment[0]), b = r.alignment.toModel(w.segment[1]);
    s << "<line x1=\"" << page.x(a.x()) << "\" y1=\"" << page.y(a.y()) << "\" x2=\"" << page.x(b.x())
      << "\" y2=\"" << page.y(b.y()) << "\" stroke=\"" << (unexpected ? "#9b3fd1" : "#1f5fbf")
      << "\" stroke-width=\"2.5\"/>\n";
  }
  // Openings: the model's as circles, detected ones without a model counterpart as squares, a
  // line from the planned to the detected place of a misaligned one.
  for (const auto& o : r.openings) {
    const char* colour = statusColour(o.status);
    if (o.model && !o.detected.empty()) {
      s << "<line x1=\"" << page.x(o.model_at.x()) << "\" y1=\"" << page.y(o.model_at.y())
        << "\" x2=\"" << page.x(o.detected_at.x()) << "\" y2=\"" << page.y(o.detected_at.y())
        << "\" stroke=\"" << colour << "\" stroke-width=\"2\"/>\n";
    }
    if (o.model) {
      s << "<circle cx=\"" << page.x(o.model_at.x()) << "\" cy=\"" << page.y(o.model_at.y())
        << "\" r=\"7\" fill=\"" << colour << "\" stroke=\"black\" stroke-width=\"0.8\"/>\n";
    } else {
      s << "<rect x=\"" << page.x(o.detected_at.x()) - 6 << "\" y=\"" << page.y(o.detected_at.y()) - 6
        << "\" width=\"12\" height=\"12\" fill=\"" << colour << "\"/>\n";
    }
  }
  // Title and legend.
  std::ostringstream title, counts;
  title.precision(3);
  title << "as planned vs as built: " << model.storeys[r.storey].name << " of " << r.model_file
        << " | alignment residual " << r.alignment.residual_m << " m";
  counts << "openings " << r.count(CheckStatus::kMatched) << " matched, " << r.count(CheckStatus::kMisaligned)
        << " misaligned, " << r.count(CheckStatus::kMissing) << " missing, "
        << r.count(CheckStatus::kUnexpected) << " unexpected | walls "
        << r.count(CheckStatus::kMatched, true) << " matched, "
        << r.count(CheckStatus::kMisaligned, true) << " deviating, "
        << r.count(CheckStatus::kMissing, true) << " missing, "
        << r.count(CheckStatus::kUnexpected, true) << " unexpected";
  s << "<text x=\"10\" y=\"16\" font-size=\"13\">" << title.str() << "</text>\n";
  s << "<text x=\"10\" y=\"32\" font-size=\"12\">" << counts.str() << "</text>\n";
  const double ly = height - 40;
  double lx = 10;
  auto legend = [&](const char* colour, const char* label, bool square) {
    if (square) {
      s << "<rect x=\"" << lx << "\" y=\"" << ly - 6 << "\" width=\"12\" height=\"12\" fill=\"" << colour << "\"/>";
    } else {
      s << "<circle cx=\"" << lx + 6 << "\" cy=\"" << ly << "\" r=\"6\" fill=\"" << colour << "\"/>";
    }
    s << "<text x=\"" << lx + 16 << "\" y=\"" << ly + 4 << "\" font-size=\"11\">" << label << "</text>\n";
    lx += 16 + 7.0 * std::string(label).size() + 14;
  };
  legend(statusColour(CheckStatus::kMatched), "matched", false);
  legend(statusColour(CheckStatus::kMisaligned), "misaligned / deviating wall", false);
  legend(statusColour(CheckStatus::kMissing), "missing", false);
  legend(statusColour(CheckStatus::kUnexpected), "unexpected (detected only)", true);
  legend(statusColour(CheckStatus::kUnobserved), "not observed", false);
  legend("#1f5fbf", "map walls (aligned)", true);
  s << "</svg>\n";
  return s.str();
}

}  // namespace lintel::bim
