foreach(name quat_basics slerp_path rigid_compose interpolate_poses fit_two_poses path_through_keys)
  add_executable(example_${name} ${name}.cpp)
  target_link_libraries(example_${name} PRIVATE posetween::posetween posetween_warnings)
  if(POSETWEEN_BUILD_TESTS)
    add_test(NAME example.${name} COMMAND example_${name})
    set_tests_properties(example.${name} PROPERTIES LABELS example)
  endif()
endforeach()

# The whole job through the scene library.
if(TARGET posetween::scene)
  add_executable(example_run_job run_job.cpp)
  target_link_libraries(example_run_job PRIVATE posetween::scene posetween_warnings)
  if(POSETWEEN_BUILD_TESTS)
    add_test(NAME example.run_job
             COMMAND example_run_job ${CMAKE_CURRENT_SOURCE_DIR}/data/cube_start.obj
                     ${CMAKE_CURRENT_SOURCE_DIR}/data/cube_end.obj ${CMAKE_CURRENT_BINARY_DIR}/run_job_out)
    set_tests_properties(example.run_job PROPERTIES LABELS example
                         PASS_REGULAR_EXPRESSION "5 files, rms [0-9.e-]+, status ok")
  endif()
endif()
