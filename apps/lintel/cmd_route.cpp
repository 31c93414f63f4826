// lintel route SCENE_GRAPH.json --from ROOM --to ROOM [--through-closed-doors] [--svg FILE]:
// the rooms and passages from one room to another, and a metric path through them.
#include <cstdio>

#include "commands.hpp"
#include "lintel/core/error.hpp"
#include "lintel/io/floorplan_svg.hpp"
#include "lintel/io/scene_graph_json.hpp"
#include "lintel/topology/route.hpp"

namespace lintel::cli {

namespace {

std::string describeRoom(const SceneGraph& g, const std::string& id) {
  const SgRoom& r = topology::findRoom(g, id);
  return r.id + " (" + (r.name.empty() ? std::string(toString(r.kind)) : r.name) + ")";
}

std::string describePassage(const SceneGraph& g, const std::string& id) {
  for (const auto& p : g.passages) {
    if (p.id == id)
      return p.id + " (" + std::string(toString(p.kind)) + (p.door ? ", door " + *p.door : "") +
             (p.traversable ? "" : ", closed") + ")";
  }
  return id;
}

}  // namespace

void addRouteCommand(CLI::App& app) {
  struct Args {
    std::string scene_graph, from, to, svg;
    topology::RouteOptions options;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("route", "Route between two rooms of a scene graph");
  cmd->add_option("SCENE_GRAPH", args->scene_graph, "scene_graph.json from lintel map")->required();
  cmd->add_option("--from", args->from, "Start room: id (r3) or name")->required();
  cmd->add_option("--to", args->to, "Goal room: id or name")->required();
  cmd->add_flag("--through-closed-doors", args->options.through_closed_doors,
                "Closed doors may be opened on the way");
  cmd->add_option("--svg", args->svg, "Draw the route on the floor plan, into this SVG file");
  cmd->callback([args] {
    const SceneGraph graph = io::readSceneGraph(args->scene_graph);
    if (graph.rooms.empty())
      throw DataError(args->scene_graph + ": the scene graph has no rooms to route between");
    const topology::Route route = topology::planRoute(graph, args->from, args->to, args->options);
    const std::string from = describeRoom(graph, args->from), to = describeRoom(graph, args->to);
    if (!route.found) {
      throw DataError("no route from " + from + " to " + to +
                      (route.exists_through_closed_doors
                           ? "; there is one through closed doors (--through-closed-doors)"
                           : ", not even through closed doors"));
    }
    std::printf("route: %s", describeRoom(graph, route.rooms.front()).c_str());
    for (std::size_t i = 0; i < route.passages.size(); ++i) {
      std::printf(" -> %s -> %s", describePassage(graph, route.passages[i]).c_str(),
                  describeRoom(graph, route.rooms[i + 1]).c_str());
    }
    std::printf("\nroute: %.2f m along the path (%zu points)%s\n", route.length, route.path.size(),
                route.closed_doors.empty() ? "" : ", through closed doors");
    if (!args->svg.empty()) {
      io::SvgOptions svg;
      char length[32];
      std::snprintf(length, sizeof length, "%.2f m", route.length);
      svg.title =
          "Route " + route.rooms.front() + " -> " + route.rooms.back() + " (" + length + ")";
      svg.route = route.path_world;
      io::writeFloorPlanSvg(args->svg, graph, svg);
    }
  });
}

}  // namespace lintel::cli
