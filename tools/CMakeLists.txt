# tween_cli: a thin front end over posetween::scene (the options -> job,
# run, the report, exit codes).
add_executable(tween_cli tween_cli.cpp progress_bar.cpp)
target_link_libraries(tween_cli PRIVATE posetween::scene posetween_warnings)
if(WIN32)
  target_link_libraries(tween_cli PRIVATE shell32)  # CommandLineToArgvW: the arguments as UTF-16, then UTF-8
  target_link_options(tween_cli PRIVATE -s)
  if(POSETWEEN_BUILD_TESTS)
    # tween_cli.exe imports only Windows' own DLLs (everything else static).
    find_program(POSETWEEN_OBJDUMP NAMES x86_64-w64-mingw32-objdump REQUIRED)
    add_test(NAME tween_cli.windows_imports
             COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${POSETWEEN_OBJDUMP} -DFILES=$<TARGET_FILE:tween_cli>
                     -P ${PROJECT_SOURCE_DIR}/cmake/check_pe.cmake)
  endif()
endif()
if(POSETWEEN_INSTALL)
  install(TARGETS tween_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
