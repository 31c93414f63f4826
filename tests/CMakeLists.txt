include(GoogleTest)
add_executable(lintel_tests
  bim/test_ifc_import.cpp
  bim/test_model_check.cpp
  bim/test_plan_geometry.cpp
  bim/test_storey_plan.cpp
  core/test_camera.cpp
  core/test_plane.cpp
  io/box_room.cpp
  io/test_bad_input.cpp
  pipeline/test_config.cpp
  pipeline/test_map_dataset.cpp
  pipeline/test_segmented_mapping.cpp
  io/test_floorplan_svg.cpp
  io/test_output_folder.cpp
  io/test_scene_graph_json.cpp
  io/test_frame_folder_reader.cpp
  io/test_tum_reader.cpp
  io/test_rgbd_pair.cpp
  io/test_segmenter_yaml.cpp
  eval/test_passage_metrics.cpp
  eval/test_route_metrics.cpp
  eval/test_structure_metrics.cpp
  eval/test_topology_metrics.cpp
  eval/test_trajectory_metrics.cpp
  io/test_scene_graph_versions.cpp
  io/test_writers.cpp
  mapping/test_door_cues.cpp
  mapping/test_structural_map.cpp
  mapping/test_wall_acceptance.cpp
  passages/test_door_extent.cpp
  passages/test_passages.cpp
  perception/test_organized_planes.cpp
  perception/test_plane_segments.cpp
  perception/test_segmenter.cpp
  sim/test_door_look.cpp
  sim/test_floorplan.cpp
  sim/test_renderer.cpp
  sim/test_simulate.cpp
  sim/test_walk.cpp
  topology/test_topology.cpp
  tracking/test_local_ba.cpp
  tracking/test_loop_closure.cpp
  tracking/test_structure_factors.cpp
  tracking/test_pose_refinement.cpp
  tracking/test_tracker.cpp
  tracking/test_tracking_parts.cpp
  view/test_scene_view.cpp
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

# The layers are enforced by the build (src/CMakeLists.txt): compiled as part of the mapping
# layer, a source sees perception's headers but not those of passages, a layer above it.
set(mapping_layer_include ${PROJECT_BINARY_DIR}/src/layer_include/mapping)
add_test(NAME layers.lower_layer_is_visible
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${mapping_layer_include}
                 ${CMAKE_CURRENT_SOURCE_DIR}/layers/includes_lower_layer.cpp)
add_test(NAME layers.higher_layer_is_refused
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${mapping_layer_include}
                 ${CMAKE_CURRENT_SOURCE_DIR}/layers/includes_higher_layer.cpp)
set_tests_properties(layers.higher_layer_is_refused PROPERTIES
                     PASS_REGULAR_EXPRESSION "lintel/passages/passage_options.hpp: No such file")
# The tracker sees core and nothing else of Lintel's, not even the layers below it.
add_test(NAME layers.tracking_sees_only_core
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_BINARY_DIR}/src/layer_include/tracking
                 ${CMAKE_CURRENT_SOURCE_DIR}/layers/tracking_includes_io.cpp)
set_tests_properties(layers.tracking_sees_only_core PROPERTIES
                     PASS_REGULAR_EXPRESSION "lintel/io/frame_source.hpp: No such file")

# Random mutations of every input format, a short fixed-seed run (about 40 s): no crash, no
# multi-line error, no library printing its own line. A longer run:
#   python3 tests/apps/mutate_inputs.py --lintel build/lintel --count 3000 --seed 12
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME cli.mutate_inputs
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/apps/mutate_inputs.py
                 --lintel $<TARGET_FILE:lintel_cli> --count 40 --seed 1 --timeout 60)
set_tests_properties(cli.mutate_inputs PROPERTIES TIMEOUT 300)
# Killed mid-write: lintel map SIGKILLed 50 times at random moments over a complete earlier map;
# the folder must always hold one complete set of outputs (docs/reliability.md).
add_test(NAME cli.killed_mid_write
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/apps/kill_outputs.py
                 $<TARGET_FILE:lintel_cli> --kills 50 --seed 1)
