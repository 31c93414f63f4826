#include "box_room.hpp"

#include <cmath>
#include <limits>

#include <opencv2/core.hpp>

#include "lintel/core/pose.hpp"
#include "lintel/core/semantic.hpp"
#include "lintel/io/tum_writer.hpp"

namespace lintel::test {
namespace fs = std::filesystem;

namespace {

// A camera at `position` looking horizontally along `yaw` (world z up, optical z forward).
Pose levelCamera(const Eigen::Vector3d& position, double yaw) {
  const Eigen::Vector3d z(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d y(0.0, 0.0, -1.0);
  Pose T = Pose::Identity();
  T.linear().col(0) = y.cross(z);
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = position;
  return T;
}

struct Hit {
  double t;
  int face;  // 0/1: x min/max, 2/3: y min/max, 4: floor, 5: ceiling
};

Hit castInsideBox(const Eigen::Vector3d& o, const Eigen::Vector3d& dir, const Eigen::Vector3d& lo,
                  const Eigen::Vector3d& hi) {
  Hit best{std::numeric_limits<double>::infinity(), -1};
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(dir[axis]) < 1e-12) continue;
    const double bound = dir[axis] > 0 ? hi[axis] : lo[axis];
    const double t = (bound - o[axis]) / dir[axis];
    if (t > 0 && t < best.t) best = {t, 2 * axis + (dir[axis] > 0 ? 1 : 0)};
  }
  return best;
}

SemanticClass faceClass(int face) {
  if (face == 4) return SemanticClass::kFloor;
  if (face == 5) return SemanticClass::kCeiling;
  return SemanticClass::kWall;
}

}  // namespace

void writeBoxRoomSequence(const fs::path& dir, const BoxRoomOptions& opt) {
  const CameraIntrinsics& cam = opt.camera;
  const Eigen::Vector3d lo(-opt.length / 2, -opt.width / 2, 0.0);
  const Eigen::Vector3d hi(opt.length / 2, opt.width / 2, opt.height);
  io::TumFolderWriter folder(dir, cam);
  for (int k = 0; k < opt.frames; ++k) {
    const double t = 1.0 + k / opt.fps;
    const Pose T_world_cam =
        levelCamera({0.3, -0.2, opt.camera_height}, opt.yaw_rate * k / opt.fps);
    cv::Mat rgb(cam.height, cam.width, CV_8UC3), depth(cam.height, cam.width, CV_32FC1);
    cv::Mat labels(cam.height, cam.width, CV_8UC1);
    for (int v = 0; v < cam.height; ++v) {
      for (int u = 0; u < cam.width; ++u) {
        const Eigen::Vector3d ray_cam = cam.backProject(u, v, 1.0);
        const Eigen::Vector3d dir = T_world_cam.linear() * ray_cam;
        const Hit hit = castInsideBox(T_world_cam.translation(), dir, lo, hi);
        const Eigen::Vector3d p = T_world_cam.translation() + hit.t * dir;
        depth.at<float>(v, u) = static_cast<float>(hit.t);  // ray_cam has z = 1
        // A checker texture so that every face has visual structure.
        const int checker = (static_cast<int>(std::floor(p.x() * 4) + std::floor(p.y() * 4) +
                                              std::floor(p.z() * 4)) &
                             1);
        const auto shade = static_cast<unsigned char>(60 + 30 * hit.face + 80 * checker);
        rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(shade, static_cast<unsigned char>(255 - shade), 128);
        labels.at<unsigned char>(v, u) = static_cast<unsigned char>(faceClass(hit.face));
      }
    }
    Frame frame;
    frame.index = static_cast<std::size_t>(k);
    frame.timestamp = t;
    frame.rgb = rgb, frame.depth = depth, frame.labels = labels;
    frame.T_world_cam = T_world_cam;
    folder.write(frame);
  }
  folder.finish();
}

}  // namespace lintel::test
