# The Python package's compiled module, posetween._core (pybind11 >= 2.12,
# built by scikit-build-core from the repository root: pip install .).
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.12 CONFIG REQUIRED)

pybind11_add_module(_core MODULE src/module.cpp src/arrays.cpp src/maths.cpp src/pipeline.cpp)
target_link_libraries(_core PRIVATE posetween::scene posetween_warnings)
# pybind11's own headers trip -Wpedantic/-Wextra in places; keep ours strict.
target_compile_options(_core PRIVATE -Wno-missing-field-initializers)
if(SKBUILD)
  install(TARGETS _core LIBRARY DESTINATION posetween)
else()
  # A build by hand: the module beside the package's Python files, so that
  # PYTHONPATH=<build>/python/package works.
  set(_pkg "${CMAKE_CURRENT_BINARY_DIR}/package/posetween")
  file(GLOB _py_files "${CMAKE_CURRENT_SOURCE_DIR}/posetween/*")
  file(COPY ${_py_files} DESTINATION "${_pkg}")
  set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${_pkg}")
endif()
