# The Python package posetween: pure Python over libposetween_c (ctypes), so
# that one build serves every CPython >= 3.9 (a py3-none-<platform> wheel:
# pip install . runs scikit-build-core with wheel.py-api = "py3").
if(NOT TARGET posetween_c)
  message(FATAL_ERROR "POSETWEEN_BUILD_PYTHON needs the C ABI (POSETWEEN_BUILD_C)")
endif()
if(WIN32)
  set(_pt_lib_name posetween_c.dll)
elseif(APPLE)
  set(_pt_lib_name libposetween_c.dylib)
else()
  set(_pt_lib_name libposetween_c.so)
endif()
if(SKBUILD)
  # The library beside __init__.py, under the one name the package loads.
  install(FILES $<TARGET_FILE:posetween_c> DESTINATION posetween RENAME ${_pt_lib_name})
else()
  # A build by hand: the package and the library together, so that
  # PYTHONPATH=<build>/python/package works.
  set(_pkg "${CMAKE_CURRENT_BINARY_DIR}/package/posetween")
  file(GLOB _py_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/posetween/*")
  add_custom_target(posetween_python ALL
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_pkg}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_py_files} ${_pkg}/
    COMMAND ${CMAKE_COMMAND} -E copy_if_different $<TARGET_FILE:posetween_c> ${_pkg}/${_pt_lib_name}
    DEPENDS posetween_c ${_py_files}
    COMMENT "The Python package with libposetween_c in ${_pkg}")
endif()
