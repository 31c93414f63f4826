// lintel bim ...: building models (IFC). `bim info` describes what Lintel reads from a model.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "lintel/bim/building_model.hpp"
#include "lintel/bim/ifc_export.hpp"
#include "lintel/bim/ifc_import.hpp"
#include "lintel/bim/model_check.hpp"
#include "lintel/bim/storey_plan.hpp"
#include "lintel/io/atomic_write.hpp"
#include "lintel/io/scene_graph_json.hpp"
#include "lintel/sim/floorplan.hpp"
#include "lintel/sim/floorplan_json.hpp"

namespace lintel::cli {
namespace {

struct BimInfoArgs {
  std::string ifc;
  bool json = false;
};

std::string spaceName(const bim::BuildingModel& m, const std::optional<std::size_t>& space) {
  return space ? m.spaces[*space].label() : std::string("outside");
}

std::size_t countKind(const bim::BuildingModel& m, std::size_t storey, bim::BimOpeningKind kind) {
  std::size_t n = 0;
  for (const auto& o : m.openings) n += o.storey == storey && o.kind == kind;
  return n;
}

std::size_t spacesOn(const bim::BuildingModel& m, std::size_t storey) {
  std::size_t n = 0;
  for (const auto& s : m.spaces) n += s.storey == storey;
  return n;
}

std::size_t wallsOn(const bim::BuildingModel& m, std::size_t storey) {
  std::size_t n = 0;
  for (const auto& w : m.walls) n += bim::standsOn(m, w, storey);
  return n;
}

void printInfo(const bim::BuildingModel& m) {
  std::printf("model        %s (%s, length unit %g m)\n", m.file.c_str(), m.schema.c_str(),
              m.length_unit_m);
  for (std::size_t s = 0; s < m.storeys.size(); ++s) {
    std::printf("storey       '%s' at %.2f m: %zu walls, %zu doors, %zu doorways, %zu windows, "
                "%zu spaces\n",
                m.storeys[s].name.c_str(), m.storeys[s].elevation, wallsOn(m, s),
                countKind(m, s, bim::BimOpeningKind::kDoor),
                countKind(m, s, bim::BimOpeningKind::kDoorway),
                countKind(m, s, bim::BimOpeningKind::kWindow), spacesOn(m, s));
  }
  for (const auto& o : m.openings) {
    if (!o.isPassageKind()) continue;
    const std::string leaf = o.leaf_width > 0 ? " leaf " + std::to_string(o.leaf_width).substr(0, 5) +
                                                    " x " + std::to_string(o.leaf_height).substr(0, 5)
                                              : std::string();
    std::printf("%-12s '%s' %s: hole %.3f x %.3f m%s, '%s' <-> '%s'%s\n",
                std::string(bim::openingKindName(o.kind)).c_str(),
                m.storeys[o.storey].name.c_str(), o.name.c_str(), o.width, o.height, leaf.c_str(),
                spaceName(m, o.space_minus).c_str(), spaceName(m, o.space_plus).c_str(),
                o.joinsSpaces() ? "" : " (joins no two spaces: not a passage)");
  }
  for (const auto& s : m.spaces) {
    std::printf("space        '%s' %s '%s': %.2f m2\n", m.storeys[s.storey].name.c_str(),
                s.name.c_str(), s.long_name.c_str(), sim::polygonArea(s.footprint));
  }
  for (const auto& note : m.notes) std::printf("note         %s\n", note.c_str());
}

nlohmann::json toJson(const bim::BuildingModel& m) {
  nlohmann::json j = {{"file", m.file}, {"schema", m.schema}, {"length_unit_m", m.length_unit_m}};
  auto& storeys = j["storeys"] = nlohmann::json::array();
  for (const auto& s : m.storeys) {
    storeys.push_back({{"id", s.id}, {"name", s.name}, {"elevation", s.elevation}});
  }
  auto& walls = j["walls"] = nlohmann::json::array();
  for (const auto& w : m.walls) {
    walls.push_back({{"id", w.id}, {"name", w.name}, {"storey", m.storeys[w.storey].name},
                     {"start", {w.start.x(), w.start.y()}}, {"end", {w.end.x(), w.end.y()}},
                     {"thickness", w.thickness}, {"bottom", w.bottom}, {"top", w.top}});
  }
  auto& openings = j["openings"] = nlohmann::json::array();
  auto space_id = [&](const std::optional<std::size_t>& s) {
    return s ? nlohmann::json(m.spaces[*s].id) : nlohmann::json(nullptr);
  };
  for (const auto& o : m.openings) {
    openings.push_back({{"id", o.id}, {"name", o.name}, {"kind", bim::openingKindName(o.kind)},
                        {"storey", m.storeys[o.storey].name}, {"wall", m.walls[o.wall].id},
                        {"offset", o.offset}, {"width", o.width}, {"bottom", o.bottom},
                        {"height", o.height}, {"leaf_width", o.leaf_width},
                        {"leaf_height", o.leaf_height}, {"space_minus", space_id(o.space_minus)},
                        {"space_plus", space_id(o.space_plus)}, {"passage", o.joinsSpaces()}});
  }
  auto& spaces = j["spaces"] = nlohmann::json::array();
  for (const auto& s : m.spaces) {
    nlohmann::json ring = nlohmann::json::array();
    for (const auto& p : s.footprint) ring.push_back({p.x(), p.y()});
    spaces.push_back({{"id", s.id}, {"name", s.name}, {"long_name", s.long_name},
                      {"storey", m.storeys[s.storey].name}, {"floor", s.floor},
                      {"area", sim::polygonArea(s.footprint)}, {"footprint", ring}});
  }
  j["notes"] = m.notes;
  return j;
}

void addBimInfo(CLI::App& bim) {
  auto args = std::make_shared<BimInfoArgs>();
  CLI::App* cmd = bim.add_subcommand(
      "info", "What Lintel reads from an IFC model: storeys, walls, doors, spaces, connectivity");
  cmd->add_option("ifc", args->ifc, "IFC2X3 or IFC4 STEP file")->required();
  cmd->add_flag("--json", args->json, "Print the model as JSON");
  cmd->callback([args] {
    const bim::BuildingModel model = bim::importIfc(args->ifc);
    if (args->json) {
      std::printf("%s\n", toJson(model).dump(2).c_str());
    } else {
      printInfo(model);
    }
  });
}

struct BimPlanArgs {
  std::string ifc;
  std::string storey;
  std::uint64_t seed = 1;
  std::string out;
};

void addBimPlan(CLI::App& bim) {
  auto args = std::make_shared<BimPlanArgs>();
  CLI::App* cmd = bim.add_subcommand(
      "plan", "Write one storey as the simulator's floor plan (what simulate --ifc walks)");
  cmd->add_option("ifc", args->ifc, "IFC2X3 or IFC4 STEP file")->required();
  cmd->add_option("--storey", args->storey, "The storey's name (default: the most doors)");
  cmd->add_option("--seed", args->seed, "Seed of the door leaves (open or closed)")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "The floor-plan JSON to write (docs/floorplan.md)")
      ->required();
  cmd->callback([args] {
    const bim::BuildingModel model = bim::importIfc(args->ifc);
    const std::size_t storey = bim::chosenStorey(model, args->storey);
    const bim::StoreyPlan plan = bim::storeyPlan(model, storey, args->seed);
    sim::writeFloorPlan(args->out, plan.plan);
    std::printf("bim plan: storey '%s': %zu walls, %zu openings, %zu rooms -> %s\n",
                model.storeys[storey].name.c_str(), plan.plan.walls.size(),
                plan.plan.openings.size(), plan.plan.rooms.size(), args->out.c_str());
    for (const auto& note : plan.notes) std::printf("note: %s\n", note.c_str());
  });
}

struct BimCheckArgs {
  std::string scene_graph;
  std::string ifc;
  std::string storey;
  std::string align = "auto";
  std::string out;
};

void printCheck(const bim::CheckReport& r, const bim::BuildingModel& model) {
  const auto& a = r.alignment;
  std::printf("alignment    %s: yaw %.2f deg, translation (%.3f, %.3f) m, residual %.3f m over "
              "%d of %d walls\n",
              a.automatic ? "automatic" : "given", a.yaw * 180 / M_PI, a.translation.x(),
              a.translation.y(), a.residual_m, a.inlier_walls, a.map_walls);
  using S = bim::CheckStatus;
  std::printf("openings     %zu matched, %zu misaligned, %zu missing, %zu unexpected, %zu not "
              "observed\n",
              r.count(S::kMatched), r.count(S::kMisaligned), r.count(S::kMissing),
              r.count(S::kUnexpected), r.count(S::kUnobserved));
  std::printf("walls        %zu matched, %zu deviating, %zu missing, %zu unexpected, %zu not "
              "observed\n",
              r.count(S::kMatched, true), r.count(S::kMisaligned, true),
              r.count(S::kMissing, true), r.count(S::kUnexpected, true),
              r.count(S::kUnobserved, true));
  for (const auto& o : r.openings) {
    if (o.status == S::kMatched || o.status == S::kUnobserved) continue;
    const std::string name = o.model ? model.openings[*o.model].name : std::string("-");
    std::printf("%-12s %s%s%s\n", std::string(bim::checkStatusName(o.status)).c_str(),
                name.c_str(), o.detected.empty() ? "" : (" / " + o.detected).c_str(),
                o.model && !o.detected.empty()
                    ? (" offset " + std::to_string(o.offset).substr(0, 5) + " m").c_str()
                    : "");
  }
  for (const auto& w : r.walls) {
    if (w.status != S::kMisaligned && w.status != S::kMissing) continue;
    std::printf("%-12s wall %s%s\n", std::string(bim::checkStatusName(w.status, true)).c_str(),
                model.walls[*w.model].name.c_str(),
                w.detected.empty() ? ""
                                   : (" offset " + std::to_string(w.offset).substr(0, 5) + " m")
                                         .c_str());
  }
}

void addBimCheck(CLI::App& bim) {
  auto args = std::make_shared<BimCheckArgs>();
  CLI::App* cmd = bim.add_subcommand(
      "check", "As planned against as built: a map's passages and walls against an IFC model");
  cmd->add_option("scene_graph", args->scene_graph, "scene_graph.json from lintel map")
      ->required();
  cmd->add_option("--ifc", args->ifc, "IFC2X3 or IFC4 STEP file")->required();
  cmd->add_option("--storey", args->storey, "The storey's name (default: the most doors)");
  cmd->add_option("--align", args->align,
                  "auto (from the walls) or a JSON file with T_model_map (4 x 4, map to model)")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Folder for bim_check.json and bim_check.svg");
  cmd->callback([args] {
    const SceneGraph map = io::readSceneGraph(args->scene_graph);
    const bim::BuildingModel model = bim::importIfc(args->ifc);
    const std::size_t storey = bim::chosenStorey(model, args->storey);
    const bim::PlanAlignment alignment = args->align == "auto"
                                             ? bim::alignToModel(map, model, storey)
                                             : bim::readAlignment(args->align);
    const bim::CheckReport report = bim::checkMap(map, model, storey, alignment);
    printCheck(report, model);
    if (!args->out.empty()) {
      const std::filesystem::path out(args->out);
      io::writeTextAtomically(out / "bim_check.json",
                              bim::checkReportToJson(report, model).dump(2) + "\n");
      io::writeTextAtomically(out / "bim_check.svg", bim::checkReportSvg(report, model, map));
      std::printf("wrote        %s, %s\n", (out / "bim_check.json").c_str(),
                  (out / "bim_check.svg").c_str());
    }
  });
}

void addBimExport(CLI::App& bim) {
  auto scene_graph = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = bim.add_subcommand(
      "export", "Write a map's walls, doors, openings and windows as an IFC4 model");
  cmd->add_option("scene_graph", *scene_graph, "scene_graph.json from lintel map")->required();
  cmd->add_option("--out", *out, "The IFC file to write (e.g. asbuilt.ifc)")->required();
  cmd->callback([scene_graph, out] {
    const SceneGraph map = io::readSceneGraph(*scene_graph);
    const std::string name = std::filesystem::path(*out).stem().string();
    io::writeTextAtomically(*out, bim::exportIfc(map, name));
    // Read back what was written, as a BIM tool would: the counts say it is whole.
    const bim::BuildingModel check = bim::importIfc(*out);
    std::size_t doors = 0;
    for (const auto& o : check.openings) doors += o.kind == bim::BimOpeningKind::kDoor;
    std::printf("bim export: %zu walls, %zu openings (%zu doors) -> %s\n", check.walls.size(),
                check.openings.size(), doors, out->c_str());
  });
}

}  // namespace

void addBimCommand(CLI::App& app) {
  CLI::App* bim = app.add_subcommand("bim", "Building models (IFC): read, check a map against");
  bim->require_subcommand(1);
  addBimInfo(*bim);
  addBimPlan(*bim);
  addBimCheck(*bim);
  addBimExport(*bim);
}

}  // namespace lintel::cli
