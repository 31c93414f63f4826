#pragma once
// Lintel's one configuration: an options struct per stage, gathered here, above the stages (io
// only knows how to read, dump and document option sections: io/options_yaml.hpp). Every field
// has its default in its struct and a line of documentation in its visit() function, from which
// `lintel config --dump` and docs/config.md are generated.
#include <filesystem>
#include <string>
#include <vector>

#include "lintel/io/dataset_options.hpp"
#include "lintel/io/options_yaml.hpp"
#include "lintel/mapping/mapping_options.hpp"
#include "lintel/passages/passage_options.hpp"
#include "lintel/perception/perception_options.hpp"
#include "lintel/sim/sim_options.hpp"
#include "lintel/topology/room_options.hpp"
#include "lintel/tracking/tracking_options.hpp"

namespace lintel::pipeline {

struct Config {
  io::DatasetOptions dataset;
  perception::PerceptionOptions perception;
  mapping::MappingOptions mapping;
  passages::PassageOptions passages;
  topology::RoomOptions rooms;
  tracking::TrackingOptions tracking;
  sim::CameraOptions camera;
  sim::WalkOptions walk;
  sim::SensorOptions sensor;
  sim::SegmentationOptions segmentation;

  /// Every section, in the order of the dump and the reference; each refers to this config.
  std::vector<io::OptionSection> sections();
};

/// Reads a config YAML over the defaults. Unknown sections or keys, wrong types and invalid
/// values are ConfigErrors naming file, line and the full key (e.g. `dataset.tum_depth_scale`).
Config loadConfig(const std::filesystem::path& file);

/// The configuration as commented YAML that loadConfig reads back.
std::string dumpConfigYaml(const Config& config);

/// The reference of every key (Markdown), the body of docs/config.md.
std::string configMarkdown();

}  // namespace lintel::pipeline
