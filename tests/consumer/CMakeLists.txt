# A project outside posetween that uses it, as a user would: either the
# installed package (find_package) or the source tree (add_subdirectory).
cmake_minimum_required(VERSION 3.14)
project(posetween_consumer LANGUAGES CXX)

if(POSETWEEN_SOURCE_DIR)
  add_subdirectory(${POSETWEEN_SOURCE_DIR} posetween)
  # Not the top-level project: posetween must not build its tests or tools.
  if(TARGET quat_test OR TARGET tween_cli)
    message(FATAL_ERROR "posetween built its tests or tools as a subproject")
  endif()
else()
  find_package(posetween CONFIG REQUIRED)
  if(NOT posetween_VERSION VERSION_GREATER_EQUAL 0.1)
    message(FATAL_ERROR "unexpected posetween version ${posetween_VERSION}")
  endif()
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE posetween::posetween)
