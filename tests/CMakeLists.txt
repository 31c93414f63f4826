include(GoogleTest)
add_executable(lintel_tests
  core/test_camera.cpp
  core/test_plane.cpp
  io/test_bad_input.cpp
  io/test_config.cpp
  io/test_floorplan_svg.cpp
  io/test_frame_folder_reader.cpp
  io/test_tum_reader.cpp
  eval/test_passage_metrics.cpp
  eval/test_route_metrics.cpp
  eval/test_structure_metrics.cpp
  eval/test_topology_metrics.cpp
  eval/test_trajectory_metrics.cpp
  io/test_writers.cpp
  mapping/test_structural_map.cpp
  passages/test_passages.cpp
  perception/test_organized_planes.cpp
  perception/test_plane_segments.cpp
  sim/test_floorplan.cpp
  sim/test_renderer.cpp
  sim/test_simulate.cpp
  sim/test_walk.cpp
  topology/test_topology.cpp
  tracking/test_local_ba.cpp
  tracking/test_pose_refinement.cpp
  tracking/test_tracker.cpp
  tracking/test_tracking_parts.cpp
)
target_link_libraries(lintel_tests PRIVATE lintel GTest::gtest_main opencv_imgcodecs TBB::tbb Ceres::ceres)
target_compile_definitions(lintel_tests PRIVATE
  LINTEL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LINTEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
lintel_warnings(lintel_tests)
gtest_discover_tests(lintel_tests DISCOVERY_TIMEOUT 60)

# The CLI as a user meets it: exit codes and one-line errors.
add_test(NAME cli.end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/cli_test.sh $<TARGET_FILE:lintel_cli>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data)

# Development driver for the tracker (not a test): tracks a dataset folder, writes TUM
# trajectories and prints ATE / RPE against the dataset's poses.
add_executable(lintel_track_dataset tracking/track_dataset.cpp)
target_link_libraries(lintel_track_dataset PRIVATE lintel spdlog::spdlog)
lintel_warnings(lintel_track_dataset)
