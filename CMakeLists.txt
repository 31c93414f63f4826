cmake_minimum_required(VERSION 3.25)
project(Lintel VERSION 0.1.0 LANGUAGES CXX)

# Release by default; the user's choice wins.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)

option(LINTEL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LINTEL_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(LINTEL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

option(LINTEL_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang; ASan + UBSan; fuzz/run.sh)" OFF)
if(LINTEL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LINTEL_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Every layer instrumented for libFuzzer's coverage and the sanitizers; the harnesses add
  # -fsanitize=fuzzer (its main) when they link.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O1 -g1)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)  # as for LINTEL_SANITIZE, below
  add_link_options(-fsanitize=address,undefined)
endif()

if(LINTEL_SANITIZE)
  # -O1 -g1 (after the build type's flags, so they win): line tables are all a sanitizer report
  # needs, and they halve the compile time of full debug information.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all -O1 -g1)
  # Eigen stops trusting malloc's 16-byte alignment when it sees __SANITIZE_ADDRESS__ and switches
  # to its own aligned allocator, whose free reads a header the libraries built without ASan (Ceres)
  # never wrote: a heap-buffer-overflow when our code frees an Eigen matrix Ceres allocated. ASan's
  # malloc is 16-byte aligned on x86-64, so tell Eigen what the libraries assumed.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency is a Debian 12 package installed by scripts/setup; docs/dependencies.md says why.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d rgbd dnn)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(TBB REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Ceres 2.1 REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(IfcPlusPlus REQUIRED)

# Warnings for our own targets only.
function(lintel_warnings target)
  # -Wrestrict is off: GCC 12 reports false positives inside std::string's operator+ (GCC PR 105329).
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
endfunction()

add_subdirectory(src)
add_subdirectory(apps)
if(LINTEL_FUZZ)
  add_subdirectory(fuzz)
endif()

if(LINTEL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(LINTEL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# find_package(Lintel) support for other CMake projects.
include(CMakePackageConfigHelpers)
install(TARGETS lintel ${LINTEL_LAYER_TARGETS} EXPORT LintelTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY src/lintel DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(EXPORT LintelTargets NAMESPACE lintel:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Lintel)
configure_package_config_file(cmake/LintelConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/LintelConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Lintel)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/LintelConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/LintelConfig.cmake
              cmake/FindIfcPlusPlus.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/LintelConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Lintel)
