# -o anim.html in a real browser (tests/viewer/test_viewer.py): Debian's
# chromium, driven by npm's playwright-core (viewer/package-lock.json), both
# installed by scripts/install-deps.sh. The page's poses are checked against
# tween_cli's OBJ frames; errors need no browser (label cli, so that they run
# under the sanitizers too).
find_program(POSETWEEN_CHROMIUM NAMES chromium chromium-browser)
if(NOT POSETWEEN_CHROMIUM OR NOT EXISTS ${PROJECT_SOURCE_DIR}/viewer/node_modules/playwright-core)
  message(FATAL_ERROR "posetween: the viewer's tests need Debian's chromium and viewer/node_modules "
                      "(scripts/install-deps.sh installs both)")
endif()
set(_pt_engine /usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb)
set(_pt_engine_draco /usr/share/assimp/models/glTF2/draco/2CylinderEngine.gltf)
foreach(group poses controls errors bundle)
  add_test(NAME viewer.${group}
           COMMAND ${POSETWEEN_TEST_PYTHON} -W ignore::ResourceWarning -m unittest -v test_viewer.${group}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(viewer.${group} PROPERTIES LABELS browser TIMEOUT 900 ENVIRONMENT
    "TWEEN_CLI=$<TARGET_FILE:tween_cli>;PROBE=${CMAKE_CURRENT_SOURCE_DIR}/probe.js;CHROMIUM=${POSETWEEN_CHROMIUM};EXAMPLE_DATA=${PROJECT_SOURCE_DIR}/examples/data;ENGINE=${_pt_engine};ENGINE_DRACO=${_pt_engine_draco};EXPLODE=${PROJECT_SOURCE_DIR}/examples/demos/make_exploded_engine.py;SPHERE_DEMO=${PROJECT_SOURCE_DIR}/examples/demos/make_sphere_demo.py;VIEWER_BUILD=${PROJECT_SOURCE_DIR}/viewer/build.sh;SCREENSHOTS=${CMAKE_BINARY_DIR}/viewer-screenshots")
endforeach()
set_tests_properties(viewer.errors PROPERTIES LABELS cli)
# Two browsers at once would share two cores with SwiftShader.
set_tests_properties(viewer.poses viewer.controls PROPERTIES RESOURCE_LOCK browser)
