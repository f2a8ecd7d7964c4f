# Cross-compiling for Windows x64 with Debian's mingw-w64 (the posix thread
# model, for std::thread): cmake -DCMAKE_TOOLCHAIN_FILE=cmake/mingw-w64.cmake.
# POSETWEEN_WINDOWS_PREFIX: the prefix of the dependencies cross-built by
# scripts/build-windows.sh (draco, and configs for the header-only ones); only
# it and mingw's sysroot are searched, never the host's /usr. Tests run under
# Wine (CMAKE_CROSSCOMPILING_EMULATOR), so ctest works as on Linux.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(_pt_triplet x86_64-w64-mingw32)
set(CMAKE_C_COMPILER ${_pt_triplet}-gcc-posix)
set(CMAKE_CXX_COMPILER ${_pt_triplet}-g++-posix)
set(CMAKE_RC_COMPILER ${_pt_triplet}-windres)
set(CMAKE_FIND_ROOT_PATH /usr/${_pt_triplet} ${POSETWEEN_WINDOWS_PREFIX})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# Everything static: each .exe and .dll imports only Windows' own DLLs.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static")
set(CMAKE_SHARED_LINKER_FLAGS_INIT "-static")
find_program(POSETWEEN_WINE NAMES wine wine64)
if(POSETWEEN_WINE)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${POSETWEEN_WINE})
endif()
