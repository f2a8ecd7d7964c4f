# tween_cli: a thin front end over posetween::scene (the options -> job,
# run, the report, exit codes).
add_executable(tween_cli tween_cli.cpp progress_bar.cpp)
target_link_libraries(tween_cli PRIVATE posetween::scene posetween_warnings)
if(WIN32)
  target_link_libraries(tween_cli PRIVATE shell32)  # CommandLineToArgvW: the arguments as UTF-16, then UTF-8
  target_link_options(tween_cli PRIVATE -s)
endif()
if(POSETWEEN_INSTALL)
  install(TARGETS tween_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
