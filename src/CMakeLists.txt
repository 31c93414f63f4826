# The lintel library: one static library per layer (docs/architecture.md), lowest first. A layer
# may use the layers listed before it and none after: each layer compiles against an include
# folder that holds only its own headers and those below it, so a layer that includes one above
# fails to build. Users link the one target lintel::lintel, which brings every layer.
set(LINTEL_LAYERS core io sim perception tracking mapping passages topology pipeline eval bim view)

set(lintel_layer_targets "")
set(lintel_visible_layers "")
# lintel_layer(NAME SOURCES ... [USES layers...] [PUBLIC libs...] [PRIVATE libs...])
# USES narrows what the layer sees to the lower layers named (default: all of them); the layers
# above still see it and everything below it.
function(lintel_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;USES;PUBLIC;PRIVATE" ${ARGN})
  list(GET LINTEL_LAYERS ${lintel_layer_index} expected)
  if(NOT name STREQUAL expected)
    message(FATAL_ERROR "lintel_layer: layer '${name}' declared out of order (expected '${expected}')")
  endif()
  set(uses ${lintel_visible_layers})
  if(ARG_USES)
    foreach(layer IN LISTS ARG_USES)
      if(NOT layer IN_LIST lintel_visible_layers)
        message(FATAL_ERROR "lintel_layer: layer '${name}' uses '${layer}', which is not below it")
      endif()
    endforeach()
    set(uses ${ARG_USES})
  endif()
  # The include folder of this layer: symbolic links to its own and the lower layers' headers.
  set(root ${CMAKE_CURRENT_BINARY_DIR}/layer_include/${name})
  file(MAKE_DIRECTORY ${root}/lintel)
  foreach(layer IN LISTS uses ITEMS ${name})
    if(NOT EXISTS ${root}/lintel/${layer})
      file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/lintel/${layer} ${root}/lintel/${layer} SYMBOLIC)
    endif()
  endforeach()
  set(used_targets "")
  foreach(layer IN LISTS uses)
    list(APPEND used_targets lintel_${layer})
  endforeach()

  set(target lintel_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  target_include_directories(${target} PRIVATE ${root})
  target_link_libraries(${target} PUBLIC ${used_targets} ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  lintel_warnings(${target})

  math(EXPR next "${lintel_layer_index} + 1")
  set(lintel_layer_index ${next} PARENT_SCOPE)
  set(lintel_visible_layers ${lintel_visible_layers} ${name} PARENT_SCOPE)
  set(lintel_layer_targets ${lintel_layer_targets} ${target} PARENT_SCOPE)
endfunction()
set(lintel_layer_index 0)

lintel_layer(core
  SOURCES
    lintel/core/camera.cpp
    lintel/core/frame.cpp
    lintel/core/plane.cpp
    lintel/core/plane_accumulator.cpp
    lintel/core/scene_graph.cpp
    lintel/core/semantic.cpp
    lintel/core/vocabulary.cpp
  PUBLIC Eigen3::Eigen opencv_core nlohmann_json::nlohmann_json)

lintel_layer(io
  SOURCES
    lintel/io/atomic_write.cpp
    lintel/io/camera_yaml.cpp
    lintel/io/class_map.cpp
    lintel/io/dataset.cpp
    lintel/io/dataset_info.cpp
    lintel/io/floorplan_svg.cpp
    lintel/io/frame_stream.cpp
    lintel/io/image_io.cpp
    lintel/io/json_fields.cpp
    lintel/io/json_io.cpp
    lintel/io/label_folder.cpp
    lintel/io/map_report.cpp
    lintel/io/output_folder.cpp
    lintel/io/options_yaml.cpp
    lintel/io/ply.cpp
    lintel/io/png_check.cpp
    lintel/io/scene_graph_json.cpp
    lintel/io/segmenter_yaml.cpp
    lintel/io/text_file.cpp
    lintel/io/trajectory.cpp
    lintel/io/tum_writer.cpp
    lintel/io/yaml_util.cpp
  PUBLIC opencv_imgcodecs
  PRIVATE spdlog::spdlog yaml-cpp)

lintel_layer(sim
  SOURCES
    lintel/sim/floorplan.cpp
    lintel/sim/floorplan_json.cpp
    lintel/sim/ground_truth_json.cpp
    lintel/sim/presets.cpp
    lintel/sim/renderer.cpp
    lintel/sim/room_path.cpp
    lintel/sim/scene.cpp
    lintel/sim/simulate.cpp
    lintel/sim/walk.cpp
  PRIVATE opencv_imgproc TBB::tbb embree)

lintel_layer(perception
  SOURCES
    lintel/perception/organized_planes.cpp
    lintel/perception/plane_perception.cpp
    lintel/perception/plane_segments.cpp
    lintel/perception/segmenter.cpp
  PRIVATE opencv_dnn opencv_imgproc)

# Lintel's RGB-D tracker (docs/tracking.md): geometry from core, nothing else of Lintel's.
lintel_layer(tracking
  SOURCES
    lintel/tracking/dense.cpp
    lintel/tracking/features.cpp
    lintel/tracking/frame_checks.cpp
    lintel/tracking/local_ba.cpp
    lintel/tracking/loop_closure.cpp
    lintel/tracking/map.cpp
    lintel/tracking/matching.cpp
    lintel/tracking/pose_graph.cpp
    lintel/tracking/pose_refinement.cpp
    lintel/tracking/rgbd_tracker.cpp
    lintel/tracking/structure_factors.cpp
  USES core
  PUBLIC opencv_features2d
  PRIVATE opencv_imgproc opencv_calib3d Ceres::ceres spdlog::spdlog)

lintel_layer(mapping
  SOURCES
    lintel/mapping/door_cues.cpp
    lintel/mapping/gravity.cpp
    lintel/mapping/mapper.cpp
    lintel/mapping/structural_map.cpp
    lintel/mapping/support_grid.cpp
    lintel/mapping/wall_acceptance.cpp
  PRIVATE spdlog::spdlog)

lintel_layer(passages
  SOURCES
    lintel/passages/door_extent.cpp
    lintel/passages/openings.cpp
    lintel/passages/passage_detector.cpp
    lintel/passages/traversal.cpp
    lintel/passages/wall_evidence.cpp)

lintel_layer(topology
  SOURCES
    lintel/topology/rooms.cpp
    lintel/topology/route.cpp
  PUBLIC opencv_imgproc)

lintel_layer(pipeline
  SOURCES
    lintel/pipeline/config.cpp
    lintel/pipeline/map_dataset.cpp
    lintel/pipeline/scene_graph_builder.cpp
    lintel/pipeline/structural_pipeline.cpp
    lintel/pipeline/structure_views.cpp
  PRIVATE spdlog::spdlog)

lintel_layer(eval
  SOURCES
    lintel/eval/passage_metrics.cpp
    lintel/eval/route_metrics.cpp
    lintel/eval/structure_metrics.cpp
    lintel/eval/topology_metrics.cpp
    lintel/eval/trajectory_metrics.cpp)

# Building models (docs/bim.md): IFC import with IfcPlusPlus, kept private to this layer.
lintel_layer(bim
  SOURCES
    lintel/bim/building_model.cpp
    lintel/bim/check_report.cpp
    lintel/bim/ifc_export.cpp
    lintel/bim/ifc_import.cpp
    lintel/bim/model_check.cpp
    lintel/bim/plan_geometry.cpp
    lintel/bim/storey_plan.cpp
  PRIVATE IfcPlusPlus::IfcPlusPlus opencv_imgproc)

# What `lintel view` puts into its page (docs/viewer.md): the scene graph as world geometry and
# the routes between its rooms. The page's own code is the viewer/ folder (JavaScript, npm).
lintel_layer(view
  SOURCES
    lintel/view/scene_view.cpp
  USES core io topology
  PRIVATE TBB::tbb)

# The one target users link: every layer, and the whole include tree.
add_library(lintel INTERFACE)
add_library(lintel::lintel ALIAS lintel)
target_include_directories(lintel INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lintel INTERFACE ${lintel_layer_targets})
set(LINTEL_LAYER_TARGETS ${lintel_layer_targets} PARENT_SCOPE)
