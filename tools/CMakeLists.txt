# OpenMesh's Core and tinygltf: Debian's libraries, or in the fuzz build
# (POSETWEEN_BUILD_FUZZERS) the same versions compiled from Debian's source
# with the fuzz instrumentation (fuzz/deps, set up before this file).
if(NOT POSETWEEN_BUILD_FUZZERS)
  find_package(OpenMesh REQUIRED)
  find_package(TinyGLTF REQUIRED)
  set(TWEEN_OPENMESH OpenMeshCore)
  set(TWEEN_TINYGLTF TinyGLTF::TinyGLTF)
endif()
find_package(CLI11 REQUIRED)
find_package(nanoflann REQUIRED)  # for posetween/match_rigid.hpp (--match geometry)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

# The stages of tween_cli, one module each (see each header's first
# paragraph): reading (read_scene and the format readers behind it),
# matching, the motion plan, writing (the encoders and the output files).
# A library, so that each stage has its own tests.
add_library(tween_stages STATIC
  formats.cpp
  read_scene.cpp header_checks.cpp double_coordinates.cpp read_openmesh.cpp read_obj.cpp read_ply.cpp read_gltf.cpp
  parts.cpp match.cpp match_geometry.cpp assignment.cpp
  motion_plan.cpp node_motion.cpp
  encode_mesh.cpp gltf_file.cpp encode_gltf.cpp encode_gltf_scene.cpp obj_template.cpp output_files.cpp write_frames.cpp console.cpp interrupt.cpp)
target_include_directories(tween_stages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tween_stages PUBLIC posetween::posetween Threads::Threads
                      PRIVATE posetween_warnings ${TWEEN_OPENMESH} ${TWEEN_TINYGLTF} nlohmann_json::nlohmann_json nanoflann::nanoflann)
# GCC 12 reports a false maybe-uninitialized inside OpenMesh's property
# containers (instantiated in our file, so not silenced as a system header).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(read_openmesh.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
endif()

add_executable(tween_cli tween_cli.cpp)
target_link_libraries(tween_cli PRIVATE tween_stages posetween_warnings ${TWEEN_OPENMESH}
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
if(POSETWEEN_INSTALL)
  install(TARGETS tween_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
