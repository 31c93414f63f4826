# Google Benchmark programs, mirroring src/. Run them from a Release build:
#   build/bench/lintel_bench_sim --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
add_executable(lintel_bench_sim sim/bench_renderer.cpp)
target_link_libraries(lintel_bench_sim PRIVATE lintel benchmark::benchmark TBB::tbb opencv_imgcodecs)
lintel_warnings(lintel_bench_sim)
