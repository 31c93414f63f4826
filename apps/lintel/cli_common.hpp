#pragma once
// Options shared by the subcommands, and how they turn into library arguments.
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "lintel/io/config.hpp"
#include "lintel/io/frame_source.hpp"

namespace lintel::cli {

/// --config FILE and --quiet.
struct CommonArgs {
  std::string config_file;
  bool quiet = false;

  void add(CLI::App& cmd);
  /// The defaults, or the file's values over them.
  io::Config loadConfig() const;
};

/// --labels, --class-map, --intrinsics: what the user brings over what lies beside the data.
struct DatasetArgs {
  std::string path;
  std::string labels_dir;
  std::string class_map;
  std::string intrinsics;

  void add(CLI::App& cmd);
  std::unique_ptr<io::FileSequence> open(const io::DatasetOptions& options) const;
};

}  // namespace lintel::cli
