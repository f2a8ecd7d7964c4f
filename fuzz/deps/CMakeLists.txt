# OpenMesh Core and tinygltf compiled from source (POSETWEEN_SOURCE_DEPS): in
# the fuzz build with its instrumentation, so that coverage and ASan reach
# inside them; in the Windows cross build as static libraries (Debian has no
# mingw packages of them). Both come from
# Debian: OpenMesh's Core from its source package (`apt-get source openmesh`,
# unpacked by scripts/fuzz.sh into POSETWEEN_OPENMESH_SOURCE), tinygltf from
# the header Debian's libtinygltf-dev installs, with TINYGLTF_IMPLEMENTATION.
set(POSETWEEN_OPENMESH_SOURCE "" CACHE PATH "Debian's OpenMesh source tree (apt-get source openmesh)")
if(NOT EXISTS "${POSETWEEN_OPENMESH_SOURCE}/src/OpenMesh/Core/IO/MeshIO.hh")
  message(FATAL_ERROR "POSETWEEN_SOURCE_DEPS needs POSETWEEN_OPENMESH_SOURCE, Debian's OpenMesh source "
                      "(scripts/fuzz.sh and scripts/build-windows.sh fetch it with apt-get source openmesh)")
endif()
if(POSETWEEN_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "POSETWEEN_BUILD_FUZZERS needs clang (libFuzzer); configure with CXX=clang++-14")
endif()
find_package(nlohmann_json REQUIRED)

file(GLOB_RECURSE _om_sources "${POSETWEEN_OPENMESH_SOURCE}/src/OpenMesh/Core/*.cc")
list(FILTER _om_sources EXCLUDE REGEX "T_impl\\.cc$|T\\.cc$")
add_library(posetween_fuzz_openmesh STATIC ${_om_sources})
target_include_directories(posetween_fuzz_openmesh SYSTEM PUBLIC "${POSETWEEN_OPENMESH_SOURCE}/src")
target_compile_definitions(posetween_fuzz_openmesh PUBLIC _USE_MATH_DEFINES NO_DECREMENT_DEPRECATED_WARNINGS)
if(WIN32)
  # A static OpenMesh registers its readers and writers only in the users
  # that define OM_STATIC_BUILD (else: "No reading modules available").
  target_compile_definitions(posetween_fuzz_openmesh PUBLIC OM_STATIC_BUILD)
endif()
target_compile_options(posetween_fuzz_openmesh PRIVATE -w)

# No stb_image: posetween installs its own image loader and never decodes
# images (the only difference from Debian's build of the library).
add_library(posetween_fuzz_tinygltf STATIC tinygltf_implementation.cpp)
target_compile_definitions(posetween_fuzz_tinygltf PUBLIC TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE)
target_link_libraries(posetween_fuzz_tinygltf PUBLIC nlohmann_json::nlohmann_json)
target_compile_options(posetween_fuzz_tinygltf PRIVATE -w)

set(TWEEN_OPENMESH posetween_fuzz_openmesh PARENT_SCOPE)
set(TWEEN_TINYGLTF posetween_fuzz_tinygltf PARENT_SCOPE)
