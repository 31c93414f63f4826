// Frame-to-frame RGB-D odometry of the peers on one dataset folder, chained from the first
// frame's reference pose: OpenCV's RgbdOdometry and RgbdICPOdometry (opencv_contrib rgbd) and
// Open3D's hybrid (photometric + depth) RGB-D odometry; with LINTEL_BENCH_WITH_TRACKER also
// Lintel's own tracker. Every method sees the same frames in the same order, single-threaded
// unless --threads says otherwise, and writes a TUM trajectory and a summary; the figures
// (ATE, RPE) come from `lintel eval-trajectory` (bench/tracking/tracking_bench.sh).
//
// Usage: lintel_bench_odometry DATASET --out DIR [--methods M[:N],...] [--max-frames N]
//                              [--threads T] [--config FILE]
//   M: opencv-rgbd, opencv-rgbd-icp, open3d-hybrid (, lintel); M:N runs M on the first N
//   frames only (Open3D costs about half a second per pair). --max-frames caps every method.
//   --config: a Lintel config; its dataset section reads the data, its tracking section
//   configures Lintel's tracker (7-Scenes: tracking.colour_registered false).
// Writes DIR/reference.txt (the dataset's poses), DIR/<method>.txt (TUM, camera-to-world) and
// DIR/<method>.json: frames used, frames in the dataset, failed pairs, wall and CPU ms per pair
// (medians).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <open3d/camera/PinholeCameraIntrinsic.h>
#include <open3d/geometry/RGBDImage.h>
#include <open3d/pipelines/odometry/Odometry.h>
#include <tbb/global_control.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/rgbd/depth.hpp>

#include "lintel/core/error.hpp"
#include "lintel/io/frame_source.hpp"
#include "lintel/io/frame_stream.hpp"
#include "lintel/io/json_io.hpp"
#include "lintel/io/trajectory.hpp"
#include "lintel/pipeline/config.hpp"

#ifdef LINTEL_BENCH_WITH_TRACKER
#include "lintel/tracking/rgbd_tracker.hpp"
#endif

namespace {
using namespace lintel;
using Clock = std::chrono::steady_clock;

/// What one method says about one frame: its camera pose, and whether the method succeeded
/// (a failed pair keeps the previous pose: the motion is taken as zero).
struct OdometryStep {
  Pose T_world_cam = Pose::Identity();
  bool ok = true;
};

/// A visual odometry method fed frame after frame.
class OdometryMethod {
 public:
  virtual ~OdometryMethod() = default;
  virtual OdometryStep step(const Frame& frame) = 0;
};

/// The peers' common part: each frame converted once into the library's own type (`Prepared`),
/// each pair's motion T_prev_cur chained from the first pose on.
template <typename Prepared>
class ChainedOdometry : public OdometryMethod {
 public:
  explicit ChainedOdometry(const Pose& T_world_first) : T_world_cam_(T_world_first) {}
  OdometryStep step(const Frame& frame) final {
    Prepared current = prepare(frame);
    bool ok = true;
    if (previous_) {
      Pose T_prev_cur = Pose::Identity();
      ok = motion(*previous_, current, T_prev_cur);
      if (ok) T_world_cam_ = T_world_cam_ * T_prev_cur;
    }
    previous_ = std::move(current);
    return {T_world_cam_, ok};
  }

 protected:
  virtual Prepared prepare(const Frame& frame) const = 0;
  /// The motion from `previous` to `current` (T_prev_cur); false when the method failed.
  virtual bool motion(Prepared& previous, Prepared& current, Pose& T_prev_cur) const = 0;

 private:
  Pose T_world_cam_;
  std::optional<Prepared> previous_;
};

cv::Mat cameraMatrix(const CameraIntrinsics& cam) {
  return (cv::Mat_<float>(3, 3) << cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1);
}

/// OpenCV's rgbd odometries (RgbdOdometry: photometric; RgbdICPOdometry: photometric +
/// point-to-plane ICP), at their defaults, through OdometryFrame so that the previous frame's
/// pyramids are reused, as OpenCV's own odometry_evaluation sample does.
class OpenCvOdometry final : public ChainedOdometry<cv::Ptr<cv::rgbd::OdometryFrame>> {
 public:
  OpenCvOdometry(cv::Ptr<cv::rgbd::Odometry> odometry, const Pose& T_world_first)
      : ChainedOdometry(T_world_first), odometry_(std::move(odometry)) {}

