cmake_minimum_required(VERSION 3.14)

# The version lives in include/posetween/version.hpp alone.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/posetween/version.hpp" _pt_version_lines
     REGEX "^#define POSETWEEN_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(_line IN LISTS _pt_version_lines)
  string(REGEX MATCH "POSETWEEN_VERSION_(MAJOR|MINOR|PATCH) +([0-9]+)" _ "${_line}")
  set(_pt_${CMAKE_MATCH_1} "${CMAKE_MATCH_2}")
endforeach()

project(posetween VERSION ${_pt_MAJOR}.${_pt_MINOR}.${_pt_PATCH}
        DESCRIPTION "Rigid pose registration and interpolation"
        LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_pt_top ON)
else()
  set(_pt_top OFF)
endif()

option(POSETWEEN_BUILD_TESTS "Build posetween's tests" ${_pt_top})
option(POSETWEEN_BUILD_EXAMPLES "Build posetween's examples" ${_pt_top})
option(POSETWEEN_BUILD_SCENE "Build the scene library posetween::scene (the pipeline; needs OpenMesh, tinygltf)" ${_pt_top})
option(POSETWEEN_BUILD_TOOLS "Build tween_cli (needs POSETWEEN_BUILD_SCENE)" ${_pt_top})
option(POSETWEEN_BUILD_C "Build the C ABI libposetween_c (needs POSETWEEN_BUILD_SCENE)" ${_pt_top})
option(POSETWEEN_BUILD_PYTHON "Build the Python package posetween (libposetween_c beside its Python files; pip install . does)" OFF)
option(POSETWEEN_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark and Eigen)" OFF)
option(POSETWEEN_INSTALL "Generate posetween's install rules" ${_pt_top})
option(POSETWEEN_BUILD_FUZZERS "Build the libFuzzer targets (clang; see scripts/fuzz.sh)" OFF)
# OpenMesh's Core and tinygltf compiled here from Debian's sources (the fuzz
# build's instrumented copies, and the Windows cross build's static ones:
# Debian has no mingw packages of them) instead of Debian's libraries.
option(POSETWEEN_SOURCE_DEPS "Compile OpenMesh Core (POSETWEEN_OPENMESH_SOURCE) and tinygltf from source" ${POSETWEEN_BUILD_FUZZERS})
option(POSETWEEN_WERROR "Treat warnings as errors in posetween's own targets" OFF)

include(GNUInstallDirs)
find_package(glm REQUIRED)
if(POSETWEEN_BUILD_TESTS)
  enable_testing()
endif()

add_library(posetween INTERFACE)
add_library(posetween::posetween ALIAS posetween)
target_compile_features(posetween INTERFACE cxx_std_17)
target_include_directories(posetween INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(posetween INTERFACE glm::glm)

# Warnings for posetween's own targets only; consumers never inherit them.
add_library(posetween_warnings INTERFACE)
target_compile_options(posetween_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${POSETWEEN_WERROR}>:-Werror>)

# The fuzz build links instrumented copies of OpenMesh and tinygltf: nothing
# of it is installed.
if(POSETWEEN_BUILD_FUZZERS)
  set(POSETWEEN_INSTALL OFF)
endif()
if(POSETWEEN_INSTALL)
  include(CMakePackageConfigHelpers)
  set(_pt_cmake_dir "${CMAKE_INSTALL_DATADIR}/cmake/posetween")
  install(TARGETS posetween EXPORT posetween-targets)
  install(DIRECTORY include/posetween DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT posetween-targets NAMESPACE posetween:: DESTINATION ${_pt_cmake_dir})
  configure_package_config_file(cmake/posetween-config.cmake.in
    "${CMAKE_CURRENT_BINARY_DIR}/posetween-config.cmake" INSTALL_DESTINATION ${_pt_cmake_dir})
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/posetween-config-version.cmake"
    COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/posetween-config.cmake"
                "${CMAKE_CURRENT_BINARY_DIR}/posetween-config-version.cmake"
          DESTINATION ${_pt_cmake_dir})
endif()

if(POSETWEEN_BUILD_TOOLS AND NOT POSETWEEN_BUILD_SCENE)
  message(FATAL_ERROR "POSETWEEN_BUILD_TOOLS needs POSETWEEN_BUILD_SCENE (tween_cli is a front end of posetween::scene)")
endif()
if(POSETWEEN_BUILD_FUZZERS OR POSETWEEN_SOURCE_DEPS)
  add_subdirectory(fuzz/deps)
endif()
if(POSETWEEN_BUILD_SCENE)
  add_subdirectory(scene)
endif()
if(POSETWEEN_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(POSETWEEN_BUILD_C AND POSETWEEN_BUILD_SCENE AND NOT POSETWEEN_BUILD_FUZZERS)
  add_subdirectory(bindings/c)
endif()
if(POSETWEEN_BUILD_PYTHON)
  if(NOT POSETWEEN_BUILD_SCENE)
    message(FATAL_ERROR "POSETWEEN_BUILD_PYTHON needs POSETWEEN_BUILD_SCENE")
  endif()
  add_subdirectory(python)
endif()
# The fuzz targets: as libFuzzer binaries in the fuzz build, otherwise as
# replay tests of their corpora and regressions.
# A cross build (Windows, scripts/build-windows.sh) tests the C ABI and
# tween_cli under Wine; the unit, fuzz-replay and CLI suites run natively.
if(POSETWEEN_BUILD_TOOLS AND (POSETWEEN_BUILD_FUZZERS OR POSETWEEN_BUILD_TESTS) AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(fuzz)
endif()
if(POSETWEEN_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(POSETWEEN_BUILD_TESTS AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(tests)
endif()
if(POSETWEEN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
