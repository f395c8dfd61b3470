# Cross build for armhf with Debian's arm-linux-gnueabihf toolchain
# (gcc-arm-linux-gnueabihf and qemu-user packages);
# ctest runs every test program through CMAKE_CROSSCOMPILING_EMULATOR:
#   cmake -B build-armhf -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/armhf.cmake
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR armv7l)
set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)
# C++ only with the matching cross g++: left unset, CMake would take the
# host's c++, whose programs the emulator cannot run.
find_program(PSXGTE_CROSS_CXX arm-linux-gnueabihf-g++)
if(PSXGTE_CROSS_CXX)
  set(CMAKE_CXX_COMPILER ${PSXGTE_CROSS_CXX})
endif()

# Libraries, headers and packages of the target only; programs of the host.
list(APPEND CMAKE_FIND_ROOT_PATH /usr/arm-linux-gnueabihf)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

set(CMAKE_CROSSCOMPILING_EMULATOR qemu-arm -L /usr/arm-linux-gnueabihf)
