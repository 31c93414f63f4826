add_executable(lintel_cli
  lintel/main.cpp
  lintel/cli_common.cpp
  lintel/progress.cpp
  lintel/unknown_words.cpp
  lintel/cmd_bim.cpp
  lintel/cmd_config.cpp
  lintel/cmd_demo.cpp
  lintel/cmd_eval.cpp
  lintel/cmd_eval_trajectory.cpp
  lintel/cmd_info.cpp
  lintel/cmd_map.cpp
  lintel/cmd_route.cpp
  lintel/cmd_simulate.cpp
)
set_target_properties(lintel_cli PROPERTIES OUTPUT_NAME lintel RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(lintel_cli PRIVATE lintel CLI11::CLI11 spdlog::spdlog)
lintel_warnings(lintel_cli)
install(TARGETS lintel_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
