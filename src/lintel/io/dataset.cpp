// Format detection and the two file formats Lintel reads: TUM RGB-D folders and 3DMatch /
// 7-Scenes frame folders (docs/datasets.md).
#include <algorithm>
#include <map>
#include <set>

#include <spdlog/spdlog.h>

#include "lintel/core/error.hpp"
#include "lintel/io/camera_yaml.hpp"
#include "lintel/io/frame_source.hpp"
#include "lintel/io/image_io.hpp"
#include "lintel/io/label_folder.hpp"
#include "lintel/io/text_file.hpp"
#include "lintel/io/trajectory.hpp"

namespace lintel::io {
namespace fs = std::filesystem;

namespace {

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}
bool isDir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

// Kinect v1 focal lengths and centre; the size is left open, to be read from the images.
CameraIntrinsics defaultIntrinsics(double depth_scale) {
  CameraIntrinsics cam = CameraIntrinsics::kinectDefault();
  cam.width = cam.height = 0;
  cam.depth_scale = depth_scale;
  return cam;
}

// ---------------------------------------------------------------------------------------------
// TUM RGB-D: rgb.txt, depth.txt (or associations.txt), optional groundtruth.txt.

struct StampedFile {
  double timestamp;
  std::string file;
  std::size_t line;
};

std::vector<StampedFile> readStampedFileList(const fs::path& list) {
  std::vector<StampedFile> out;
  for (const auto& line : readTokenLines(list)) {
    expectTokenCount(line, 2, list, "timestamp filename");
    out.push_back({parseFiniteDouble(line.tokens[0], list, line.number, "timestamp"),
                   line.tokens[1], line.number});
  }
  return out;
}

// One-to-one association by increasing time difference, as TUM's associate.py does.
std::vector<std::pair<std::size_t, std::size_t>> associateByTimestamp(
    const std::vector<StampedFile>& a, const std::vector<StampedFile>& b, double max_dt) {
  std::vector<StampedFile> b_sorted = b;
  std::vector<std::size_t> b_order(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) b_order[i] = i;
  std::sort(b_order.begin(), b_order.end(),
            [&](std::size_t x, std::size_t y) { return b[x].timestamp < b[y].timestamp; });
  struct Candidate {
    double dt;
    std::size_t ia, ib;
  };
  std::vector<Candidate> candidates;
  for (std::size_t ia = 0; ia < a.size(); ++ia) {
    auto lo = std::lower_bound(b_order.begin(), b_order.end(), a[ia].timestamp - max_dt,
                               [&](std::size_t k, double t) { return b[k].timestamp < t; });
    for (auto it = lo; it != b_order.end() && b[*it].timestamp <= a[ia].timestamp + max_dt; ++it) {
      candidates.push_back({std::abs(b[*it].timestamp - a[ia].timestamp), ia, *it});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& x, const Candidate& y) { return x.dt < y.dt; });
  std::vector<bool> used_a(a.size(), false), used_b(b.size(), false);
  std::vector<std::pair<std::size_t, std::size_t>> matches;
  for (const auto& c : candidates) {
    if (used_a[c.ia] || used_b[c.ib]) continue;
    used_a[c.ia] = used_b[c.ib] = true;
    matches.emplace_back(c.ia, c.ib);
  }
  std::sort(matches.begin(), matches.end(), [&](const auto& x, const auto& y) {
    return a[x.first].timestamp < a[y.first].timestamp;
  });
  return matches;
}

// associations.txt lines: "t_rgb rgb_file t_depth depth_file" (either order of the two pairs).
std::vector<std::pair<StampedFile, StampedFile>> readAssociations(const fs::path& list) {
  std::vector<std::pair<StampedFile, StampedFile>> out;
  for (const auto& line : readTokenLines(list)) {
    expectTokenCount(line, 4, list, "t_rgb rgb_file t_depth depth_file", /*at_least=*/true);
    StampedFile first{parseFiniteDouble(line.tokens[0], list, line.number, "timestamp"),
                      line.tokens[1], line.number};
    StampedFile second{parseFiniteDouble(line.tokens[2], list, line.number, "timestamp"),
                       line.tokens[3], line.number};
    const bool depth_first = first.file.find("depth") != std::string::npos &&
                             second.file.find("depth") == std::string::npos;
    if (depth_first) std::swap(first, second);
    out.emplace_back(first, second);
  }
  return out;
}

void requireListedFile(const fs::path& root, const StampedFile& entry, const fs::path& list) {
  if (!isFile(root / entry.file)) {
    throw IoError(where(list, entry.line) + ": listed file " + (root / entry.file).string() +
                  " not found");
  }
}

SequenceIndex indexTum(const fs::path& root, const DatasetOptions& options) {
  SequenceIndex index;
  index.format = "tum";
  index.root = root;
  index.intrinsics = defaultIntrinsics(options.tum_depth_scale);

  std::vector<std::pair<StampedFile, StampedFile>> pairs;
  const fs::path assoc = root / "associations.txt";
  if (isFile(assoc)) {
    pairs = readAssociations(assoc);
    for (const auto& [rgb, depth] : pairs) {
      requireListedFile(root, rgb, assoc);
      requireListedFile(root, depth, assoc);
    }
    index.notes.push_back("frames from associations.txt");
  } else {
    const auto rgb = readStampedFileList(root / "rgb.txt");
    const auto depth = readStampedFileList(root / "depth.txt");
    for (const auto& e : rgb) requireListedFile(root, e, root / "rgb.txt");
    for (const auto& e : depth) requireListedFile(root, e, root / "depth.txt");
    for (auto [ia, ib] : associateByTimestamp(rgb, depth, options.max_time_difference)) {
      pairs.emplace_back(rgb[ia], depth[ib]);
    }
    index.notes.push_back("frames associated from rgb.txt and depth.txt (" +
                          std::to_string(pairs.size()) + " of " + std::to_string(rgb.size()) +
                          " colour images matched)");
  }

  std::vector<StampedPose> poses;
  const fs::path gt = root / "groundtruth.txt";
  if (isFile(gt)) poses = readTumTrajectory(gt);
  for (const auto& [rgb, depth] : pairs) {
    FrameFiles f;
    f.timestamp = rgb.timestamp;
    f.rgb = root / rgb.file;
    f.depth = root / depth.file;
    f.name = f.rgb.stem().string();
    const long k = nearestPoseIndex(poses, rgb.timestamp, options.max_time_difference);
    if (k >= 0) f.T_world_cam = poses[static_cast<std::size_t>(k)].T_world_cam;
    index.frames.push_back(std::move(f));
  }
  if (!poses.empty()) index.notes.push_back("poses from groundtruth.txt");
  return index;
}

// ---------------------------------------------------------------------------------------------
// 3DMatch / 7-Scenes frame folders: frame-XXXXXX.{color.png,depth.png,pose.txt}.

constexpr const char* kFramePrefix = "frame-";

bool isFrameColorFile(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.starts_with(kFramePrefix) &&
         (name.ends_with(".color.png") || name.ends_with(".color.jpg"));
}

bool hasFrameFiles(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (isFrameColorFile(e.path())) return true;
  }
  return false;
}

