// Mapping speed on simulated 640 x 480 keyframes with labels (office preset, noise on): each
// stage on its own, the whole keyframe step, the geometric path's door cues, and how the per-keyframe time grows from the first
// 100 keyframes to keyframes 900-1000 of one long walk (with the process's peak memory).
//   build/bench/lintel_bench_mapping --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "../common/sim_world.hpp"
#include "lintel/core/keyframe_rule.hpp"
#include "lintel/core/scoped_timer.hpp"
#include "lintel/mapping/door_cues.hpp"
#include "lintel/mapping/mapper.hpp"
#include "lintel/mapping/structural_map.hpp"
#include "lintel/perception/plane_perception.hpp"
#include "lintel/perception/plane_segments.hpp"

namespace {
using namespace lintel;

bench::SimWorld& world() { return bench::officeWorld(); }
using bench::sampleFrames;

void BM_ExtractPoints(benchmark::State& state) {
  const auto& frames = sampleFrames();
  std::size_t i = 0;
  for (auto _ : state) {
    const Frame& f = frames[i++ % frames.size()];
    benchmark::DoNotOptimize(
        perception::extractSemanticPoints(f, world().cam, *f.T_world_cam, {}).by_class[1].size());
  }
}

void BM_DownsampleAndPlanes(benchmark::State& state) {
  const auto& frames = sampleFrames();
  std::vector<perception::SemanticPoints> points;
  for (const auto& f : frames)
    points.push_back(perception::extractSemanticPoints(f, world().cam, *f.T_world_cam, {}));
  const perception::PerceptionOptions o;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % frames.size();
    std::size_t planes = 0;
    for (SemanticClass c : {SemanticClass::kWall, SemanticClass::kFloor, SemanticClass::kDoor}) {
      const auto reduced = perception::voxelDownsample(points[k].of(c), o.voxel_size);
      planes += perception::extractPlanes(reduced, c, o.min_plane_points, o, k,
                                          frames[k].T_world_cam->translation().cast<float>())
                    .size();
    }
    benchmark::DoNotOptimize(planes);
  }
}

// Perception and mapping of keyframes (no passages), with the keyframe rule of the pipeline,
// timing each keyframe's two stages together.
struct KeyframeMapper {
  KeyframeRule rule;
  perception::PlanePerception perception;
  mapping::Mapper mapper;
  std::vector<Pose> keyframes;
  std::vector<double> milliseconds;

  KeyframeMapper(const mapping::MappingOptions& m)
      : rule{m.keyframe_translation, m.keyframe_rotation_deg},
        perception(world().cam, {}),
        mapper(m) {}
  bool add(const Frame& f, const Pose& T_world_cam) {
    if (!keyframes.empty() && !rule.due(keyframes.back(), T_world_cam)) return false;
    keyframes.push_back(T_world_cam);
    double& ms = milliseconds.emplace_back(0.0);
    ScopedTimer timer(ms);
    mapper.integrate(perception.perceive(f, T_world_cam, keyframes.size() - 1),
                     keyframes.size() - 1, T_world_cam);
    return true;
  }
};

// The whole keyframe step, on a map that already holds the office.
void BM_KeyframeStep(benchmark::State& state) {
  const auto& frames = sampleFrames();
  mapping::MappingOptions m;
  m.keyframe_translation = 1e-9;  // every frame a keyframe
  KeyframeMapper mapper(m);
  for (const auto& f : frames) mapper.add(f, *f.T_world_cam);
  std::size_t i = 0;
  for (auto _ : state) {
    const Frame& f = frames[i++ % frames.size()];
    benchmark::DoNotOptimize(mapper.add(f, *f.T_world_cam));
  }
}

// The geometric path's door cues (mapping::DoorCues, issue 15) of one keyframe, against the map
// the geometric path built from the sample frames with their labels withheld: the cost the cues
// add to a keyframe (docs/doors.md; budget 3 ms).
void BM_DoorCues(benchmark::State& state) {
  const auto& frames = sampleFrames();
  perception::PerceptionOptions p;
  p.labels = "off";
  mapping::MappingOptions m;
  const perception::PlanePerception perception(world().cam, p);
  mapping::Mapper mapper(m);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    mapper.integrate(perception.perceive(frames[k], *frames[k].T_world_cam, k), k,
                     *frames[k].T_world_cam);
  }
  const mapping::DoorCues cues(world().cam, m);
  std::size_t i = 0, leaves = 0;
  for (auto _ : state) {
    const Frame& f = frames[i++ % frames.size()];
    leaves += cues.find(f, *f.T_world_cam, mapper.map()).size();
  }
  state.counters["walls"] = static_cast<double>(mapper.map().reportedWalls().size());
  state.counters["leaves_per_keyframe"] =
      benchmark::Counter(static_cast<double>(leaves) / static_cast<double>(i));
}

double peakRssMb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// 1000 keyframes: the office walk twice (the second pass revisits every wall), keyframes every
// 5 cm so that one walk holds enough of them.
void BM_ScalingTo1000Keyframes(benchmark::State& state) {
  for (auto _ : state) {
    mapping::MappingOptions m;
    m.keyframe_translation = 0.05;
    m.keyframe_rotation_deg = 5.0;
    KeyframeMapper mapper(m);
    const std::size_t n = world().walk.poses.size();
    for (std::size_t k = 0; mapper.keyframes.size() < 1000 && k < 4 * n; ++k) {
      const std::size_t i = (k / n) % 2 == 0 ? k % n : n - 1 - k % n;  // there and back
      state.PauseTiming();
      const Frame f = world().frame(i);
      state.ResumeTiming();
      mapper.add(f, *f.T_world_cam);
    }
    std::vector<double> first, last;
    const auto& t = mapper.milliseconds;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (k < 100) first.push_back(t[k]);
      if (k >= 900 && k < 1000) last.push_back(t[k]);
    }
    state.counters["keyframes"] = static_cast<double>(t.size());
    state.counters["median_ms_kf_0_100"] = median(first);
    state.counters["median_ms_kf_900_1000"] = median(last);
    state.counters["ratio"] = median(first) > 0 ? median(last) / median(first) : 0;
    state.counters["walls"] = static_cast<double>(mapper.mapper.map().walls().size());
    state.counters["peak_rss_MB"] = peakRssMb();
  }
}

}  // namespace

BENCHMARK(BM_ExtractPoints)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DownsampleAndPlanes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KeyframeStep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DoorCues)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScalingTo1000Keyframes)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_MAIN();
