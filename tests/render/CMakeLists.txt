# A real tiny render in Blender (examples/blender/render.py): run alone with
# ctest -L render. Needs blender, ffmpeg and ffprobe (scripts/install-deps.sh --render).
find_program(POSETWEEN_BLENDER blender)
find_program(POSETWEEN_FFPROBE ffprobe)
if(POSETWEEN_BLENDER AND POSETWEEN_FFPROBE)
  add_test(NAME render.blender
           COMMAND ${POSETWEEN_TEST_PYTHON} -W ignore::ResourceWarning -m unittest -v test_render
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(render.blender PROPERTIES LABELS render TIMEOUT 1200 ENVIRONMENT
    "TWEEN_CLI=$<TARGET_FILE:tween_cli>;RENDER_SCRIPT=${PROJECT_SOURCE_DIR}/examples/blender/render.py;EXAMPLE_DATA=${PROJECT_SOURCE_DIR}/examples/data")
else()
  message(STATUS "posetween: blender or ffprobe not found, the render test is not built "
                 "(scripts/install-deps.sh --render installs them)")
endif()
