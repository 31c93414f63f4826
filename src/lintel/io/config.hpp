#pragma once
// Lintel's one configuration: an options struct per stage, gathered here. YAML is parsed only in
// this layer. Every field has its default in its struct and a line of documentation in its
// visit() function, from which `lintel config --dump` and docs/config.md are generated.
#include <filesystem>
#include <string>

#include "lintel/io/dataset_options.hpp"
#include "lintel/mapping/mapping_options.hpp"
#include "lintel/passages/passage_options.hpp"
#include "lintel/perception/perception_options.hpp"
#include "lintel/sim/sim_options.hpp"
#include "lintel/topology/rooms.hpp"
#include "lintel/tracking/tracking_options.hpp"

namespace lintel::io {

struct Config {
  DatasetOptions dataset;
  perception::PerceptionOptions perception;
  mapping::MappingOptions mapping;
  passages::PassageOptions passages;
  topology::RoomOptions rooms;
  tracking::TrackingOptions tracking;
  sim::CameraOptions camera;
  sim::WalkOptions walk;
  sim::SensorOptions sensor;
  sim::SegmentationOptions segmentation;

  /// Calls v(section_key, section_title, options) for every section.
  template <typename Visitor>
  void visitSections(Visitor&& v) {
    v("dataset", "Reading datasets", dataset);
    v("perception", "Per-keyframe points and planes", perception);
    v("mapping", "Walls, grounds and doors", mapping);
    v("passages", "Passages: traversals, openings and their fusion (docs/passages.md)", passages);
    v("rooms", "Rooms and their connectivity (docs/topology.md)", rooms);
    v("tracking", "The RGB-D tracker (docs/tracking.md)", tracking);
    v("camera", "Simulated camera", camera);
    v("walk", "Simulated camera walks", walk);
    v("sensor", "Simulated depth and colour noise (Kinect v1-like)", sensor);
    v("segmentation", "Simulated segmentation imperfection (off by default)", segmentation);
  }
};

/// Reads a config YAML over the defaults. Unknown sections or keys, wrong types and invalid
/// values are ConfigErrors naming file, line and the full key (e.g. `dataset.tum_depth_scale`).
Config loadConfig(const std::filesystem::path& file);

/// The configuration as commented YAML that loadConfig reads back.
std::string dumpConfigYaml(const Config& config);

/// The reference of every key (Markdown), the body of docs/config.md.
std::string configMarkdown();

}  // namespace lintel::io
