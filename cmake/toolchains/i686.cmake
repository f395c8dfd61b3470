# Cross build for i686 with Debian's i686-linux-gnu toolchain
# (gcc-i686-linux-gnu and qemu-user packages);
# ctest runs every test program through CMAKE_CROSSCOMPILING_EMULATOR:
#   cmake -B build-i686 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/i686.cmake
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR i686)
set(CMAKE_C_COMPILER i686-linux-gnu-gcc)
# C++ only with the matching cross g++: left unset, CMake would take the
# host's c++, whose programs the emulator cannot run.
find_program(PSXGTE_CROSS_CXX i686-linux-gnu-g++)
if(PSXGTE_CROSS_CXX)
  set(CMAKE_CXX_COMPILER ${PSXGTE_CROSS_CXX})
endif()

# Libraries, headers and packages of the target only; programs of the host.
list(APPEND CMAKE_FIND_ROOT_PATH /usr/i686-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

set(CMAKE_CROSSCOMPILING_EMULATOR qemu-i386 -L /usr/i686-linux-gnu)
