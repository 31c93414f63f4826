# The lintel library: one target, sources grouped by layer (core, io, stages); see
# docs/architecture.md.
add_library(lintel
  lintel/core/camera.cpp
  lintel/core/frame.cpp
  lintel/core/plane.cpp
  lintel/core/plane_accumulator.cpp
  lintel/core/scene_graph.cpp
  lintel/core/semantic.cpp
  lintel/eval/passage_metrics.cpp
  lintel/eval/route_metrics.cpp
  lintel/eval/structure_metrics.cpp
  lintel/eval/topology_metrics.cpp
  lintel/io/atomic_write.cpp
  lintel/io/camera_yaml.cpp
  lintel/io/class_map.cpp
  lintel/io/config.cpp
  lintel/io/dataset.cpp
  lintel/io/dataset_info.cpp
  lintel/io/floorplan_json.cpp
  lintel/io/floorplan_svg.cpp
  lintel/io/ground_truth_json.cpp
  lintel/io/json_fields.cpp
  lintel/io/frame_stream.cpp
  lintel/io/image_io.cpp
  lintel/io/json_io.cpp
  lintel/io/ply.cpp
  lintel/io/scene_graph_json.cpp
  lintel/io/text_file.cpp
  lintel/io/trajectory.cpp
  lintel/io/yaml_util.cpp
  lintel/mapping/gravity.cpp
  lintel/mapping/mapper.cpp
  lintel/mapping/structural_map.cpp
  lintel/mapping/support_grid.cpp
  lintel/passages/openings.cpp
  lintel/passages/passage_detector.cpp
  lintel/passages/traversal.cpp
  lintel/passages/wall_evidence.cpp
  lintel/perception/organized_planes.cpp
  lintel/perception/plane_segments.cpp
  lintel/pipeline/structural_pipeline.cpp
  lintel/topology/rooms.cpp
  lintel/topology/route.cpp
  lintel/sim/box_room.cpp
  lintel/sim/floorplan.cpp
  lintel/sim/presets.cpp
  lintel/sim/renderer.cpp
  lintel/sim/scene.cpp
  lintel/sim/simulate.cpp
  lintel/sim/walk.cpp
  lintel/tracking/dense.cpp
  lintel/tracking/features.cpp
  lintel/tracking/frame_checks.cpp
  lintel/tracking/local_ba.cpp
  lintel/tracking/map.cpp
  lintel/tracking/matching.cpp
  lintel/tracking/pose_refinement.cpp
  lintel/tracking/rgbd_tracker.cpp
)
add_library(lintel::lintel ALIAS lintel)
target_include_directories(lintel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lintel
  PUBLIC Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json
  PRIVATE spdlog::spdlog yaml-cpp TBB::tbb embree opencv_features2d opencv_calib3d Ceres::ceres)
lintel_warnings(lintel)
