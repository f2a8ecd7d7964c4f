find_package(benchmark REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

add_executable(fit_bench fit_bench.cpp)
target_link_libraries(fit_bench PRIVATE posetween::posetween posetween_warnings
                      benchmark::benchmark Eigen3::Eigen)
# Benchmarks are measured by hand (see docs/benchmarks.md), never timed in tests.
target_compile_options(fit_bench PRIVATE -O3 -march=x86-64-v2
  # GCC 12 warns inside Eigen's float umeyama (a known false array-bounds).
  -Wno-array-bounds)

# The worst-case accuracy figures (not a timing): run by hand.
add_executable(accuracy_report accuracy_report.cpp)
target_include_directories(accuracy_report PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(accuracy_report PRIVATE posetween::posetween posetween_warnings Eigen3::Eigen)

add_executable(path_bench path_bench.cpp)
target_link_libraries(path_bench PRIVATE posetween::posetween posetween_warnings benchmark::benchmark)
target_compile_options(path_bench PRIVATE -O3)

# slerp against glm::slerp, and fit_rigid against Eigen, at the two levels
# users build with: CMake's RelWithDebInfo and Debian use -O2, Release -O3.
# -DNDEBUG, no -march, whatever the build type.
foreach(level 2 3)
  add_executable(slerp_bench_O${level} slerp_bench.cpp)
  target_link_libraries(slerp_bench_O${level} PRIVATE posetween::posetween posetween_warnings benchmark::benchmark)
  target_compile_options(slerp_bench_O${level} PRIVATE -O${level} -DNDEBUG)
  add_executable(fit_bench_O${level} fit_bench.cpp)
  target_link_libraries(fit_bench_O${level} PRIVATE posetween::posetween posetween_warnings benchmark::benchmark
                        Eigen3::Eigen)
  target_compile_options(fit_bench_O${level} PRIVATE -O${level} -DNDEBUG -Wno-array-bounds)
endforeach()

add_executable(read_floor read_floor.cpp)
target_link_libraries(read_floor PRIVATE posetween_warnings)

# match_rigid against the kd-tree floor (and the dragon: bench/get_dragon.sh).
find_package(nanoflann REQUIRED)
add_executable(match_bench match_bench.cpp)
target_link_libraries(match_bench PRIVATE posetween::posetween posetween_warnings benchmark::benchmark nanoflann::nanoflann)
target_compile_options(match_bench PRIVATE -O2 -DNDEBUG)
