# libposetween_c: the C ABI (include/posetween_c.h), a shared library that
# exports only pt_* (the scene library inside it is hidden by exports.map).
find_package(nlohmann_json REQUIRED)  # the JSON of reports and notes
add_library(posetween_c SHARED posetween_c.cpp abi_maths.cpp abi_scene.cpp abi_plan.cpp)
add_library(posetween::c ALIAS posetween_c)
set_target_properties(posetween_c PROPERTIES EXPORT_NAME c VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(posetween_c PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(posetween_c PRIVATE posetween_scene posetween_warnings nlohmann_json::nlohmann_json)
if(WIN32)
  # posetween_c.dll (no lib prefix); PE exports only what is marked
  # __declspec(dllexport) (PT_API), so no version script.
  set_target_properties(posetween_c PROPERTIES PREFIX "" RUNTIME_OUTPUT_NAME posetween_c)
  target_link_options(posetween_c PRIVATE -s)
else()
  target_link_options(posetween_c PRIVATE "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map")
  set_property(TARGET posetween_c APPEND PROPERTY LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/exports.map")
endif()

if(POSETWEEN_INSTALL)
  install(TARGETS posetween_c EXPORT posetween-c-targets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES ${PROJECT_SOURCE_DIR}/include/posetween_c.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT posetween-c-targets NAMESPACE posetween:: DESTINATION ${_pt_cmake_dir})
endif()

if(POSETWEEN_BUILD_TESTS)
  enable_language(C)
  # From C, not C++: the header and the library as a C program sees them.
  add_executable(c_abi_test test_c.c)
  set_target_properties(c_abi_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
  target_compile_options(c_abi_test PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${POSETWEEN_WERROR}>:-Werror>)
  target_link_libraries(c_abi_test PRIVATE posetween_c m)
  add_test(NAME c_abi.c COMMAND c_abi_test)
  set_tests_properties(c_abi.c PROPERTIES LABELS c_abi PASS_REGULAR_EXPRESSION "[1-9][0-9]* passed, 0 failed")
  # The whole engine from C: every function, its refusals, no leak (under ASan in scripts/test.sh).
  add_executable(c_abi_engine_test test_engine.c)
  set_target_properties(c_abi_engine_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
  target_compile_options(c_abi_engine_test PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${POSETWEEN_WERROR}>:-Werror>)
  target_link_libraries(c_abi_engine_test PRIVATE posetween_c m)
  if(CMAKE_CROSSCOMPILING)  # run by the emulator (Wine): the target itself is the command
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/engine-work)
    add_test(NAME c_abi.engine COMMAND c_abi_engine_test ${PROJECT_SOURCE_DIR}/examples/data ${CMAKE_CURRENT_BINARY_DIR}/engine-work)
  else()
    add_test(NAME c_abi.engine
             COMMAND sh -c "rm -rf \"$2\" && mkdir -p \"$2\" && exec \"$0\" \"$1\" \"$2\""
                     $<TARGET_FILE:c_abi_engine_test> ${PROJECT_SOURCE_DIR}/examples/data ${CMAKE_CURRENT_BINARY_DIR}/engine-work)
  endif()
  set_tests_properties(c_abi.engine PROPERTIES LABELS c_abi PASS_REGULAR_EXPRESSION "[1-9][0-9]* passed, 0 failed")
  # Only pt_* leave the library.
  if(WIN32)
    find_program(POSETWEEN_OBJDUMP NAMES x86_64-w64-mingw32-objdump REQUIRED)
    add_test(NAME c_abi.windows_imports_and_exports
             COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${POSETWEEN_OBJDUMP} -DFILES=$<TARGET_FILE:posetween_c>
                     -DHEADER=${PROJECT_SOURCE_DIR}/include/posetween_c.h -P ${PROJECT_SOURCE_DIR}/cmake/check_pe.cmake)
    set_tests_properties(c_abi.windows_imports_and_exports PROPERTIES LABELS c_abi)
  endif()
  if(NOT WIN32)
  add_test(NAME c_abi.exports
           COMMAND sh -c "nm -D --defined-only \"$1\" | awk '{print $3}' | grep -v '^pt_' | grep -v '^$' && exit 1 || exit 0"
                   sh $<TARGET_FILE:posetween_c>)
  set_tests_properties(c_abi.exports PROPERTIES LABELS c_abi)
  endif()
  # The C# binding with Mono, when installed (scripts/install-deps.sh installs it).
  if(NOT CMAKE_CROSSCOMPILING)
    find_program(POSETWEEN_MCS mcs)
    find_program(POSETWEEN_MONO mono)
  endif()
  if(POSETWEEN_MCS AND POSETWEEN_MONO)
    add_test(NAME c_abi.csharp
             COMMAND ${CMAKE_COMMAND} -DMCS=${POSETWEEN_MCS} -DMONO=${POSETWEEN_MONO}
                     -DSOURCES=${PROJECT_SOURCE_DIR}/bindings/csharp -DLIBRARY=$<TARGET_FILE:posetween_c>
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/csharp -P ${PROJECT_SOURCE_DIR}/bindings/csharp/run_tests.cmake)
    # Not under ASan: Mono cannot load an instrumented library (the runtime must come first).
    set_tests_properties(c_abi.csharp PROPERTIES LABELS "c_abi;dotnet" PASS_REGULAR_EXPRESSION "[1-9][0-9]* passed, 0 failed")
  endif()
endif()
