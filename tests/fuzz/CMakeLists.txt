# libFuzzer targets: the parsers, savestate restores and the batch paths
# (configure with -DPSXGTE_BUILD_FUZZERS=ON and clang; tests/fuzz/run.sh does both and runs them).
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PSXGTE_BUILD_FUZZERS needs clang (CMAKE_C_COMPILER=clang)")
endif()
set(FUZZ_SAN -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
set(FUZZ_TOOLS
  ${PROJECT_SOURCE_DIR}/tools/common/util.c
  ${PROJECT_SOURCE_DIR}/tools/common/platform.c
  ${PROJECT_SOURCE_DIR}/tools/formats/vec.c
  ${PROJECT_SOURCE_DIR}/tools/formats/lines.c
  ${PROJECT_SOURCE_DIR}/tools/formats/trace.c
  ${PROJECT_SOURCE_DIR}/tools/formats/import.c)
set(fuzz_trace_SRC fuzz_trace.c)
set(fuzz_vec_SRC fuzz_vec.c)
set(fuzz_import_pcsx_SRC fuzz_import.c)
set(fuzz_import_avocado_SRC fuzz_import.c)
foreach(target fuzz_trace fuzz_vec fuzz_import_pcsx fuzz_import_avocado)
  add_executable(${target} ${${target}_SRC} ${FUZZ_TOOLS})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tools)
  target_link_libraries(${target} PRIVATE psxgte)
  set_target_properties(${target} PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
  target_compile_definitions(${target} PRIVATE _POSIX_C_SOURCE=200809L)
  target_compile_options(${target} PRIVATE ${PSXGTE_WARNINGS} -g -O1 ${FUZZ_SAN})
  target_link_options(${target} PRIVATE ${FUZZ_SAN})
endforeach()
target_compile_definitions(fuzz_import_pcsx PRIVATE FUZZ_IMPORT_FORMAT=IMPORT_PCSX)
target_compile_definitions(fuzz_import_avocado PRIVATE FUZZ_IMPORT_FORMAT=IMPORT_AVOCADO)
include(${CMAKE_CURRENT_SOURCE_DIR}/scene.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/savestate.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/batch.cmake)
