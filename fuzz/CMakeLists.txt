# The fuzz targets (one per input path and per piece of maths; see each
# target's first lines). Two builds of the same sources:
# - POSETWEEN_BUILD_FUZZERS=ON (clang): fuzz_TARGET, libFuzzer binaries,
#   built and run by scripts/fuzz.sh;
# - otherwise: replay_TARGET, the same harness with replay_main.cpp, which
#   runs every input of fuzz/regressions/TARGET and fuzz/corpus/TARGET once,
#   as a test (label fuzz), with any compiler.
set(POSETWEEN_FUZZ_TARGETS read_obj read_off read_ply read_stl read_gltf read_glb fit slerp path)
set(POSETWEEN_FUZZ_TARGETS ${POSETWEEN_FUZZ_TARGETS} PARENT_SCOPE)

# FuzzedDataProvider.h ships with clang's runtime (Debian: libclang-rt-14-dev).
# Clang finds it in its own resource directory; for other compilers the one
# header is copied, since that directory's other headers are clang's own.
set(_fdp_include "")
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  find_file(POSETWEEN_FUZZED_DATA_PROVIDER FuzzedDataProvider.h
            PATHS /usr/lib/llvm-14/lib/clang/14.0.6/include/fuzzer /usr/lib/llvm-14/lib/clang/14/include/fuzzer
            DOC "clang's fuzzer/FuzzedDataProvider.h (Debian: libclang-rt-14-dev)")
  if(NOT POSETWEEN_FUZZED_DATA_PROVIDER)
    message(FATAL_ERROR "fuzzer/FuzzedDataProvider.h not found: install libclang-rt-14-dev (scripts/install-deps.sh)")
  endif()
  set(_fdp_include "${CMAKE_CURRENT_BINARY_DIR}/include")
  configure_file("${POSETWEEN_FUZZED_DATA_PROVIDER}" "${_fdp_include}/fuzzer/FuzzedDataProvider.h" COPYONLY)
endif()

# Every committed input runs within this many seconds in the replay tests: a
# tenth of the fuzz gate's 10 s per-input timeout in an optimised build (the
# gate itself checks the fuzz build, scripts/fuzz.sh); an unoptimised build
# (Debug, the ASan test build) runs the maths some 40 times slower.
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(_budget 5)
else()
  set(_budget 1)
endif()
set(POSETWEEN_REPLAY_BUDGET ${_budget} CACHE STRING "seconds each committed fuzz input may take in the replay tests")

foreach(target IN LISTS POSETWEEN_FUZZ_TARGETS)
  if(POSETWEEN_BUILD_FUZZERS)
    set(_exe fuzz_${target})
    add_executable(${_exe} targets/${target}.cpp)
    target_link_options(${_exe} PRIVATE -fsanitize=fuzzer)
  else()
    set(_exe replay_${target})
    add_executable(${_exe} targets/${target}.cpp replay_main.cpp)
    set(_inputs "")
    foreach(dir regressions corpus)
      if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${target}")
        list(APPEND _inputs "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${target}")
      endif()
    endforeach()
    add_test(NAME fuzz.replay.${target} COMMAND ${_exe} --budget ${POSETWEEN_REPLAY_BUDGET} ${_inputs})
    set_tests_properties(fuzz.replay.${target} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
  if(_fdp_include)
    target_include_directories(${_exe} SYSTEM PRIVATE ${_fdp_include})
  endif()
  target_link_libraries(${_exe} PRIVATE posetween_scene_internals posetween_warnings)
endforeach()
