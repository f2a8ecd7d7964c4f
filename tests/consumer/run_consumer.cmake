# Configures, builds and runs the consumer project against posetween.
# -DPOSETWEEN_SOURCE=... -DPOSETWEEN_BUILD=... (find_package: the build to install)
# -DWORK=... -DMODE=find_package|add_subdirectory
cmake_minimum_required(VERSION 3.14)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(gen)
if(GENERATOR)
  set(gen -G "${GENERATOR}")
endif()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}")
  endif()
endfunction()

get_filename_component(here "${CMAKE_CURRENT_LIST_FILE}" DIRECTORY)
if(MODE STREQUAL "find_package")
  # The build under test installed, as a packager installs it (the
  # add_subdirectory consumer builds posetween afresh).
  run(${CMAKE_COMMAND} --install "${POSETWEEN_BUILD}" --prefix "${WORK}/prefix")
  run(${CMAKE_COMMAND} ${gen} -S "${here}" -B "${WORK}/consumer-build"
      -DCMAKE_PREFIX_PATH=${WORK}/prefix -DPOSETWEEN_C_TEST=${POSETWEEN_SOURCE}/bindings/c/test_c.c)
else()
  run(${CMAKE_COMMAND} ${gen} -S "${here}" -B "${WORK}/consumer-build"
      -DPOSETWEEN_SOURCE_DIR=${POSETWEEN_SOURCE} -DPOSETWEEN_C_TEST=${POSETWEEN_SOURCE}/bindings/c/test_c.c)
endif()
run(${CMAKE_COMMAND} --build "${WORK}/consumer-build")
run("${WORK}/consumer-build/consumer")
run("${WORK}/consumer-build/scene_consumer" "${WORK}/scene_out")
run("${WORK}/consumer-build/c_consumer")
