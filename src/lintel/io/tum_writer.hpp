#pragma once
// Writes frames as a TUM RGB-D folder that io::openDataset reads back: rgb/, depth/ (16-bit,
// camera.depth_scale per metre), semantic/ with class_map.yaml and instance/ when frames carry
// labels and instance ids, rgb.txt, depth.txt, associations.txt, groundtruth.txt and
// camera.yaml (docs/datasets.md).
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>

#include "lintel/core/camera.hpp"
#include "lintel/io/frame_sink.hpp"

namespace lintel::io {

class TumFolderWriter final : public FrameSink {
 public:
  /// Creates the folders under `dir`; PNGs are compressed at zlib level `png_compression`.
  TumFolderWriter(std::filesystem::path dir, const CameraIntrinsics& camera,
                  int png_compression = 1);

  /// Writes the frame's PNGs, named by its timestamp; thread-safe.
  void write(const Frame& frame) override;
  /// Writes the lists, the trajectory of the posed frames, camera.yaml and the class map.
  void finish() override;

 private:
  struct Entry {
    double timestamp = 0;
    std::optional<Pose> T_world_cam;
  };

  std::filesystem::path dir_;
  CameraIntrinsics camera_;
  int png_compression_;
  std::mutex mutex_;
  std::map<std::size_t, Entry> frames_;  // by frame index
  bool labels_ = false;
};

}  // namespace lintel::io
