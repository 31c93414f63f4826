// lintel demo: the whole system on data it makes itself, so a new user sees it work at once.
#include <cstdio>

#include "commands.hpp"
#include "lintel/io/config.hpp"
#include "lintel/io/dataset_info.hpp"
#include "lintel/io/frame_source.hpp"
#include "lintel/sim/box_room.hpp"
#include "progress.hpp"

namespace lintel::cli {

void addDemoCommand(CLI::App& app) {
  struct Args {
    std::string out = "lintel_demo";
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("demo", "Generate a small sequence and run the pipeline on it");
  cmd->add_option("--out", args->out, "Output folder")->capture_default_str();
  cmd->add_flag("-q,--quiet", args->quiet, "No progress output");
  cmd->callback([args] {
    std::printf("demo: writing a synthetic box-room sequence to %s\n", args->out.c_str());
    sim::writeBoxRoomSequence(args->out);
    const io::Config config;
    const auto seq = io::openDataset(args->out, config.dataset);
    ProgressReporter progress("demo", args->quiet);
    const auto s = io::summarizeDataset(*seq, 0, std::ref(progress));
    std::printf("demo: read back %zu frames (%s, %d x %d), %.1f %% valid depth, median %.2f m, "
                "labels %s, poses %zu\n",
                s.frames, s.format.c_str(), s.intrinsics.width, s.intrinsics.height,
                100.0 * s.valid_fraction, s.depth_median, s.labels ? "yes" : "no", s.posed_frames);
  });
}

}  // namespace lintel::cli
