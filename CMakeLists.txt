cmake_minimum_required(VERSION 3.16)
project(psxgte VERSION 0.1.0 LANGUAGES C)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(PSXGTE_TOP_LEVEL ON)
else()
  set(PSXGTE_TOP_LEVEL OFF)
endif()

option(PSXGTE_BUILD_TOOLS "Build the psxgte command-line tool" ${PSXGTE_TOP_LEVEL})
option(PSXGTE_BUILD_TESTS "Build and register the tests" ${PSXGTE_TOP_LEVEL})
option(PSXGTE_WERROR "Treat compiler warnings as errors" OFF)
option(PSXGTE_NO_SIMD "Use the portable scalar command bodies even where SSE2 exists" OFF)
option(PSXGTE_DECODE_SPECIALISED "psxgte_decode returns handlers with sf and lm built in (larger library)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES AND PSXGTE_TOP_LEVEL)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(PSXGTE_WARNINGS)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  set(PSXGTE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes)
  if(PSXGTE_WERROR)
    list(APPEND PSXGTE_WARNINGS -Werror)
  endif()
endif()

# ---------------------------------------------------------------- library
add_library(psxgte
  src/regs.c
  src/geometry.c
  src/lighting.c
  src/dispatch.c
  src/decode.c
  src/batch.c
  src/batch_sse41.c
  src/batch_avx2.c)
add_library(psxgte::psxgte ALIAS psxgte)
target_include_directories(psxgte PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(psxgte PRIVATE c_std_99)
set_target_properties(psxgte PROPERTIES
  C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
  C_VISIBILITY_PRESET hidden
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_compile_options(psxgte PRIVATE ${PSXGTE_WARNINGS})
target_compile_definitions(psxgte PRIVATE PSXGTE_BUILDING)
if(PSXGTE_NO_SIMD)
  target_compile_definitions(psxgte PRIVATE PSXGTE_NO_SIMD)
endif()
if(NOT PSXGTE_DECODE_SPECIALISED)
  target_compile_definitions(psxgte PRIVATE PSXGTE_NO_DECODE_SPECIALISED)
endif()
if(BUILD_SHARED_LIBS)
  target_compile_definitions(psxgte PUBLIC PSXGTE_SHARED)
endif()

# ---------------------------------------------------------------- tools
if(PSXGTE_BUILD_TOOLS OR PSXGTE_BUILD_TESTS)
  add_library(psxgte_tools STATIC
    tools/util.c
    tools/vec.c)
  target_include_directories(psxgte_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
  target_link_libraries(psxgte_tools PUBLIC psxgte)
  set_target_properties(psxgte_tools PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
  target_compile_options(psxgte_tools PRIVATE ${PSXGTE_WARNINGS})
  target_compile_definitions(psxgte_tools PRIVATE _POSIX_C_SOURCE=200809L)

  add_executable(psxgte_cli
    tools/psxgte.c
    tools/cmd_check.c
    tools/cmd_bench.c)
  set_target_properties(psxgte_cli PROPERTIES OUTPUT_NAME psxgte C_STANDARD 99 C_EXTENSIONS OFF)
  target_compile_options(psxgte_cli PRIVATE ${PSXGTE_WARNINGS})
  target_compile_definitions(psxgte_cli PRIVATE _POSIX_C_SOURCE=200809L)
  target_link_libraries(psxgte_cli PRIVATE psxgte_tools)
endif()

# ---------------------------------------------------------------- tests
if(PSXGTE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
