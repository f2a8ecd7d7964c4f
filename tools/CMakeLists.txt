# tween_cli: a thin front end over posetween::scene (CLI11 options -> job,
# run, the report, exit codes).
find_package(CLI11 REQUIRED)

add_executable(tween_cli tween_cli.cpp progress_bar.cpp)
target_link_libraries(tween_cli PRIVATE posetween::scene posetween_warnings CLI11::CLI11)
if(POSETWEEN_INSTALL)
  install(TARGETS tween_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
