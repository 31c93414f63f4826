# libFuzzer harnesses, one per reader of a format Lintel takes from other tools (fuzz/run.sh;
# docs/reliability.md). Built with -DLINTEL_FUZZ=ON and clang:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DLINTEL_FUZZ=ON \
#         -DLINTEL_BUILD_TESTS=OFF -DLINTEL_BUILD_BENCH=OFF
#   cmake --build build-fuzz --target lintel_fuzzers
add_custom_target(lintel_fuzzers)
function(lintel_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(lintel_fuzzers ${name})
endfunction()

lintel_fuzzer(fuzz_scene_graph_json io/fuzz_scene_graph_json.cpp lintel_io)
lintel_fuzzer(fuzz_tum_trajectory io/fuzz_tum_trajectory.cpp lintel_io)
lintel_fuzzer(fuzz_tum_lists io/fuzz_tum_lists.cpp lintel_io)
lintel_fuzzer(fuzz_associations io/fuzz_associations.cpp lintel_io)
lintel_fuzzer(fuzz_matrix_files io/fuzz_matrix_files.cpp lintel_io)
lintel_fuzzer(fuzz_camera_yaml io/fuzz_camera_yaml.cpp lintel_io)
lintel_fuzzer(fuzz_class_map io/fuzz_class_map.cpp lintel_io)
lintel_fuzzer(fuzz_ply io/fuzz_ply.cpp lintel_io)
lintel_fuzzer(fuzz_png io/fuzz_png.cpp lintel_io)
lintel_fuzzer(fuzz_segmenter_yaml io/fuzz_segmenter_yaml.cpp lintel_io)
lintel_fuzzer(fuzz_floorplan_json sim/fuzz_floorplan_json.cpp lintel_sim)
lintel_fuzzer(fuzz_ground_truth_json sim/fuzz_ground_truth_json.cpp lintel_sim)
lintel_fuzzer(fuzz_config_yaml pipeline/fuzz_config_yaml.cpp lintel_pipeline)
lintel_fuzzer(fuzz_alignment_json bim/fuzz_alignment_json.cpp lintel_bim)
lintel_fuzzer(fuzz_ifc bim/fuzz_ifc.cpp lintel_bim)
