# Compiles the C# binding and its tests with Mono's mcs and runs them
# against libposetween_c: -DMCS -DMONO -DSOURCES -DLIBRARY -DWORK.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
get_filename_component(libdir "${LIBRARY}" DIRECTORY)
execute_process(COMMAND "${MCS}" -nologo -warnaserror -out:${WORK}/tests.exe "${SOURCES}/Posetween.cs" "${SOURCES}/Tests.cs"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mcs failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env "LD_LIBRARY_PATH=${libdir}" "${MONO}" "${WORK}/tests.exe"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the C# tests failed (${rc})")
endif()
