// Tracking speed on a simulated 640 x 480 sequence (office preset seed 12, noise on): 150
// consecutive frames of the walk (5 s, through the first room and a doorway), rendered once in
// the setup. Each benchmark iteration tracks the whole sequence with a fresh tracker; the
// counters give milliseconds per frame of track() (mean, 95th percentile, worst) and the
// worst frame that follows a keyframe (where a late bundle adjustment would show). The walk
// that comes back (the frames again in reverse) closes loops, with the pose graph in the
// worker; BM_PoseGraph times a global optimisation over 1,000 keyframes.
//   build/bench/lintel_bench_tracking --benchmark_repetitions=3
//   --benchmark_report_aggregates_only=true
#include <algorithm>
#include <chrono>
#include <vector>

#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include "../common/sim_world.hpp"
#include "lintel/core/angles.hpp"
#include "lintel/tracking/features.hpp"
#include "lintel/tracking/pose_graph.hpp"
#include "lintel/tracking/rgbd_tracker.hpp"

namespace {
using namespace lintel;

constexpr std::size_t kFirstFrame = 150, kFrames = 150;

const std::vector<Frame>& sequence() {
  static const std::vector<Frame> frames = [] {
    std::vector<Frame> out;
    for (std::size_t i = kFirstFrame; i < kFirstFrame + kFrames; ++i) {
      Frame f = bench::officeWorld().frame(i);
      f.labels.release();
      f.T_world_cam.reset();
      out.push_back(std::move(f));
    }
    return out;
  }();
  return frames;
}

// The sequence, then its frames again in reverse order (later timestamps): out and back.
const std::vector<Frame>& outAndBack() {
  static const std::vector<Frame> frames = [] {
    std::vector<Frame> out = sequence();
    const std::size_t n = out.size();
    for (std::size_t i = 0; i + 1 < n; ++i) {
      Frame f = out[n - 2 - i];
      f.index = n + i;
      f.timestamp = out[n - 1].timestamp + static_cast<double>(i + 1) / 30.0;
      out.push_back(std::move(f));
    }
    return out;
  }();
  return frames;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

void trackSequence(benchmark::State& state, const tracking::TrackingOptions& options,
                   const std::vector<Frame>& frames = sequence()) {
  const Pose T_first = bench::officeWorld().walk.poses[kFirstFrame];
  std::vector<double> ms, after_keyframe;
  std::size_t keyframes = 0;
  for (auto _ : state) {
    tracking::RgbdTracker tracker(bench::officeWorld().cam, options, T_first);
    bool previous_was_keyframe = false;
    for (const Frame& f : frames) {
      const auto t0 = std::chrono::steady_clock::now();
      const tracking::TrackResult r = tracker.track(f);
      const double dt =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      ms.push_back(dt);
      if (previous_was_keyframe) after_keyframe.push_back(dt);
      previous_was_keyframe = r.keyframe;
      benchmark::DoNotOptimize(r.T_world_cam.data());
    }
    keyframes = tracker.stats().keyframes;
    state.counters["ba_solve_ms_max"] = tracker.timings().ba_solve_ms_max;
    state.counters["ba_wait_ms_max"] = tracker.timings().ba_wait_ms_max;
    state.counters["loops_closed"] = static_cast<double>(tracker.stats().loops_closed);
    state.counters["loop_search_ms_max"] = tracker.timings().loop_search_ms_max;
    state.counters["global_solve_ms_max"] = tracker.timings().global_solve_ms_max;
    state.counters["global_wait_ms_max"] = tracker.timings().global_wait_ms_max;
  }
  double sum = 0;
  for (double x : ms) sum += x;
  state.counters["ms_per_frame"] = ms.empty() ? 0.0 : sum / static_cast<double>(ms.size());
  state.counters["ms_p95"] = percentile(ms, 0.95);
  state.counters["ms_max"] = percentile(ms, 1.0);
  state.counters["ms_max_after_keyframe"] = percentile(after_keyframe, 1.0);
  state.counters["keyframes"] = static_cast<double>(keyframes);
}

void BM_TrackSequence(benchmark::State& state) { trackSequence(state, {}); }

// The same without the back end: what the bundle adjustment costs the tracking thread.
void BM_TrackSequenceWithoutBackEnd(benchmark::State& state) {
  tracking::TrackingOptions o;
  o.ba_iterations = 0;
  trackSequence(state, o);
}

// The bundle adjustment inline (deferred to the next keyframe, on the tracking thread): the
// worst case for a machine without a spare core.
void BM_TrackSequenceInlineBackEnd(benchmark::State& state) {
  tracking::TrackingOptions o;
  o.ba_async = false;
  trackSequence(state, o);
}

// Out and back, so that the return closes loops: the loop search and the pose graph on top of
// the bundle adjustment (the search in the tracking thread, the graph in the worker).
void BM_TrackSequenceComingBack(benchmark::State& state) {
  tracking::TrackingOptions o;
  o.loop_min_keyframe_gap = 10;  // 10 s of walk: fewer keyframes than a real loop's gap
  trackSequence(state, o, outAndBack());
}

// The pose graph of a loop closure over 1,000 keyframes: a ring of 20 m radius drifted by 0.02
// degrees of yaw per keyframe, its last keyframe tied by 20 loops to keyframes along it.
void BM_PoseGraph(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  tracking::PoseGraph graph;
  std::vector<Pose> truth;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    Pose T = Pose::Identity();
    T.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix();
    T.translation() = Eigen::Vector3d(20 * std::cos(a), 20 * std::sin(a), 1.4);
    truth.push_back(T);
  }
  const tracking::Matrix6d information = tracking::relativePoseInformation(0.01, degToRad(0.3));
  graph.poses.push_back(truth[0]);
  for (int i = 1; i < n; ++i) {
    Pose step = truth[i - 1].inverse() * truth[i];
    step.linear() = step.linear() * Eigen::AngleAxisd(degToRad(0.02), Eigen::Vector3d::UnitZ()).matrix();
    graph.poses.push_back(graph.poses.back() * step);
    graph.edges.push_back({i - 1, i, step, information, false});
  }
  for (int k = 0; k < 20; ++k) {
    const int from = k * n / 20;
    graph.edges.push_back({from, n - 1, truth[from].inverse() * truth[n - 1], information, true});
  }
  graph.fixed.assign(n, 0);
  graph.fixed[0] = 1;
  double solve_ms = 0;
  for (auto _ : state) {
    const tracking::PoseGraphResult r = tracking::solvePoseGraph(graph);
    benchmark::DoNotOptimize(r.poses.data());
    solve_ms = r.solve_ms;
    state.counters["final_error_m"] = translationDistance(r.poses.back(), truth.back());
  }
  state.counters["solve_ms"] = solve_ms;
}

// ORB extraction alone, per frame.
void BM_FeatureExtraction(benchmark::State& state) {
  const auto& frames = sequence();
  const tracking::FeatureExtractor extractor(bench::officeWorld().cam, tracking::TrackingOptions{});
  std::vector<cv::Mat> grey(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i)
    cv::cvtColor(frames[i].rgb, grey[i], cv::COLOR_BGR2GRAY);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % frames.size();
    benchmark::DoNotOptimize(extractor.extract(grey[k], frames[k].depth).size());
  }
}

}  // namespace

BENCHMARK(BM_TrackSequence)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_TrackSequenceWithoutBackEnd)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_TrackSequenceInlineBackEnd)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_TrackSequenceComingBack)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_PoseGraph)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FeatureExtraction)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
