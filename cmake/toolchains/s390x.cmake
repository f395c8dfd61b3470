# Cross build for s390x with Debian's s390x-linux-gnu toolchain
# (gcc-s390x-linux-gnu and qemu-user packages);
# ctest runs every test program through CMAKE_CROSSCOMPILING_EMULATOR:
#   cmake -B build-s390x -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/s390x.cmake
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR s390x)
set(CMAKE_C_COMPILER s390x-linux-gnu-gcc)
# C++ only with the matching cross g++: left unset, CMake would take the
# host's c++, whose programs the emulator cannot run.
find_program(PSXGTE_CROSS_CXX s390x-linux-gnu-g++)
if(PSXGTE_CROSS_CXX)
  set(CMAKE_CXX_COMPILER ${PSXGTE_CROSS_CXX})
endif()

# Libraries, headers and packages of the target only; programs of the host.
list(APPEND CMAKE_FIND_ROOT_PATH /usr/s390x-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

set(CMAKE_CROSSCOMPILING_EMULATOR qemu-s390x -L /usr/s390x-linux-gnu)
