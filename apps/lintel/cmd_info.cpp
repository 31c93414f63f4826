// lintel info DATASET: what a dataset holds, and whether Lintel reads it as expected.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "lintel/io/dataset_info.hpp"
#include "progress.hpp"

namespace lintel::cli {
namespace {

struct InfoArgs {
  CommonArgs common;
  DatasetArgs dataset;
  int sample = -1;
  bool json = false;
};

void printSummary(const DatasetArgs& dataset, const io::FileSequence& seq,
                  const io::DatasetSummary& s) {
  const auto& k = s.intrinsics;
  std::printf("dataset      %s\n", dataset.path.c_str());
  std::printf("format       %s\n", s.format.c_str());
  std::printf("frames       %zu (%.2f s)\n", s.frames, s.duration);
  std::printf("resolution   %d x %d\n", k.width, k.height);
  std::printf("intrinsics   fx %.3f  fy %.3f  cx %.3f  cy %.3f  depth scale %g per metre\n", k.fx,
              k.fy, k.cx, k.cy, k.depth_scale);
  std::printf("poses        %s (%zu of %zu frames)\n", s.posed_frames ? "present" : "none",
              s.posed_frames, s.frames);
  std::printf("labels       %s\n", s.labels ? "present" : "none");
  std::printf(
      "depth        %zu frames sampled: %.1f %% valid, min %.3f m, median %.3f m, max %.3f m\n",
      s.sampled_frames, 100.0 * s.valid_fraction, s.depth_min, s.depth_median, s.depth_max);
  std::printf("no depth     %zu sampled frames with no valid depth (skipped)\n",
              s.frames_without_depth);
  for (const auto& note : seq.index().notes) std::printf("note         %s\n", note.c_str());
}

void printJson(const DatasetArgs& dataset, const io::DatasetSummary& s) {
  const auto& k = s.intrinsics;
  nlohmann::json j = {
      {"dataset", dataset.path},
      {"format", s.format},
      {"frames", s.frames},
      {"duration_s", s.duration},
      {"width", k.width},
      {"height", k.height},
      {"intrinsics",
       {{"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy}, {"depth_scale", k.depth_scale}}},
      {"posed_frames", s.posed_frames},
      {"labels", s.labels},
      {"depth",
       {{"sampled_frames", s.sampled_frames},
        {"frames_without_depth", s.frames_without_depth},
        {"valid_fraction", s.valid_fraction},
        {"min_m", s.depth_min},
        {"median_m", s.depth_median},
        {"max_m", s.depth_max}}}};
  std::printf("%s\n", j.dump(2).c_str());
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd =
      app.add_subcommand("info", "Describe a dataset: format, frames, intrinsics, depth");
  args->dataset.add(*cmd);
  args->common.add(*cmd);
  cmd->add_option("--sample", args->sample,
                  "Frames read for depth statistics (0 = all; default dataset.info_sample_frames)")
      ->check(unsignedInteger());
  cmd->add_flag("--json", args->json, "Print the summary as JSON");
  cmd->callback([args] {
    const pipeline::Config config = args->common.loadConfig();
    const auto seq = args->dataset.open(config.dataset);
    const int sample = args->sample >= 0 ? args->sample : config.dataset.info_sample_frames;
    ProgressReporter progress("info", args->common.quiet || args->json);
    const io::DatasetSummary summary =
        io::summarizeDataset(*seq, static_cast<std::size_t>(sample), std::ref(progress));
    if (args->json) {
      printJson(args->dataset, summary);
    } else {
      printSummary(args->dataset, *seq, summary);
    }
  });
}

}  // namespace lintel::cli
