find_package(Catch2 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
include(Catch)

add_library(posetween_test_main OBJECT test_main.cpp)
target_link_libraries(posetween_test_main PUBLIC Catch2::Catch2 Eigen3::Eigen posetween::posetween)

foreach(name quat slerp rigid interpolate fit ease path match_rigid match_surface)
  add_executable(${name}_test ${name}_test.cpp $<TARGET_OBJECTS:posetween_test_main>)
  target_link_libraries(${name}_test PRIVATE posetween::posetween posetween_warnings
                        Catch2::Catch2 Eigen3::Eigen)
  catch_discover_tests(${name}_test TEST_PREFIX "${name}: " PROPERTIES LABELS unit)
endforeach()
# match_rigid.hpp is opt-in, with nanoflann (header-only).
find_package(nanoflann REQUIRED)
target_link_libraries(match_rigid_test PRIVATE nanoflann::nanoflann)
target_link_libraries(match_surface_test PRIVATE nanoflann::nanoflann)

# Every public header compiles on its own, with the project's warnings.
file(GLOB _pt_headers RELATIVE "${PROJECT_SOURCE_DIR}/include"
     "${PROJECT_SOURCE_DIR}/include/posetween/*.hpp"
     "${PROJECT_SOURCE_DIR}/include/posetween/detail/*.hpp")
set(_pt_header_sources "")
foreach(header IN LISTS _pt_headers)
  string(MAKE_C_IDENTIFIER "${header}" _id)
  set(_src "${CMAKE_CURRENT_BINARY_DIR}/self_contained/${_id}.cpp")
  file(WRITE "${_src}.in" "#include <${header}>\n#include <${header}>\n")
  configure_file("${_src}.in" "${_src}" COPYONLY)
  list(APPEND _pt_header_sources "${_src}")
endforeach()
add_library(posetween_headers_self_contained OBJECT ${_pt_header_sources})
target_link_libraries(posetween_headers_self_contained PRIVATE posetween::posetween posetween_warnings)

# The scene library's public headers compile on their own with GLM alone:
# OpenMesh, tinygltf and nlohmann stay inside the library.
if(POSETWEEN_BUILD_SCENE)
  file(GLOB _ps_headers RELATIVE "${PROJECT_SOURCE_DIR}/scene/include"
       "${PROJECT_SOURCE_DIR}/scene/include/posetween/scene.hpp"
       "${PROJECT_SOURCE_DIR}/scene/include/posetween/scene/*.hpp")
  set(_ps_header_sources "")
  foreach(header IN LISTS _ps_headers)
    string(MAKE_C_IDENTIFIER "${header}" _id)
    set(_src "${CMAKE_CURRENT_BINARY_DIR}/self_contained_scene/${_id}.cpp")
    file(WRITE "${_src}.in" "#include <${header}>\n#include <${header}>\n")
    configure_file("${_src}.in" "${_src}" COPYONLY)
    list(APPEND _ps_header_sources "${_src}")
  endforeach()
  add_library(posetween_scene_headers_self_contained OBJECT ${_ps_header_sources})
  target_include_directories(posetween_scene_headers_self_contained PRIVATE "${PROJECT_SOURCE_DIR}/scene/include")
  target_link_libraries(posetween_scene_headers_self_contained PRIVATE posetween::posetween posetween_warnings)
endif()

# Users who build with strict warnings get none from the headers.
add_executable(strict_warnings strict_warnings.cpp)
target_link_libraries(strict_warnings PRIVATE posetween::posetween posetween_warnings)
target_compile_options(strict_warnings PRIVATE -Wshadow -Wconversion -Wsign-conversion -Wdouble-promotion
                       -Wold-style-cast -Wcast-qual -Wnon-virtual-dtor)
add_test(NAME headers.strict_warnings COMMAND strict_warnings)
set_tests_properties(headers.strict_warnings PROPERTIES LABELS unit)

# A consumer of the installed package (find_package: this build, installed
# into a prefix) and one of the source tree (add_subdirectory: posetween
# built afresh as a subproject, without this build's flags), each
# configured, built and run.
foreach(mode find_package add_subdirectory)
  add_test(NAME consumer.${mode}
           COMMAND ${CMAKE_COMMAND}
             -DPOSETWEEN_SOURCE=${PROJECT_SOURCE_DIR}
             -DPOSETWEEN_BUILD=${PROJECT_BINARY_DIR}
             -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer_${mode}
             -DMODE=${mode}
             -DGENERATOR=${CMAKE_GENERATOR}
             -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
endforeach()
set_tests_properties(consumer.find_package consumer.add_subdirectory PROPERTIES LABELS consumer)

if(POSETWEEN_BUILD_TOOLS)
  add_subdirectory(cli)
  add_subdirectory(render)
  add_subdirectory(viewer)
endif()

# install-deps.sh derives deb-src from the machine's deb entries.
add_test(NAME scripts.deb_src COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_src_test.sh)
set_tests_properties(scripts.deb_src PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "deb_src_test: ok")

# The smooth path against scipy's RotationSpline (Debian's python3-scipy).
add_executable(path_samples path_samples.cpp)
target_link_libraries(path_samples PRIVATE posetween::posetween posetween_warnings)
set(POSETWEEN_TEST_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python with numpy and scipy for the tests")
add_test(NAME path.scipy COMMAND ${POSETWEEN_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/path_scipy.py
         $<TARGET_FILE:path_samples>)
set_tests_properties(path.scipy PROPERTIES LABELS unit)

# The stages of tween_cli, each tested on its own (tests/tools).
if(POSETWEEN_BUILD_TOOLS)
  foreach(stage read_scene match motion_plan write_frames job)
    add_executable(${stage}_test tools/${stage}_test.cpp $<TARGET_OBJECTS:posetween_test_main>)
    target_link_libraries(${stage}_test PRIVATE posetween_scene_internals posetween_warnings Catch2::Catch2 Eigen3::Eigen)
    catch_discover_tests(${stage}_test TEST_PREFIX "${stage}: " PROPERTIES LABELS stages)
  endforeach()
endif()

# The assignment solver and --match-parts nearest against scipy's
# linear_sum_assignment (Debian's python3-scipy).
if(POSETWEEN_BUILD_TOOLS)
  add_executable(assignment_samples tools/assignment_samples.cpp)
  target_link_libraries(assignment_samples PRIVATE posetween_scene_internals posetween_warnings)
  add_test(NAME assignment.scipy COMMAND ${POSETWEEN_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/assignment_scipy.py
           $<TARGET_FILE:assignment_samples>)
  set_tests_properties(assignment.scipy PROPERTIES LABELS unit)
endif()