// The folder holding the frames: `root` itself, or its only sub-folder that holds frames.
std::optional<fs::path> findFrameFolder(const fs::path& root) {
  if (hasFrameFiles(root)) return root;
  std::vector<fs::path> candidates;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(root, ec)) {
    if (e.is_directory() && hasFrameFiles(e.path())) candidates.push_back(e.path());
  }
  std::sort(candidates.begin(), candidates.end());
  if (candidates.size() > 1) {
    std::string list;
    for (const auto& c : candidates) list += ", " + c.filename().string();
    throw DataError(where(root) + ": holds several frame folders (" + list.substr(2) +
                    "); pass one of them");
  }
  if (candidates.empty()) return std::nullopt;
  return candidates.front();
}

// K from the first camera-intrinsics.txt beside the frames, or the Kinect default.
void readFrameFolderIntrinsics(SequenceIndex& index, const fs::path& frames_dir) {
  for (const fs::path& dir : {frames_dir, index.root, frames_dir.parent_path()}) {
    const fs::path k = dir / "camera-intrinsics.txt";
    if (isFile(k)) {
      index.intrinsics = readIntrinsicsMatrixFile(k);
      index.intrinsics_source = k.string();
      index.notes.push_back("intrinsics from " + k.string());
      return;
    }
  }
  index.notes.push_back("no camera-intrinsics.txt: Kinect default intrinsics");
}