 protected:
  // Grey 8-bit, depth in metres with NaN where invalid (as the sample), which the odometry
  // leaves out of its masks.
  cv::Ptr<cv::rgbd::OdometryFrame> prepare(const Frame& frame) const override {
    cv::Mat grey, depth = frame.depth.clone();
    cv::cvtColor(frame.rgb, grey, cv::COLOR_BGR2GRAY);
    depth.setTo(std::numeric_limits<float>::quiet_NaN(), frame.depth <= 0.0f);
    return cv::rgbd::OdometryFrame::create(grey, depth);
  }
  bool motion(cv::Ptr<cv::rgbd::OdometryFrame>& previous, cv::Ptr<cv::rgbd::OdometryFrame>& current,
              Pose& T_prev_cur) const override {
    cv::Mat Rt;  // maps points of the source (current) frame into the destination (previous)
    if (!odometry_->compute(current, previous, Rt)) return false;
    Eigen::Matrix4d m;
    cv::cv2eigen(Rt, m);
    T_prev_cur.matrix() = m;
    return true;
  }

 private:
  cv::Ptr<cv::rgbd::Odometry> odometry_;
};

/// Open3D's RGB-D odometry with the hybrid Jacobian (photometric and depth residuals), at its
/// default options (pyramid iterations 20/10/5, depth difference 0.03 m, depth 0-4 m).
class Open3dHybridOdometry final : public ChainedOdometry<open3d::geometry::RGBDImage> {
 public:
  Open3dHybridOdometry(const CameraIntrinsics& cam, const Pose& T_world_first)
      : ChainedOdometry(T_world_first),
        intrinsic_(cam.width, cam.height, cam.fx, cam.fy, cam.cx, cam.cy) {}

 protected:
  // Intensity in [0, 1] and depth in metres (0 where invalid), both float.
  open3d::geometry::RGBDImage prepare(const Frame& frame) const override {
    cv::Mat grey;
    cv::cvtColor(frame.rgb, grey, cv::COLOR_BGR2GRAY);
    grey.convertTo(grey, CV_32F, 1.0 / 255.0);
    return open3d::geometry::RGBDImage(toImage(grey), toImage(frame.depth));
  }
  bool motion(open3d::geometry::RGBDImage& previous, open3d::geometry::RGBDImage& current,
              Pose& T_prev_cur) const override {
    // Source is the current frame, target the previous: the result maps current into previous.
    const auto [ok, T, information] = open3d::pipelines::odometry::ComputeRGBDOdometry(
        current, previous, intrinsic_, Eigen::Matrix4d::Identity(),
        open3d::pipelines::odometry::RGBDOdometryJacobianFromHybridTerm(),
        open3d::pipelines::odometry::OdometryOption());
    (void)information;
    if (ok) T_prev_cur.matrix() = T;
    return ok;
  }

 private:
  static open3d::geometry::Image toImage(const cv::Mat& m) {
    open3d::geometry::Image image;
    image.Prepare(m.cols, m.rows, 1, 4);
    for (int v = 0; v < m.rows; ++v) {
      std::copy_n(m.ptr<float>(v), m.cols, image.PointerAt<float>(0, v));
    }
    return image;
  }

  open3d::camera::PinholeCameraIntrinsic intrinsic_;
};

#ifdef LINTEL_BENCH_WITH_TRACKER
/// Lintel's own tracker (issue 13): not chained pair by pair, it keeps its own map.
class LintelTracker final : public OdometryMethod {
 public:
  LintelTracker(const CameraIntrinsics& cam, const tracking::TrackingOptions& options,
                const Pose& T_world_first)
      : tracker_(cam, options, T_world_first) {}
  OdometryStep step(const Frame& frame) override {
    const tracking::TrackResult r = tracker_.track(frame);
    // Lost, skipped and re-initialised frames (whose pose is a guess) count as failed.
    return {r.T_world_cam, r.tracked()};
  }