set_tests_properties(cli.killed_mid_write PROPERTIES TIMEOUT 300 COST 80)

# Interrupted: SIGINT during lintel simulate, SIGTERM during lintel map --track; each stops,
# exits 128 + the signal with one line, leaves no staging folder and no changed output.
add_test(NAME cli.interrupted
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/apps/interrupt_test.py
                 $<TARGET_FILE:lintel_cli>)
set_tests_properties(cli.interrupted PROPERTIES TIMEOUT 300 COST 40)

# Disk full (a 2 MiB tmpfs that fills up) and read-only output folders: one error line naming
# the file or folder, nothing half-written, an earlier map unchanged. Needs root or an
# unprivileged user namespace to mount the tmpfs; skipped (77) where neither exists.
add_test(NAME cli.disk_faults
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/apps/disk_faults.py
                 $<TARGET_FILE:lintel_cli>)
set_tests_properties(cli.disk_faults PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

# Pathological but well-formed input: a 20,000 x 20,000 PNG (refused before decoding), a
# million-pose trajectory, 100,000 walls, 50,000 frames: each works or fails with one line, under
# a memory bound (tests/apps/pathological_inputs.py prints the table; about 40 s).
add_test(NAME cli.pathological_inputs
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/apps/pathological_inputs.py
                 $<TARGET_FILE:lintel_cli>)
set_tests_properties(cli.pathological_inputs PROPERTIES TIMEOUT 300 COST 60)

# The longest tests first (ctest starts higher costs first; a clean checkout has no timings of
# its own): the shell test last would leave one core idle for its minutes under ASan.
set_tests_properties(cli.end_to_end PROPERTIES COST 300)
set_tests_properties(cli.mutate_inputs PROPERTIES COST 150)

# The committed tiny ONNX models are what tests/data/segmenter/make_models.py writes. Debian's
# python3-onnx lives under /usr/bin/python3 (another python3 may come first on PATH); without
# onnx the script exits 77 and the test is skipped: the models need onnx only to be rewritten.
set(segmenter_python ${Python3_EXECUTABLE})
if(EXISTS /usr/bin/python3)
  set(segmenter_python /usr/bin/python3)
endif()
add_test(NAME segmenter.models_are_what_the_script_writes
         COMMAND ${segmenter_python} ${CMAKE_CURRENT_SOURCE_DIR}/data/segmenter/make_models.py --check)
set_tests_properties(segmenter.models_are_what_the_script_writes PROPERTIES SKIP_RETURN_CODE 77)

# The viewer in a real browser (viewer/tests, docs/viewer.md): when lintel has the viewer bundled
# in and Chromium and playwright-core are here (scripts/setup installs playwright-core with the
# viewer's packages; .ci/run installs Debian's chromium). A fresh machine without node skips it.
find_program(LINTEL_CHROMIUM NAMES chromium chromium-browser)
if(LINTEL_VIEWER_PAGE AND LINTEL_CHROMIUM
   AND EXISTS ${PROJECT_SOURCE_DIR}/viewer/node_modules/playwright-core/package.json)
  add_test(NAME viewer.browser
           COMMAND ${LINTEL_NODE} --test ${PROJECT_SOURCE_DIR}/viewer/tests/)
  set_tests_properties(viewer.browser PROPERTIES
    ENVIRONMENT "LINTEL=$<TARGET_FILE:lintel_cli>;LINTEL_VIEW_OUT=${CMAKE_BINARY_DIR}/viewer-tests;LINTEL_CHROMIUM=${LINTEL_CHROMIUM}"
    TIMEOUT 300 COST 100)
else()
  message(STATUS "viewer.browser: not registered (needs the bundled viewer, chromium and viewer/node_modules)")
endif()
