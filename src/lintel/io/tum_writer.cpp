#include "lintel/io/tum_writer.hpp"

#include <cstdio>
#include <sstream>

#include "lintel/io/atomic_write.hpp"
#include "lintel/io/camera_yaml.hpp"
#include "lintel/io/class_map.hpp"
#include "lintel/io/image_io.hpp"
#include "lintel/io/trajectory.hpp"

namespace lintel::io {
namespace fs = std::filesystem;

namespace {

std::string stampName(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", t);
  return buf;
}

}  // namespace

TumFolderWriter::TumFolderWriter(fs::path dir, const CameraIntrinsics& camera, int png_compression)
    : dir_(std::move(dir)), camera_(camera), png_compression_(png_compression) {
  for (const char* sub : {"rgb", "depth"}) createDirectories(dir_ / sub);
}

void TumFolderWriter::write(const Frame& frame) {
  const std::string name = stampName(frame.timestamp) + ".png";
  writePng(dir_ / "rgb" / name, frame.rgb, png_compression_);
  writePng(dir_ / "depth" / name, depthToRaw16(frame.depth, camera_.depth_scale), png_compression_);
  if (!frame.labels.empty()) writePng(dir_ / "semantic" / name, frame.labels, png_compression_);
  if (!frame.instances.empty())
    writePng(dir_ / "instance" / name, frame.instances, png_compression_);
  std::lock_guard lock(mutex_);
  frames_[frame.index] = {frame.timestamp, frame.T_world_cam};
  labels_ = labels_ || !frame.labels.empty();
}

void TumFolderWriter::finish() {
  std::ostringstream rgb, depth, assoc;
  rgb << "# color images\n# timestamp filename\n";
  depth << "# depth maps (16-bit PNG, " << camera_.depth_scale
        << " per metre)\n# timestamp filename\n";
  std::vector<StampedPose> poses;
  for (const auto& [index, entry] : frames_) {
    const std::string t = stampName(entry.timestamp);
    rgb << t << " rgb/" << t << ".png\n";
    depth << t << " depth/" << t << ".png\n";
    assoc << t << " rgb/" << t << ".png " << t << " depth/" << t << ".png\n";
    if (entry.T_world_cam) poses.push_back({entry.timestamp, *entry.T_world_cam});
  }
  writeTextAtomically(dir_ / "rgb.txt", rgb.str());
  writeTextAtomically(dir_ / "depth.txt", depth.str());
  writeTextAtomically(dir_ / "associations.txt", assoc.str());
  if (!poses.empty()) writeTumTrajectory(dir_ / "groundtruth.txt", poses);
  writeCameraYaml(dir_ / "camera.yaml", camera_);
  if (labels_) writeIdentityClassMap(dir_ / "semantic" / "class_map.yaml");
}

}  // namespace lintel::io