 private:
  tracking::RgbdTracker tracker_;
};
#endif

using MethodFactory =
    std::function<std::unique_ptr<OdometryMethod>(const CameraIntrinsics&, const Pose&)>;

/// Every method the bench knows, by the name used on the command line and in file names.
std::map<std::string, MethodFactory> methodFactories(
    [[maybe_unused]] const pipeline::Config& config) {
  std::map<std::string, MethodFactory> methods;
  methods["opencv-rgbd"] = [](const CameraIntrinsics& cam, const Pose& T_world_first) {
    return std::make_unique<OpenCvOdometry>(cv::rgbd::RgbdOdometry::create(cameraMatrix(cam)),
                                            T_world_first);
  };
  methods["opencv-rgbd-icp"] = [](const CameraIntrinsics& cam, const Pose& T_world_first) {
    return std::make_unique<OpenCvOdometry>(cv::rgbd::RgbdICPOdometry::create(cameraMatrix(cam)),
                                            T_world_first);
  };
  methods["open3d-hybrid"] = [](const CameraIntrinsics& cam, const Pose& T_world_first) {
    return std::make_unique<Open3dHybridOdometry>(cam, T_world_first);
  };
#ifdef LINTEL_BENCH_WITH_TRACKER
  methods["lintel"] = [tracking = config.tracking](const CameraIntrinsics& cam,
                                                   const Pose& T_world_first) {
    return std::make_unique<LintelTracker>(cam, tracking, T_world_first);
  };
#endif
  return methods;
}

/// One method's run over a prefix of the sequence.
struct MethodRun {
  std::string name;
  std::size_t max_frames = 0;  // 0: every frame
  std::unique_ptr<OdometryMethod> method;
  std::vector<io::StampedPose> trajectory;
  std::vector<double> ms;      // wall time per pair (the first frame only initialises)
  std::vector<double> cpu_ms;  // this thread's CPU time per pair: what the method costs even
                               // when other processes share the cores (work a method hands
                               // to threads of its own is not in it: read wall time then)
  std::size_t failed = 0;

  bool wants(std::size_t frames_seen) const { return max_frames == 0 || frames_seen < max_frames; }
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// CPU time of the calling thread, ms. With one thread, OpenCV, Open3D's OpenMP loops and TBB
// all run their work on it.
double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

void runStep(MethodRun& run, const Frame& frame) {
  const auto start = Clock::now();
  const double cpu_start = threadCpuMs();
  const OdometryStep s = run.method->step(frame);
  const double cpu_ms = threadCpuMs() - cpu_start;
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  if (!run.trajectory.empty()) {
    run.ms.push_back(ms);
    run.cpu_ms.push_back(cpu_ms);
    if (!s.ok) ++run.failed;
  }
  run.trajectory.push_back({frame.timestamp, s.T_world_cam});
}

struct Args {
  std::filesystem::path dataset, out;
  std::vector<std::pair<std::string, std::size_t>> methods = {
      {"opencv-rgbd", 0}, {"opencv-rgbd-icp", 0}, {"open3d-hybrid", 0}};
  std::size_t max_frames = 0;
  int threads = 1;
  pipeline::Config config;
};

// "name" or "name:N".
std::vector<std::pair<std::string, std::size_t>> parseMethods(const std::string& list) {
  std::vector<std::pair<std::string, std::size_t>> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string item = list.substr(start, comma - start);
    const std::size_t colon = item.find(':');
    if (!item.empty()) {
      out.emplace_back(item.substr(0, colon),
                       colon == std::string::npos ? 0 : std::stoul(item.substr(colon + 1)));
    }
    start = comma + 1;
  }
  return out;
}

Args parseArgs(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw ConfigError(s + " needs a value");
      return argv[++i];
    };
    if (s == "--out")
      a.out = value();
    else if (s == "--methods")
      a.methods = parseMethods(value());
    else if (s == "--max-frames")
      a.max_frames = std::stoul(value());
    else if (s == "--threads")
      a.threads = std::stoi(value());
    else if (s == "--config")
      a.config = pipeline::loadConfig(value());
    else if (!s.empty() && s[0] == '-')
      throw ConfigError("unknown option " + s);
    else
      a.dataset = s;
  }
  if (a.dataset.empty() || a.out.empty()) {
    throw ConfigError(
        "usage: lintel_bench_odometry DATASET --out DIR [--methods M[:N],...] "
        "[--max-frames N] [--threads T] [--config FILE]");
  }
  return a;
}

