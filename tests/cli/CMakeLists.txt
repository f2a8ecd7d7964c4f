# tween_cli end to end (tests/cli/test_cli.py): Debian's Python, with numpy
# and scipy as independent references, and Node for the Khronos validator.
set(POSETWEEN_TEST_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python with numpy and scipy for the CLI tests")
find_program(POSETWEEN_NODE node)
if(NOT POSETWEEN_NODE)
  message(FATAL_ERROR "posetween: the CLI tests need Node.js for the glTF validator (scripts/install-deps.sh)")
endif()
# Draco-compressed meshes for the KHR_draco_mesh_compression tests, made by
# Debian's libdraco encoder (tests/tools/draco_encode.cpp).
find_package(draco REQUIRED)
add_executable(draco_encode ../tools/draco_encode.cpp)
target_link_libraries(draco_encode PRIVATE draco::draco)
foreach(group frames gltf report_and_usage bad_input hostile keys scenes matching)
  add_test(NAME cli.${group}
           COMMAND ${POSETWEEN_TEST_PYTHON} -W ignore::ResourceWarning -m unittest -v test_cli.${group}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cli.${group} PROPERTIES LABELS cli ENVIRONMENT
    "TWEEN_CLI=$<TARGET_FILE:tween_cli>;DRACO_ENCODE=$<TARGET_FILE:draco_encode>;GLTF_VALIDATE=${PROJECT_SOURCE_DIR}/tests/gltf/validate.js;EXAMPLE_DATA=${PROJECT_SOURCE_DIR}/examples/data")
endforeach()
# --schedule (tests/cli/test_schedule.py): scenes of parts that wait, lead
# out, cannot be freed or tunnel between frames.
add_test(NAME cli.schedule
         COMMAND ${POSETWEEN_TEST_PYTHON} -W ignore::ResourceWarning -m unittest -v test_schedule
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# An unoptimised build (the sanitizers' Debug build) skips the 64 boxes, which
# take minutes there (seconds in the optimised build, which runs them).
set(_pt_quick $<IF:$<CONFIG:Debug>,1,0>)
set_tests_properties(cli.schedule PROPERTIES LABELS cli
                     ENVIRONMENT "TWEEN_CLI=$<TARGET_FILE:tween_cli>;SCHEDULE_QUICK=${_pt_quick}")
