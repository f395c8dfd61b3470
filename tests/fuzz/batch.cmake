# libFuzzer target comparing the batch paths with single calls
# (tests/fuzz/fuzz_batch.c). Included from the fuzzing setup when
# PSXGTE_BUILD_FUZZERS is on; needs clang. The library sources are compiled
# into the fuzzer with the same instrumentation, so coverage reaches the
# SIMD kernels.
# Seeds (tests/fuzz/corpus/batch/): eight scene-like states (small rotation,
# light and colour matrices, screen setup) in the layout of fuzz_batch.c,
# each with 40 triangles' worth of element words, over the path, command
# and sf/lm selector bytes.
#   run: fuzz_batch -max_total_time=60 [corpus-dir]
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(WARNING "fuzz_batch needs clang (libFuzzer); not built")
  return()
endif()
add_executable(fuzz_batch ${CMAKE_CURRENT_LIST_DIR}/fuzz_batch.c ${PSXGTE_SOURCES})
target_include_directories(fuzz_batch PRIVATE ${PROJECT_SOURCE_DIR}/include ${PSXGTE_CONFIG_DIR})
set_target_properties(fuzz_batch PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_definitions(fuzz_batch PRIVATE PSXGTE_BUILDING ${PSXGTE_SOURCE_DEFS})
target_compile_options(fuzz_batch PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=all)
target_link_options(fuzz_batch PRIVATE -fsanitize=fuzzer,address,undefined)