SequenceIndex indexFrameFolder(const fs::path& root, const fs::path& frames_dir,
                               const DatasetOptions& options, const DatasetOverrides& overrides) {
  SequenceIndex index;
  index.format = "frame-folder";
  index.root = root;
  std::vector<fs::path> colors;
  for (const auto& e : fs::directory_iterator(frames_dir)) {
    if (isFrameColorFile(e.path())) colors.push_back(e.path());
  }
  std::sort(colors.begin(), colors.end());

  std::size_t with_pose = 0;
  for (const auto& color : colors) {
    const std::string file = color.filename().string();
    const std::string stem = file.substr(0, file.find(".color."));
    FrameFiles f;
    f.name = stem;
    f.rgb = color;
    f.depth = frames_dir / (stem + ".depth.png");
    if (!isFile(f.depth)) throw IoError(where(f.depth) + ": depth image missing for " + file);
    const std::string number = stem.substr(std::string(kFramePrefix).size());
    char* end = nullptr;
    const double frame_number = std::strtod(number.c_str(), &end);
    f.timestamp = (end && *end == '\0')
                      ? frame_number / options.frame_folder_fps
                      : static_cast<double>(index.frames.size()) / options.frame_folder_fps;
    const fs::path pose = frames_dir / (stem + ".pose.txt");
    if (isFile(pose)) {
      f.T_world_cam = readPoseMatrixFile(pose);
      ++with_pose;
    }
    index.frames.push_back(std::move(f));
  }
  if (with_pose > 0) index.notes.push_back("poses from frame-*.pose.txt");

  index.intrinsics = defaultIntrinsics(options.frame_folder_depth_scale);
  // --intrinsics takes precedence: the file beside the data is not even read.
  if (!overrides.intrinsics) readFrameFolderIntrinsics(index, frames_dir);
  index.intrinsics.depth_scale = options.frame_folder_depth_scale;
  return index;
}

// ---------------------------------------------------------------------------------------------
// What the command line and camera.yaml add.

void applyIntrinsicsSpec(const IntrinsicsSpec& spec, CameraIntrinsics& cam) {
  const int width = cam.width, height = cam.height;
  const double scale = cam.depth_scale;
  cam = spec.camera;
  cam.width = spec.has_size ? spec.camera.width : width;
  cam.height = spec.has_size ? spec.camera.height : height;
  cam.depth_scale = spec.has_depth_scale ? spec.camera.depth_scale : scale;
}

