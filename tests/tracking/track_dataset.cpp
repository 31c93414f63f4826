// Development driver (not a test): runs the tracker over a dataset folder, writes the TUM
// trajectories (real-time and refined) and, when the dataset has poses, prints ATE (rigid
// Umeyama alignment, as the TUM tools) and RPE over 1 s.
//   build/tests/lintel_track_dataset DATASET OUT_PREFIX [--config FILE] [--frames N] [--quiet]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>
#include <Eigen/Geometry>

#include "lintel/io/frame_source.hpp"
#include "lintel/io/trajectory.hpp"
#include "lintel/pipeline/config.hpp"
#include "lintel/tracking/rgbd_tracker.hpp"

namespace {
using namespace lintel;

struct Metrics {
  double ate = 0, rpe_t = 0, rpe_r_deg = 0;
  int n = 0;
};

// Pairs estimate and ground truth by frame index; ATE after a rigid alignment, RPE over 1 s.
Metrics evaluate(const std::vector<std::pair<double, Pose>>& est,
                 const std::vector<std::optional<Pose>>& gt,
                 const std::vector<std::size_t>& index) {
  Metrics m;
  std::vector<Eigen::Vector3d> a, b;
  std::vector<Pose> pe, pg;
  std::vector<double> ts;
  for (std::size_t i = 0; i < est.size(); ++i) {
    if (!gt[index[i]]) continue;
    a.push_back(est[i].second.translation());
    b.push_back(gt[index[i]]->translation());
    pe.push_back(est[i].second);
    pg.push_back(*gt[index[i]]);
    ts.push_back(est[i].first);
  }
  m.n = static_cast<int>(a.size());
  if (a.size() < 3) return m;
  Eigen::Matrix3Xd A(3, a.size()), B(3, b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    A.col(i) = a[i];
    B.col(i) = b[i];
  }
  const Eigen::Matrix4d T = Eigen::umeyama(A, B, false);
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    s += ((T.topLeftCorner<3, 3>() * a[i] + T.topRightCorner<3, 1>()) - b[i]).squaredNorm();
  }
  m.ate = std::sqrt(s / a.size());
  double st = 0, sr = 0;
  int pairs = 0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < pe.size(); ++i) {
    while (j < pe.size() && ts[j] < ts[i] + 1.0 - 1e-6) ++j;
    if (j >= pe.size()) break;
    const Pose E = (pg[i].inverse() * pg[j]).inverse() * (pe[i].inverse() * pe[j]);
    st += E.translation().squaredNorm();
    sr += std::pow(Eigen::AngleAxisd(E.linear()).angle() * 180.0 / M_PI, 2);
    ++pairs;
  }
  if (pairs) {
    m.rpe_t = std::sqrt(st / pairs);
    m.rpe_r_deg = std::sqrt(sr / pairs);
  }
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s DATASET OUT_PREFIX [--config FILE] [--frames N] [--quiet]\n",
                 argv[0]);
    return 2;
  }
  std::string config_file;
  std::size_t max_frames = 0;
  for (int i = 3; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--config") && i + 1 < argc)
      config_file = argv[++i];
    else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc)
      max_frames = std::stoul(argv[++i]);
    else if (!std::strcmp(argv[i], "--quiet"))
      spdlog::set_level(spdlog::level::err);
    else if (!std::strcmp(argv[i], "--debug"))
      spdlog::set_level(spdlog::level::debug);
  }
  try {
    const pipeline::Config config =
        config_file.empty() ? pipeline::Config{} : pipeline::loadConfig(config_file);
    const auto seq = io::openDataset(argv[1], config.dataset);
    const std::size_t n = max_frames ? std::min(max_frames, seq->size()) : seq->size();
    std::vector<std::optional<Pose>> gt(n);
    const std::optional<Pose> first_pose = seq->read(0).T_world_cam;
    const Pose T_first = first_pose ? *first_pose : Pose::Identity();
    tracking::RgbdTracker tracker(seq->intrinsics(), config.tracking, T_first);
    std::vector<std::pair<double, Pose>> realtime;
    std::vector<std::size_t> realtime_index;
    std::vector<double> ms;
    int statuses[5] = {0, 0, 0, 0, 0};
    std::FILE* log = std::fopen((std::string(argv[2]) + ".frames.tsv").c_str(), "w");
    std::fprintf(log, "frame\tstatus\tkeyframe\tinliers\tdense\tms\terr_t\terr_deg\tevents\n");
    for (std::size_t i = 0; i < n; ++i) {
      Frame frame = seq->read(i);
      gt[i] = frame.T_world_cam;
      frame.T_world_cam.reset();
      frame.labels.release();
      frame.instances.release();
      const auto t0 = std::chrono::steady_clock::now();
      const tracking::TrackResult r = tracker.track(frame);
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      ++statuses[static_cast<int>(r.status)];
      // Error against the dataset's pose, in the world frame the tracker started in.
      double err_t = -1, err_r = -1;
      if (gt[i]) {
        err_t = (r.T_world_cam.translation() - gt[i]->translation()).norm();
        err_r = Eigen::AngleAxisd(r.T_world_cam.linear().transpose() * gt[i]->linear()).angle() *
                180 / M_PI;
      }
      std::string events;
      for (auto e : r.events) events += std::string(tracking::toString(e)) + ",";
      std::fprintf(log, "%zu\t%s\t%d\t%d\t%d\t%.1f\t%.4f\t%.3f\t%s\n", i,
                   tracking::toString(r.status), r.keyframe, r.inliers, r.dense_matches, ms.back(),
                   err_t, err_r, events.c_str());
      if (r.tracked() || r.status == tracking::TrackStatus::kReinitialised) {
        realtime.emplace_back(frame.timestamp, r.T_world_cam);
        realtime_index.push_back(i);
      }
    }
    std::fclose(log);
    std::vector<std::pair<double, Pose>> refined;
    std::vector<std::size_t> refined_index;
    for (const auto& fp : tracker.framePoses()) {
      refined.emplace_back(fp.timestamp, fp.T_world_cam);
      refined_index.push_back(fp.frame_index);
    }
    auto write = [](const std::string& file, const std::vector<std::pair<double, Pose>>& poses) {
      std::vector<io::StampedPose> out;
      for (const auto& [t, T] : poses) out.push_back({t, T});
      io::writeTumTrajectory(file, out);
    };
    write(std::string(argv[2]) + ".realtime.txt", realtime);
    write(std::string(argv[2]) + ".refined.txt", refined);
    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    double total = 0;
    for (double x : ms) total += x;
    const auto& s = tracker.stats();
    std::printf("frames %zu  ms/frame mean %.2f median %.2f p95 %.2f max %.2f\n", n, total / n,
                sorted[n / 2], sorted[n * 95 / 100], sorted.back());
    std::printf("status ok %d lost %d relocalised %d reinitialised %d skipped %d\n", statuses[0],
                statuses[1], statuses[2], statuses[3], statuses[4]);
    std::printf(
        "keyframes %zu  BA %zu  dense-only %zu  feature-only %zu  jumps %zu  no_depth %zu  black "
        "%zu  depth_scale %zu\n",
        s.keyframes, s.bundle_adjustments, s.dense_only_frames, s.feature_only_frames, s.jumps,
        s.no_depth, s.black_colour, s.depth_scale);
    const auto& tm = tracker.timings();
    std::printf("BA solve ms total %.0f max %.1f  wait ms total %.1f max %.1f\n",
                tm.ba_solve_ms_total, tm.ba_solve_ms_max, tm.ba_wait_ms_total, tm.ba_wait_ms_max);
    const Metrics a = evaluate(realtime, gt, realtime_index);
    const Metrics b = evaluate(refined, gt, refined_index);
    std::printf("realtime ATE %.4f m  RPE(1s) %.4f m %.3f deg  (%d poses)\n", a.ate, a.rpe_t,
                a.rpe_r_deg, a.n);
    std::printf("refined  ATE %.4f m  RPE(1s) %.4f m %.3f deg  (%d poses)\n", b.ate, b.rpe_t,
                b.rpe_r_deg, b.n);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