std::vector<MethodRun> makeRuns(const Args& args, const CameraIntrinsics& cam,
                                const Pose& T_world_first) {
  const auto factories = methodFactories(args.config);
  std::vector<MethodRun> runs;
  for (const auto& [name, frames] : args.methods) {
    const auto it = factories.find(name);
    if (it == factories.end()) {
      std::string known;
      for (const auto& [k, f] : factories) known += (known.empty() ? "" : ", ") + k;
      throw ConfigError("--methods: unknown method '" + name + "' (known: " + known + ")");
    }
    std::size_t limit = frames;
    if (args.max_frames > 0)
      limit = limit == 0 ? args.max_frames : std::min(limit, args.max_frames);
    runs.push_back({name, limit, it->second(cam, T_world_first), {}, {}, {}, 0});
  }
  return runs;
}

void writeRun(const MethodRun& run, const Args& args, std::size_t dataset_frames) {
  io::writeTumTrajectory(args.out / (run.name + ".txt"), run.trajectory);
  io::writeJson(args.out / (run.name + ".json"),
                {{"method", run.name},
                 {"dataset", args.dataset.string()},
                 {"max_frames", run.max_frames},
                 {"frames", run.trajectory.size()},
                 {"dataset_frames", dataset_frames},
                 {"prefix", run.trajectory.size() < dataset_frames},
                 {"pairs", run.ms.size()},
                 {"failed_pairs", run.failed},
                 {"ms_per_pair_median", median(run.ms)},
                 {"cpu_ms_per_pair_median", median(run.cpu_ms)},
                 {"threads", args.threads}});
  std::printf(
      "%-16s %5zu of %5zu frames, %4zu failed pairs, per pair (median) %8.1f ms, "
      "%8.1f ms CPU\n",
      run.name.c_str(), run.trajectory.size(), dataset_frames, run.failed, median(run.ms),
      median(run.cpu_ms));
}

void run(const Args& args) {
  // One thread for every library unless told otherwise: OpenCV's parallel_for, Open3D's
  // OpenMP loops and TBB (Lintel).
  cv::setNumThreads(args.threads);
  omp_set_num_threads(args.threads);
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(args.threads));
  const auto seq = io::openDataset(args.dataset, args.config.dataset);
  if (seq->size() == 0) throw DataError(args.dataset.string() + ": no frames");
  std::vector<io::StampedPose> reference;
  for (const auto& f : seq->index().frames) {
    if (f.T_world_cam) reference.push_back({f.timestamp, *f.T_world_cam});
  }
  const Pose T_world_first = seq->index().frames.front().T_world_cam.value_or(Pose::Identity());
  std::vector<MethodRun> runs = makeRuns(args, seq->intrinsics(), T_world_first);

  std::size_t needed = 0;  // frames to read: the longest prefix any method wants
  for (const auto& r : runs)
    needed = r.max_frames == 0 ? seq->size() : std::max(needed, r.max_frames);
  std::vector<std::size_t> indices(std::min(needed, seq->size()));
  for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = i;
  std::size_t seen = 0;
  io::forEachFrame(*seq, indices, [&](const Frame& frame) {
    for (auto& r : runs) {
      if (r.wants(seen)) runStep(r, frame);
    }
    ++seen;
  });

  std::filesystem::create_directories(args.out);
  if (!reference.empty()) io::writeTumTrajectory(args.out / "reference.txt", reference);
  std::printf("%s: %zu frames, %zu with a reference pose\n", args.dataset.string().c_str(),
              seq->size(), reference.size());
  for (const auto& r : runs) writeRun(r, args, seq->size());
}

}  // namespace

int main(int argc, char** argv) {
  try {
    run(parseArgs(argc, argv));
  } catch (const lintel::Error& e) {
    std::fprintf(stderr, "lintel_bench_odometry: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lintel_bench_odometry: internal error: %s\n", e.what());
    return 2;
  }
  return 0;
}