// --intrinsics over camera.yaml over what the format gave. With --intrinsics, camera.yaml is read
// only for a depth scale the option leaves out.
void resolveIntrinsics(SequenceIndex& index, const DatasetOverrides& overrides) {
  const fs::path yaml = index.root / "camera.yaml";
  if (overrides.intrinsics) {
    const IntrinsicsSpec given = parseIntrinsicsOption(*overrides.intrinsics);
    applyIntrinsicsSpec(given, index.intrinsics);
    index.intrinsics_source = "--intrinsics";
    index.notes.push_back("intrinsics from --intrinsics");
    if (given.has_depth_scale || !isFile(yaml)) return;
    if (const auto scale = readCameraYamlDepthScale(yaml)) {
      index.intrinsics.depth_scale = *scale;
      index.notes.push_back("depth scale from " + yaml.string());
    }
    return;
  }
  if (isFile(yaml)) {
    const IntrinsicsSpec spec = readCameraYaml(yaml);
    if (spec.hasDistortion()) {
      spdlog::warn("{}: distortion coefficients ignored: Lintel takes the images as rectified",
                   yaml.string());
    }
    applyIntrinsicsSpec(spec, index.intrinsics);
    index.intrinsics_source = yaml.string();
    index.notes.push_back("intrinsics from " + yaml.string());
  } else if (index.format == "tum") {
    index.notes.push_back("no camera.yaml: Kinect default intrinsics (fx = fy = 525)");
  }
}

// Given intrinsics must fit the images (the Kinect default is the user's to replace).
void checkIntrinsicsFitImages(const SequenceIndex& index) {
  if (index.intrinsics_source.empty()) return;
  const std::string problem = index.intrinsics.implausibility();
  if (!problem.empty()) {
    throw ConfigError(index.intrinsics_source +
                      ": intrinsics that cannot belong to the images: " + problem);
  }
}

// Label image of a frame: <dir>/<colour file stem>.png, <dir>/<frame name>.png or .label.png.
fs::path findIndexImage(const fs::path& dir, const FrameFiles& f) {
  for (const std::string& candidate :
       {f.rgb.stem().string() + ".png", f.name + ".png", f.name + ".label.png"}) {
    if (isFile(dir / candidate)) return dir / candidate;
  }
  return {};
}

void attachLabels(SequenceIndex& index, const DatasetOverrides& overrides) {
  fs::path dir;
  if (overrides.labels_dir) {
    dir = *overrides.labels_dir;
    if (!isDir(dir)) throw IoError(where(dir) + ": labels folder not found (--labels)");
  } else if (isDir(index.root / "semantic")) {
    dir = index.root / "semantic";
  }
  if (dir.empty()) {
    if (overrides.class_map) throw IoError("--class-map given but no labels: pass --labels DIR");
    return;
  }
  fs::path class_map = overrides.class_map.value_or(fs::path());
  for (const fs::path& c : {dir / "class_map.yaml", index.root / "class_map.yaml"}) {
    if (class_map.empty() && isFile(c)) class_map = c;
  }
  if (class_map.empty()) {
    throw IoError(where(dir) +
                  ": label images need a class map: pass --class-map FILE or put "
                  "class_map.yaml in the labels folder");
  }
  index.class_map = readClassMap(class_map);
  // A folder of --save-labels holds keyframes only: there the other frames have no labels.
  const bool keyframes_only = isFile(dir / kKeyframeListFile);
  std::size_t labelled = 0;
  for (auto& f : index.frames) {
    f.labels = findIndexImage(dir, f);
    labelled += f.labels.empty() ? 0 : 1;
    if (f.labels.empty() && !keyframes_only) {
      throw IoError(where(dir) + ": no label image for frame " + f.name + " (looked for " +
                    f.rgb.stem().string() + ".png and " + f.name + ".png)");
    }
  }
  if (labelled == 0) throw IoError(where(dir) + ": no label image for any frame of the dataset");
  index.notes.push_back("labels from " + dir.string() + ", class map " + class_map.string());
  if (keyframes_only) {
    index.notes.push_back("labels for " + std::to_string(labelled) + " of " +
                          std::to_string(index.frames.size()) + " frames (" + kKeyframeListFile +
                          ": the keyframes a segmenter labelled)");
  }
  const fs::path instances = index.root / "instance";
  if (isDir(instances)) {
    for (auto& f : index.frames) f.instances = findIndexImage(instances, f);
  }
}

