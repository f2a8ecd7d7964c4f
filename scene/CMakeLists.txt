# posetween::scene: the pipeline of tween_cli as a library (C++17, static,
# position-independent so that the Python module can link it). Its sources
# sit in one folder per stage of the data flow:
#   src/read   the format readers and their checks (a file -> a scene)
#   src/match  parts and vertices paired across poses
#   src/plan   fits, rigid bodies, node motion, paths; the in-memory plan
#   src/write  the encoders, the output files, the frame writers
#   src/job    the whole job (run), its settings and its report
#   src/common what several stages share (formats by extension, numbers)
# Its public headers are include/posetween/scene/*.hpp; OpenMesh, tinygltf,
# draco and nlohmann stay private.
if(NOT POSETWEEN_SOURCE_DEPS)
  find_package(OpenMesh REQUIRED)
  find_package(TinyGLTF REQUIRED)
  set(TWEEN_OPENMESH OpenMeshCore)
  set(TWEEN_TINYGLTF TinyGLTF::TinyGLTF)
endif()
find_package(draco REQUIRED)      # KHR_draco_mesh_compression (Debian's libdraco-dev)
find_package(nanoflann REQUIRED)  # for posetween/match_rigid.hpp (--match geometry)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)     # tween_cli's options, parsed for every front end (command_line.hpp)
find_package(Threads REQUIRED)
# --schedule collision-free: FCL's discrete distance queries (Debian's
# libfcl-dev 0.7). A build without it (the mingw-w64 cross build: Debian has
# no Windows FCL) refuses collision-free with a clear message.
if(CMAKE_CROSSCOMPILING)
  find_package(fcl QUIET)
else()
  find_package(fcl REQUIRED)
endif()

# The viewer's page, script and Draco decoder (viewer/: bundled from npm's
# three.js by viewer/build.sh, committed), compiled in as data so that
# -o anim.html needs no file beside tween_cli.
set(_pt_viewer_files ${PROJECT_SOURCE_DIR}/viewer/src/page.html ${PROJECT_SOURCE_DIR}/viewer/dist/viewer.min.js
                     ${PROJECT_SOURCE_DIR}/viewer/dist/draco.b64)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
          "-DNAMES=viewer_page_html|viewer_script|viewer_draco" "-DFILES=${PROJECT_SOURCE_DIR}/viewer/src/page.html|${PROJECT_SOURCE_DIR}/viewer/dist/viewer.min.js|${PROJECT_SOURCE_DIR}/viewer/dist/draco.b64"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${_pt_viewer_files} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the viewer's page and script"
  VERBATIM)

add_library(posetween_scene STATIC
  src/common/formats.cpp src/common/console.cpp src/common/text_encoding.cpp src/common/files.cpp
  src/read/read_scene.cpp src/read/read_all.cpp src/read/header_checks.cpp src/read/double_coordinates.cpp src/read/read_openmesh.cpp
  src/read/read_obj.cpp src/read/read_ply.cpp src/read/read_gltf.cpp src/read/gltf_draco.cpp
  src/match/parts.cpp src/match/match.cpp src/match/match_geometry.cpp src/match/assignment.cpp src/match/nearest.cpp src/match/match_vertices.cpp src/match/match_poses.cpp
  src/plan/motion_plan.cpp src/plan/node_motion.cpp src/plan/part_groups.cpp src/plan/plan.cpp src/plan/plan_settings.cpp src/plan/report_figures.cpp
  src/plan/contact.cpp src/plan/schedule.cpp src/plan/schedule_check.cpp
  src/write/encode_mesh.cpp src/write/gltf_file.cpp src/write/encode_gltf.cpp src/write/encode_gltf_scene.cpp
  src/write/obj_template.cpp src/write/output_files.cpp src/write/write_frames.cpp src/write/encode_html.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
  src/job/options.cpp src/job/settings.cpp src/job/report.cpp src/job/run.cpp src/job/interrupt.cpp
  src/job/command_line.cpp)
add_library(posetween::scene ALIAS posetween_scene)
set_target_properties(posetween_scene PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME scene
                      OUTPUT_NAME posetween_scene)
target_compile_features(posetween_scene PUBLIC cxx_std_17)
target_include_directories(posetween_scene
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(posetween_scene
  PUBLIC posetween::posetween
  PRIVATE Threads::Threads ${TWEEN_OPENMESH} ${TWEEN_TINYGLTF} draco::draco
          $<BUILD_INTERFACE:posetween_warnings> $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
          $<BUILD_INTERFACE:nanoflann::nanoflann> $<BUILD_INTERFACE:CLI11::CLI11>)
if(fcl_FOUND)
  target_link_libraries(posetween_scene PRIVATE fcl)
  target_compile_definitions(posetween_scene PRIVATE POSETWEEN_HAVE_FCL=1)
endif()
# GCC 12 reports a false maybe-uninitialized inside OpenMesh's property
# containers (instantiated in our file, so not silenced as a system header).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/read/read_openmesh.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
endif()

# The stages' own headers, for posetween's stage tests and fuzz targets
# (never installed).
add_library(posetween_scene_internals INTERFACE)
target_include_directories(posetween_scene_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(posetween_scene_internals INTERFACE posetween_scene Threads::Threads)

if(POSETWEEN_INSTALL)
  install(TARGETS posetween_scene EXPORT posetween-scene-targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/posetween DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT posetween-scene-targets NAMESPACE posetween:: DESTINATION ${_pt_cmake_dir})
endif()
