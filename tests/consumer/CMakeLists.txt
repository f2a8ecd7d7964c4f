# A project outside posetween that uses it, as a user would: either the
# installed package (find_package) or the source tree (add_subdirectory);
# the header-only maths and the scene library (posetween::scene).
cmake_minimum_required(VERSION 3.14)
project(posetween_consumer LANGUAGES C CXX)

if(POSETWEEN_SOURCE_DIR)
  set(POSETWEEN_BUILD_SCENE ON CACHE BOOL "" FORCE)
  set(POSETWEEN_BUILD_C ON CACHE BOOL "" FORCE)
  add_subdirectory(${POSETWEEN_SOURCE_DIR} posetween)
  # Not the top-level project: posetween must not build its tests or tools.
  if(TARGET quat_test OR TARGET tween_cli)
    message(FATAL_ERROR "posetween built its tests or tools as a subproject")
  endif()
else()
  find_package(posetween CONFIG REQUIRED COMPONENTS scene c)
  if(NOT posetween_VERSION VERSION_GREATER_EQUAL 0.1)
    message(FATAL_ERROR "unexpected posetween version ${posetween_VERSION}")
  endif()
  if(NOT posetween_scene_FOUND OR NOT posetween_c_FOUND)
    message(FATAL_ERROR "posetween's scene or c component was not found")
  endif()
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE posetween::posetween)
add_executable(scene_consumer scene_main.cpp)
target_link_libraries(scene_consumer PRIVATE posetween::scene)
# The C ABI from a C program (posetween's own C test, given by the runner).
add_executable(c_consumer ${POSETWEEN_C_TEST})
set_target_properties(c_consumer PROPERTIES C_STANDARD 99)
target_link_libraries(c_consumer PRIVATE posetween::c m)
