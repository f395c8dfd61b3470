# Cross build for aarch64 with Debian's aarch64-linux-gnu toolchain
# (gcc-aarch64-linux-gnu and qemu-user packages);
# ctest runs every test program through CMAKE_CROSSCOMPILING_EMULATOR:
#   cmake -B build-aarch64 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/aarch64.cmake
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
# C++ only with the matching cross g++: left unset, CMake would take the
# host's c++, whose programs the emulator cannot run.
find_program(PSXGTE_CROSS_CXX aarch64-linux-gnu-g++)
if(PSXGTE_CROSS_CXX)
  set(CMAKE_CXX_COMPILER ${PSXGTE_CROSS_CXX})
endif()

# Libraries, headers and packages of the target only; programs of the host.
list(APPEND CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /usr/aarch64-linux-gnu)
