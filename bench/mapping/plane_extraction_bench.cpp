// Plane extraction on real frames: Lintel's organised cell-growing extractor (the geometric
// path) and its voxel + RANSAC peeling (the semantic path's fitter, here on all points), against
// OpenCV's RgbdPlane (no normals, threshold 0.02, block 40) and Open3D's SegmentPlane peeling.
// Prints milliseconds per frame (median) and the large planes each finds (support >= 5 % of the
// pixels), and how many of RgbdPlane's large planes each also finds.
// Usage: lintel_bench_planes [DATA_DIR (default ../shared/data)] [--frames N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <open3d/geometry/PointCloud.h>
#include <opencv2/rgbd/depth.hpp>

#include "lintel/io/frame_source.hpp"

#include "lintel/core/angles.hpp"
#include "lintel/perception/organized_planes.hpp"
#include "lintel/perception/plane_segments.hpp"

namespace {
using namespace lintel;
using Clock = std::chrono::steady_clock;

struct Result {
  std::vector<double> ms;
  int large = 0, agreed = 0, reference = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// Pixels (of all pixels) within 3 cm of the plane; planes in the camera frame.
double pixelSupport(const Plane& p, const cv::Mat& depth, const CameraIntrinsics& cam) {
  std::size_t n = 0;
  for (int v = 0; v < depth.rows; v += 2)
    for (int u = 0; u < depth.cols; u += 2) {
      const float z = depth.at<float>(v, u);
      if (z > 0 && std::abs(p.signedDistance(cam.backProject(u, v, z))) < 0.03) ++n;
    }
  return 4.0 * static_cast<double>(n) / (depth.rows * depth.cols);
}

std::vector<Plane> largePlanes(const std::vector<Plane>& planes, const cv::Mat& depth,
                               const CameraIntrinsics& cam) {
  std::vector<Plane> out;
  for (const auto& p : planes) {
    bool duplicate = false;
    for (const auto& q : out) duplicate |= areCoplanar(p, q, degToRad(10), 0.05);
    if (!duplicate && pixelSupport(p, depth, cam) >= 0.05) out.push_back(p);
  }
  return out;
}

int agreement(const std::vector<Plane>& reference, const std::vector<Plane>& found) {
  int n = 0;
  for (const auto& r : reference) {
    bool hit = false;
    for (const auto& f : found) hit |= areCoplanar(r, f, degToRad(10), 0.05);
    n += hit;
  }
  return n;
}

std::vector<Plane> lintelPlanes(const Frame& f, const CameraIntrinsics& cam) {
  perception::PerceptionOptions o;
  o.max_range = 8.0;  // real rooms are larger than the mapping range; compare on all depth
  const auto pts = perception::extractSemanticPoints(Frame{f.index, 0, "", {}, f.depth, {}, {}, {}},
                                                     cam, Pose::Identity(), o);
  const auto reduced = perception::voxelDownsample(pts.of(SemanticClass::kOther), o.voxel_size);
  std::vector<Plane> planes;
  for (const auto& s :
       perception::extractPlanes(reduced, SemanticClass::kOther, o.min_plane_points, o, f.index))
    planes.push_back(s.plane);
  return planes;
}

std::vector<Plane> organizedPlanes(const Frame& f, const CameraIntrinsics& cam) {
  std::vector<Plane> planes;
  for (const auto& s : perception::extractOrganizedPlanes(f.depth, cam, Pose::Identity()))
    planes.push_back(s.plane);
  return planes;
}

std::vector<Plane> rgbdPlanes(const Frame& f, const CameraIntrinsics& cam) {
  cv::Mat points;
  cv::Mat K = (cv::Mat_<float>(3, 3) << cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1);
  cv::rgbd::depthTo3d(f.depth, K, points);
  cv::rgbd::RgbdPlane finder(cv::rgbd::RgbdPlane::RGBD_PLANE_METHOD_DEFAULT, 40, 1600, 0.02);
  cv::Mat mask;
  std::vector<cv::Vec4f> coefficients;
  finder(points, mask, coefficients);
  std::vector<Plane> planes;
  for (const auto& c : coefficients)
    planes.push_back(Plane::fromCoefficients(c[0], c[1], c[2], c[3]));
  return planes;
}

std::vector<Plane> open3dPlanes(const Frame& f, const CameraIntrinsics& cam) {
  open3d::geometry::PointCloud cloud;
  for (int v = 0; v < f.depth.rows; v += 2)
    for (int u = 0; u < f.depth.cols; u += 2) {
      const float z = f.depth.at<float>(v, u);
      if (z > 0) cloud.points_.push_back(cam.backProject(u, v, z));
    }
  auto rest = cloud.VoxelDownSample(0.04);
  std::vector<Plane> planes;
  const std::size_t total = rest->points_.size();
  for (int k = 0; k < 6 && rest->points_.size() > std::max<std::size_t>(80, total / 20); ++k) {
    const auto [model, inliers] = rest->SegmentPlane(0.02, 3, 200);
    if (inliers.size() < 80) break;
    planes.push_back(Plane::fromCoefficients(model[0], model[1], model[2], model[3]));
    rest = rest->SelectByIndex(inliers, /*invert=*/true);
  }
  return planes;
}

template <typename Fn>
std::vector<Plane> timed(Fn&& fn, std::vector<double>& ms) {
  const auto t = Clock::now();
  auto out = fn();
  ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t).count());
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path data = "../shared/data";
  int frames = 20;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc)
      frames = std::stoi(argv[++i]);
    else
      data = a;
  }
  const std::vector<std::string> sequences = {"sun3d_studyroom_3dmatch/fragment-1-rgbd-frames",
                                              "sun3d_studyroom_3dmatch/fragment-2-rgbd-frames",
                                              "7scenes_redkitchen_50"};
  std::printf("%-48s %-12s %9s %12s %16s\n", "sequence", "method", "ms/frame", "large planes",
              "RgbdPlane's found");
  for (const auto& name : sequences) {
    if (!std::filesystem::exists(data / name)) {
      std::printf("%-48s (not present, skipped)\n", name.c_str());
      continue;
    }
    const auto seq = io::openDataset(data / name, io::DatasetOptions{});
    const CameraIntrinsics cam = seq->intrinsics();
    Result lintel, organized, rgbd, o3d;
    for (int k = 0; k < frames && k < static_cast<int>(seq->size()); ++k) {
      const Frame f =
          seq->read(static_cast<std::size_t>(k * static_cast<int>(seq->size()) / frames));
      const auto reference =
          largePlanes(timed([&] { return rgbdPlanes(f, cam); }, rgbd.ms), f.depth, cam);
      const auto mine =
          largePlanes(timed([&] { return lintelPlanes(f, cam); }, lintel.ms), f.depth, cam);
      const auto theirs =
          largePlanes(timed([&] { return open3dPlanes(f, cam); }, o3d.ms), f.depth, cam);
      const auto cells =
          largePlanes(timed([&] { return organizedPlanes(f, cam); }, organized.ms), f.depth, cam);
      organized.large += static_cast<int>(cells.size()),
          organized.agreed += agreement(reference, cells);
      rgbd.large += static_cast<int>(reference.size()),
          rgbd.agreed += static_cast<int>(reference.size());
      lintel.large += static_cast<int>(mine.size()), lintel.agreed += agreement(reference, mine);
      o3d.large += static_cast<int>(theirs.size()), o3d.agreed += agreement(reference, theirs);
      lintel.reference = organized.reference = rgbd.reference = o3d.reference = rgbd.large;
    }
    for (auto [method, r] : {std::pair{"lintel-cells", &organized},
                             {"lintel-ransac", &lintel},
                             {"RgbdPlane", &rgbd},
                             {"Open3D", &o3d}}) {
      std::printf("%-48s %-12s %9.2f %12d %10d of %d\n", name.c_str(), method, median(r->ms),
                  r->large, r->agreed, r->reference);
    }
  }
  return 0;
}
