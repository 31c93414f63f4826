# Google Benchmark programs, mirroring src/. Run them from a Release build:
#   build/bench/lintel_bench_sim --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
add_executable(lintel_bench_mapping mapping/bench_mapping.cpp)
target_link_libraries(lintel_bench_mapping PRIVATE lintel benchmark::benchmark)
lintel_warnings(lintel_bench_mapping)

add_executable(lintel_bench_passages passages/bench_passages.cpp)
target_link_libraries(lintel_bench_passages PRIVATE lintel benchmark::benchmark)
lintel_warnings(lintel_bench_passages)

add_executable(lintel_bench_sim sim/bench_renderer.cpp)
target_link_libraries(lintel_bench_sim PRIVATE lintel benchmark::benchmark TBB::tbb opencv_imgcodecs)
lintel_warnings(lintel_bench_sim)

# Plane extraction against OpenCV RgbdPlane and Open3D SegmentPlane on the real frames of
# ../shared/data (skipped when absent): build/bench/lintel_bench_planes ../shared/data
find_package(Open3D REQUIRED)
add_executable(lintel_bench_planes mapping/plane_extraction_bench.cpp)
target_link_libraries(lintel_bench_planes PRIVATE lintel opencv_rgbd Open3D::Open3D)
lintel_warnings(lintel_bench_planes)

# Frame-to-frame RGB-D odometry of the peers (OpenCV RgbdOdometry, RgbdICPOdometry, Open3D
# hybrid) on one dataset, single-threaded: build/bench/lintel_bench_odometry DATASET --out DIR.
# bench/tracking/tracking_bench.sh runs it over simulated walks and the real clips. With
# LINTEL_BENCH_WITH_TRACKER Lintel's tracker (src/lintel/tracking) runs beside them.
option(LINTEL_BENCH_WITH_TRACKER "Also bench Lintel's RgbdTracker (src/lintel/tracking)" OFF)
find_package(OpenMP REQUIRED)
add_executable(lintel_bench_odometry tracking/odometry_peers.cpp)
target_link_libraries(lintel_bench_odometry PRIVATE lintel opencv_rgbd Open3D::Open3D
                      OpenMP::OpenMP_CXX TBB::tbb)
if(LINTEL_BENCH_WITH_TRACKER)
  target_compile_definitions(lintel_bench_odometry PRIVATE LINTEL_BENCH_WITH_TRACKER)
endif()
lintel_warnings(lintel_bench_odometry)

# Tracking speed per frame on a simulated 640 x 480 sequence (docs/tracking.md):
#   build/bench/lintel_bench_tracking --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
add_executable(lintel_bench_tracking tracking/bench_tracking.cpp)
target_link_libraries(lintel_bench_tracking PRIVATE lintel benchmark::benchmark opencv_imgproc)
lintel_warnings(lintel_bench_tracking)

# IFC import (docs/bim.md): a synthetic 10- and 100-door building and the real models of
# ../shared/data/ifc when given: build/bench/lintel_bench_bim ../shared/data/ifc
add_executable(lintel_bench_bim bim/bench_ifc_import.cpp)
target_link_libraries(lintel_bench_bim PRIVATE lintel benchmark::benchmark)
lintel_warnings(lintel_bench_bim)
