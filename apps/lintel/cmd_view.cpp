// lintel view SCENE_GRAPH.json [-o map.html] [--ply walls.ply] [--trajectory trajectory.txt]:
// one self-contained HTML page that shows the map in 3D in any current browser (docs/viewer.md).
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "lintel/core/error.hpp"
#include "lintel/io/atomic_write.hpp"
#include "lintel/io/scene_graph_json.hpp"
#include "lintel/view/scene_view.hpp"
#include "viewer_page.hpp"

namespace lintel::cli {

namespace fs = std::filesystem;

void addViewCommand(CLI::App& app) {
  struct Args {
    std::string scene_graph, out, ply, trajectory;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "view", "Write a 3D view of a scene graph: one HTML page that opens from disk in a browser");
  cmd->add_option("SCENE_GRAPH", args->scene_graph, "scene_graph.json from lintel map")->required();
  cmd->add_option("-o,--out", args->out, "The page to write (default: map.html beside SCENE_GRAPH)");
  cmd->add_option("--ply", args->ply, "Draw these support points too (walls.ply of lintel map)");
  cmd->add_option("--trajectory", args->trajectory,
                  "Draw this TUM trajectory (trajectory.txt; default: the keyframes)");
  cmd->callback([args] {
    const std::string_view page_template = viewerPageTemplate();
    if (page_template.empty()) {
      throw ConfigError(
          "this lintel was built without the 3D viewer: with node and npm on the machine, run "
          "scripts/setup (it runs npm ci in viewer/ and builds again; not with "
          "-DLINTEL_BUILD_VIEWER=OFF); docs/viewer.md");
    }
    // Every input is read before the page is written, so a bad one leaves no page behind.
    const SceneGraph graph = io::readSceneGraph(args->scene_graph);
    view::ViewInputs inputs;
    // Its folder and name: enough to tell maps apart, without the whole path in a page people
    // pass around.
    const fs::path file(args->scene_graph);
    inputs.title = (file.parent_path().filename() / file.filename()).string();
    if (!args->ply.empty()) inputs.points = io::readPly(args->ply);
    if (!args->trajectory.empty()) inputs.trajectory = io::readTumTrajectory(args->trajectory);
    const nlohmann::json data = view::viewData(graph, inputs);
    const fs::path out =
        args->out.empty() ? fs::path(args->scene_graph).parent_path() / "map.html" : fs::path(args->out);
    io::writeTextAtomically(out, view::viewPage(page_template, data));
    std::printf("view: wrote %s (%zu walls, %zu doors, %zu passages, %zu rooms, %zu keyframes; %zu routes)\n",
                out.string().c_str(), graph.walls.size(), graph.doors.size(), graph.passages.size(),
                graph.rooms.size(), graph.keyframes.size(), data.at("routes").size());
  });
}

}  // namespace lintel::cli
