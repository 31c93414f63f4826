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
  lintel/cmd_view.cpp
)
set_target_properties(lintel_cli PROPERTIES OUTPUT_NAME lintel RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(lintel_cli PRIVATE lintel CLI11::CLI11 spdlog::spdlog)
lintel_warnings(lintel_cli)
install(TARGETS lintel_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The viewer's page (docs/viewer.md), bundled from viewer/ with node and the packages `npm ci`
# installed there (scripts/setup does it when node and npm are on the machine), then compiled in.
# Without them lintel still builds; `lintel view` then says how to get the viewer.
set(LINTEL_BUILD_VIEWER AUTO CACHE STRING "Bundle the 3D viewer into lintel view: AUTO, ON or OFF")
set_property(CACHE LINTEL_BUILD_VIEWER PROPERTY STRINGS AUTO ON OFF)
set(viewer_dir ${PROJECT_SOURCE_DIR}/viewer)
find_program(LINTEL_NODE node)
set(viewer_ready OFF)
if(LINTEL_NODE AND EXISTS ${viewer_dir}/node_modules/esbuild/package.json
   AND EXISTS ${viewer_dir}/node_modules/three/package.json)
  set(viewer_ready ON)
endif()
if(LINTEL_BUILD_VIEWER STREQUAL "ON" AND NOT viewer_ready)
  message(FATAL_ERROR "LINTEL_BUILD_VIEWER=ON needs node and viewer/node_modules (npm ci --prefix viewer)")
endif()
if(viewer_ready AND NOT LINTEL_BUILD_VIEWER STREQUAL "OFF")
  message(STATUS "lintel view: the 3D viewer is bundled in (node ${LINTEL_NODE})")
  file(GLOB viewer_sources CONFIGURE_DEPENDS ${viewer_dir}/src/*)
  set(viewer_page ${CMAKE_BINARY_DIR}/viewer/lintel_viewer.html)
  add_custom_command(OUTPUT ${viewer_page}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/viewer
    COMMAND ${LINTEL_NODE} ${viewer_dir}/build.mjs ${viewer_page}
    # node_modules/.package-lock.json: what npm ci installed, so a new install bundles again.
    DEPENDS ${viewer_sources} ${viewer_dir}/build.mjs ${viewer_dir}/package-lock.json
            ${viewer_dir}/node_modules/.package-lock.json
    COMMENT "Bundling the viewer page (viewer/)")
  set(viewer_cpp ${CMAKE_CURRENT_BINARY_DIR}/viewer_page.cpp)
  add_custom_command(OUTPUT ${viewer_cpp}
    COMMAND ${CMAKE_COMMAND} -DIN=${viewer_page} -DOUT=${viewer_cpp} -DNAME=viewerPageTemplate
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    DEPENDS ${viewer_page} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake)
  # One literal of some 600 kB: longer than ISO C++ asks compilers to take, not than g++ takes.
  set_source_files_properties(${viewer_cpp} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
  target_sources(lintel_cli PRIVATE ${viewer_cpp})
  set(LINTEL_VIEWER_PAGE ${viewer_page} PARENT_SCOPE)
elseif(LINTEL_BUILD_VIEWER STREQUAL "OFF")
  message(STATUS "lintel view: built without the 3D viewer (LINTEL_BUILD_VIEWER=OFF)")
  target_sources(lintel_cli PRIVATE lintel/viewer_page_absent.cpp)
  set(LINTEL_VIEWER_PAGE "" PARENT_SCOPE)
else()
  # Found at configure time: after npm ci, configure again (scripts/setup does) to bundle it.
  message(STATUS "lintel view: built without the 3D viewer (needs node and npm ci in viewer/, then cmake again)")
  target_sources(lintel_cli PRIVATE lintel/viewer_page_absent.cpp)
  set(LINTEL_VIEWER_PAGE "" PARENT_SCOPE)
endif()