// Image size from the first frame, checked against camera.yaml if that gave one.
void readImageSize(SequenceIndex& index) {
  const auto& first = index.frames.front();
  const cv::Mat depth =
      readDepthImage(first.depth, index.intrinsics.depth_scale, index.depth_encoding);
  if (index.intrinsics.width > 0 &&
      (index.intrinsics.width != depth.cols || index.intrinsics.height != depth.rows)) {
    throw DataError(where(first.depth) + ": image is " + std::to_string(depth.cols) + "x" +
                    std::to_string(depth.rows) + " but the intrinsics say " +
                    std::to_string(index.intrinsics.width) + "x" +
                    std::to_string(index.intrinsics.height));
  }
  index.intrinsics.width = depth.cols;
  index.intrinsics.height = depth.rows;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

FileSequence::FileSequence(SequenceIndex index) : index_(std::move(index)) {
  for (const auto& f : index_.frames) posed_ += f.T_world_cam ? 1 : 0;
}

Frame FileSequence::read(std::size_t i) const {
  if (i >= index_.frames.size()) {
    throw DataError("frame index " + std::to_string(i) + " out of range (" +
                    std::to_string(index_.frames.size()) + " frames)");
  }
  const FrameFiles& files = index_.frames[i];
  Frame frame;
  frame.index = i;
  frame.timestamp = files.timestamp;
  frame.name = files.name;
  frame.T_world_cam = files.T_world_cam;
  frame.rgb = readColorImage(files.rgb);
  frame.depth = readDepthImage(files.depth, index_.intrinsics.depth_scale, index_.depth_encoding);
  auto requireSize = [&](const cv::Mat& image, const fs::path& file, const char* what) {
    if (image.size() != frame.depth.size()) {
      throw DataError(where(file) + ": " + what + " is " + std::to_string(image.cols) + "x" +
                      std::to_string(image.rows) + " but depth " + files.depth.filename().string() +
                      " is " + std::to_string(frame.depth.cols) + "x" +
                      std::to_string(frame.depth.rows));
    }
  };
  requireSize(frame.rgb, files.rgb, "colour image");
  if (frame.depth.cols != index_.intrinsics.width || frame.depth.rows != index_.intrinsics.height) {
    throw DataError(where(files.depth) + ": depth is " + std::to_string(frame.depth.cols) + "x" +
                    std::to_string(frame.depth.rows) + " but the sequence is " +
                    std::to_string(index_.intrinsics.width) + "x" +
                    std::to_string(index_.intrinsics.height));
  }
  if (!files.labels.empty()) {
    const cv::Mat raw = readIndexImage(files.labels);
    requireSize(raw, files.labels, "label image");
    frame.labels = index_.class_map->apply(raw);
  }
  if (!files.instances.empty()) {
    frame.instances = readIndexImage(files.instances);
    requireSize(frame.instances, files.instances, "instance image");
  }
  return frame;
}

std::unique_ptr<FileSequence> openRgbdPair(const RgbdPairFiles& files,
                                           const DatasetOptions& options) {
  options.validate();
  for (const auto& [file, option] :
       {std::pair{files.rgb, "--rgb"}, std::pair{files.depth, "--depth"}}) {
    if (!isFile(file)) {
      throw IoError(where(file) + (fs::exists(file) ? ": not a file (" : ": file not found (") +
                    option + ")");
    }
  }
  if (files.intrinsics.empty()) {
    throw ConfigError(
        "--rgb/--depth need --intrinsics fx,fy,cx,cy[,depth_scale]: a single frame carries no "
        "calibration");
  }
  SequenceIndex index;
  index.format = "rgbd-pair";
  index.root = files.rgb;
  index.depth_encoding = files.depth_encoding;
  const IntrinsicsSpec spec = parseIntrinsicsOption(files.intrinsics);
  if (spec.has_depth_scale && files.depth_encoding != DepthEncoding::kLinear) {
    throw ConfigError(
        std::string("--intrinsics: a depth scale does not apply to --depth-encoding ") +
        toString(files.depth_encoding) + ", whose units are fixed");
  }
  index.intrinsics = spec.camera;
  index.intrinsics.depth_scale =
      spec.has_depth_scale ? spec.camera.depth_scale : options.pair_depth_scale;
  index.intrinsics_source = "--intrinsics";
  index.notes.push_back("one RGB-D pair at the identity pose; intrinsics from --intrinsics");
  FrameFiles f;
  f.name = files.rgb.stem().string();
  f.rgb = files.rgb;
  f.depth = files.depth;
  f.T_world_cam = Pose::Identity();
  index.frames.push_back(f);

  const cv::Mat rgb = readColorImage(f.rgb);
  const cv::Mat depth = readDepthImage(f.depth, index.intrinsics.depth_scale, index.depth_encoding);
  if (rgb.size() != depth.size()) {
    throw DataError(where(f.depth) + ": depth image is " + std::to_string(depth.cols) + "x" +
                    std::to_string(depth.rows) + " but colour image " + f.rgb.string() + " is " +
                    std::to_string(rgb.cols) + "x" + std::to_string(rgb.rows));
  }
  index.intrinsics.width = depth.cols;
  index.intrinsics.height = depth.rows;
  checkIntrinsicsFitImages(index);
  // A wrong scale or encoding makes a room tens of metres deep or a few centimetres: say so.
  std::vector<float> valid;
  for (auto it = depth.begin<float>(); it != depth.end<float>(); ++it) {
    if (*it > 0.0f) valid.push_back(*it);
  }
  if (!valid.empty()) {
    std::nth_element(valid.begin(), valid.begin() + static_cast<std::ptrdiff_t>(valid.size() / 2),
                     valid.end());
    const double median = valid[valid.size() / 2];
    if (median < 0.7 || median > 8.0) {
      spdlog::warn(
          "{}: median depth {:.2f} m (depth scale {}, encoding {}): a room is rarely so {}; check "
          "the depth "
          "scale (--intrinsics' fifth value) or --depth-encoding",
          f.depth.string(), median, index.intrinsics.depth_scale, toString(index.depth_encoding),
          median < 0.7 ? "shallow" : "deep");
    }
  }
  return std::make_unique<FileSequence>(std::move(index));
}

std::unique_ptr<FileSequence> openDataset(const fs::path& path, const DatasetOptions& options,
                                          const DatasetOverrides& overrides) {
  options.validate();
  if (!isDir(path)) {
    throw IoError(where(path) +
                  (fs::exists(path) ? ": not a folder" : ": dataset folder not found"));
  }
  // The simulator writes ground_truth.json last: a simulated folder without it is half-written.
  if (isFile(path / "floorplan.json") && !isFile(path / "ground_truth.json")) {
    throw DataError(where(path) +
                    ": a simulated dataset without ground_truth.json, which the simulator writes "
                    "last: its simulation did not finish; simulate it again");
  }
  SequenceIndex index;
  if (isFile(path / "rgb.txt") || isFile(path / "associations.txt")) {
    index = indexTum(path, options);
  } else if (auto frames_dir = findFrameFolder(path)) {
    index = indexFrameFolder(path, *frames_dir, options, overrides);
  } else {
    throw DataError(where(path) +
                    ": no dataset found (expected rgb.txt + depth.txt of TUM RGB-D, "
                    "or frame-XXXXXX.color.png files of 3DMatch / 7-Scenes)");
  }
  if (index.frames.empty()) throw DataError(where(path) + ": the sequence has no frames");
  resolveIntrinsics(index, overrides);
  attachLabels(index, overrides);
  readImageSize(index);
  checkIntrinsicsFitImages(index);
  return std::make_unique<FileSequence>(std::move(index));
}

}  // namespace lintel::io
