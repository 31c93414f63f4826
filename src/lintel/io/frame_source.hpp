#pragma once
// The one interface behind which every dataset is read, frame by frame (never the whole sequence
// in memory), and the file-based implementation shared by the TUM and frame-folder readers.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lintel/core/camera.hpp"
#include "lintel/core/frame.hpp"
#include "lintel/io/class_map.hpp"
#include "lintel/io/dataset_options.hpp"
#include "lintel/io/image_io.hpp"

namespace lintel::io {

/// A sequence of RGB-D frames that can be read in any order.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// "tum", "frame-folder", ...
  virtual std::string format() const = 0;
  virtual std::size_t size() const = 0;
  virtual const CameraIntrinsics& intrinsics() const = 0;
  /// Number of frames that carry a camera-to-world pose.
  virtual std::size_t posedFrameCount() const = 0;
  virtual bool hasLabels() const = 0;
  /// Reads frame `index` from disk. Throws IoError / ParseError / DataError naming the file.
  virtual Frame read(std::size_t index) const = 0;

  bool hasPoses() const { return size() > 0 && posedFrameCount() == size(); }
};

/// The files of one frame.
struct FrameFiles {
  double timestamp = 0.0;
  std::string name;
  std::filesystem::path rgb;
  std::filesystem::path depth;
  std::filesystem::path labels;     ///< empty when the sequence has no labels
  std::filesystem::path instances;  ///< empty when the sequence has no instance images
  std::optional<Pose> T_world_cam;
};

/// What a format reader finds on disk: every frame's files, the intrinsics and the class map.
struct SequenceIndex {
  std::string format;
  std::filesystem::path root;
  CameraIntrinsics intrinsics;
  /// The file or option the intrinsics came from ("--intrinsics", a path); "" for the default.
  std::string intrinsics_source;
  DepthEncoding depth_encoding = DepthEncoding::kLinear;
  std::optional<ClassMap> class_map;  ///< set iff the frames have label images
  std::vector<FrameFiles> frames;
  std::vector<std::string> notes;  ///< where the intrinsics, labels and poses came from
};

/// A FrameSource over files listed in a SequenceIndex.
class FileSequence final : public FrameSource {
 public:
  explicit FileSequence(SequenceIndex index);
  std::string format() const override { return index_.format; }
  std::size_t size() const override { return index_.frames.size(); }
  const CameraIntrinsics& intrinsics() const override { return index_.intrinsics; }
  std::size_t posedFrameCount() const override { return posed_; }
  bool hasLabels() const override { return index_.class_map.has_value(); }
  Frame read(std::size_t index) const override;

  const SequenceIndex& index() const { return index_; }

 private:
  SequenceIndex index_;
  std::size_t posed_ = 0;
};

/// What the command line says over what is found beside the data.
struct DatasetOverrides {
  std::optional<std::filesystem::path> labels_dir;  ///< --labels DIR
  std::optional<std::filesystem::path> class_map;   ///< --class-map FILE
  std::optional<std::string> intrinsics;            ///< --intrinsics fx,fy,cx,cy[,depth_scale]
};

/// A single RGB-D pair: the colour image `rgb`, the depth image `depth`, and --intrinsics.
struct RgbdPairFiles {
  std::filesystem::path rgb, depth;
  /// fx,fy,cx,cy[,depth_scale] (required: one frame carries no calibration); without a depth
  /// scale, dataset.pair_depth_scale.
  std::string intrinsics;
  DepthEncoding depth_encoding = DepthEncoding::kLinear;
};

/// A one-frame sequence (format "rgbd-pair") at the identity pose: the map is in the camera's
/// frame. Throws IoError for a missing file, DataError when the two images differ in size,
/// ConfigError for missing or impossible intrinsics, ParseError for unreadable images; warns
/// when the depth's median is implausible for a room (a wrong depth scale or encoding).
std::unique_ptr<FileSequence> openRgbdPair(const RgbdPairFiles& files,
                                           const DatasetOptions& options);

/// Detects the format of `path` (a TUM RGB-D folder, or a 3DMatch / 7-Scenes frame folder, also
/// one level down) and indexes it. Throws IoError / ParseError / DataError naming the file.
std::unique_ptr<FileSequence> openDataset(const std::filesystem::path& path,
                                          const DatasetOptions& options,
                                          const DatasetOverrides& overrides = {});

}  // namespace lintel::io
