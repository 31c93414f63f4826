// Simulator speed at 640 x 480: rendering (ray casting, shading, noise, labels) without image
// encoding, the PNG encoding of one frame, and both together as `lintel simulate` does them.
#include <vector>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <opencv2/imgcodecs.hpp>

#include "lintel/io/image_io.hpp"
#include "lintel/sim/presets.hpp"
#include "lintel/sim/renderer.hpp"
#include "lintel/sim/simulate.hpp"
#include "lintel/sim/walk.hpp"

namespace {
using namespace lintel;

struct Fixture {
  sim::FloorPlan plan = sim::makePreset("office", 7);
  sim::Scene scene{plan};
  sim::Walk walk = sim::planWalk(plan, sim::WalkOptions{}, 30.0, 7);
  CameraIntrinsics cam = sim::intrinsicsOf(sim::CameraOptions{});
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// range(0): worker threads (1 = one core, 2 = both cores of this machine).
void renderFrames(benchmark::State& state, bool noise) {
  Fixture& f = fixture();
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(state.range(0)));
  sim::SensorOptions sensor;
  sensor.enabled = noise;
  const sim::Renderer renderer(f.scene, f.cam, sensor, sim::SegmentationOptions{}, 7);
  std::size_t i = 0;
  sim::RenderedFrame frame;
  for (auto _ : state) {
    renderer.render(f.walk.poses[(i * 37) % f.walk.poses.size()], i, frame);
    benchmark::DoNotOptimize(frame.depth.data);
    ++i;
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RenderNoiseOn(benchmark::State& state) { renderFrames(state, true); }
void BM_RenderNoiseOff(benchmark::State& state) { renderFrames(state, false); }

std::vector<unsigned char> encode(const cv::Mat& m, int level, int strategy) {
  std::vector<unsigned char> bytes;
  cv::imencode(".png", m, bytes,
               {cv::IMWRITE_PNG_COMPRESSION, level, cv::IMWRITE_PNG_STRATEGY, strategy});
  return bytes;
}

// Encoding the four PNGs of one frame on one core; range(0): zlib level, range(1): strategy
// (0 default, 1 filtered, 2 Huffman only, 3 RLE). Counter "MB": bytes written per frame.
void BM_EncodeFrame(benchmark::State& state) {
  Fixture& f = fixture();
  const sim::Renderer renderer(f.scene, f.cam, sim::SensorOptions{}, sim::SegmentationOptions{}, 7);
  const auto frame = renderer.render(f.walk.poses[f.walk.poses.size() / 3], 3);
  const cv::Mat depth16 = io::depthToRaw16(frame.depth, 5000.0);
  const int level = static_cast<int>(state.range(0)), strategy = static_cast<int>(state.range(1));
  std::size_t bytes = 0;
  for (auto _ : state) {
    bytes = encode(frame.rgb, level, strategy).size() + encode(depth16, level, strategy).size() +
            encode(frame.labels, level, strategy).size() +
            encode(frame.instances, level, strategy).size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_RenderNoiseOn)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderNoiseOff)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EncodeFrame)
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({1, 3})
    ->Args({0, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_MAIN();
