find_package(OpenMesh REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

add_executable(tween_cli tween_cli.cpp mesh_io.cpp gltf_io.cpp output_files.cpp)
target_link_libraries(tween_cli PRIVATE posetween::posetween posetween_warnings OpenMeshCore
                      TinyGLTF::TinyGLTF CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
if(POSETWEEN_INSTALL)
  install(TARGETS tween_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# GCC 12 reports a false maybe-uninitialized inside OpenMesh's property
# containers (instantiated in our file, so not silenced as a system header).
set_source_files_properties(mesh_io.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
