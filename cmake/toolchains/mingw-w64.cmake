# Cross build for mingw-w64 with Debian's x86_64-w64-mingw32 toolchain
# (gcc-mingw-w64-x86-64 and wine packages);
# ctest runs every test program through CMAKE_CROSSCOMPILING_EMULATOR:
#   cmake -B build-mingw-w64 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/mingw-w64.cmake
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR AMD64)
set(CMAKE_C_COMPILER x86_64-w64-mingw32-gcc)
set(CMAKE_RC_COMPILER x86_64-w64-mingw32-windres)
# C++ only with the matching cross g++: left unset, CMake would take the
# host's c++, whose programs the emulator cannot run.
find_program(PSXGTE_CROSS_CXX x86_64-w64-mingw32-g++)
if(PSXGTE_CROSS_CXX)
  set(CMAKE_CXX_COMPILER ${PSXGTE_CROSS_CXX})
endif()

# Libraries, headers and packages of the target only; programs of the host.
list(APPEND CMAKE_FIND_ROOT_PATH /usr/x86_64-w64-mingw32)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# Set WINEPREFIX (a fresh one takes a minute to create) and WINEDEBUG=-all
# in the environment to keep wine's own messages out of the test output.
set(CMAKE_CROSSCOMPILING_EMULATOR wine)
