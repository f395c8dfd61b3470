set(VEC_DIR ${PROJECT_SOURCE_DIR}/vectors)
set(VEC_FILES
  ${VEC_DIR}/ps1-tests-gte.vec
  ${VEC_DIR}/psx-hardware-tests.vec
  ${VEC_DIR}/pcsx-redux-gte.vec)

foreach(vec ${VEC_FILES})
  get_filename_component(stem ${vec} NAME_WE)
  add_test(NAME vectors.${stem} COMMAND psxgte_cli check --quiet ${vec})
endforeach()
add_test(NAME vectors.all COMMAND psxgte_cli check --quiet ${VEC_FILES})
set_tests_properties(vectors.all PROPERTIES PASS_REGULAR_EXPRESSION "^1327 passed, 0 failed")

# Differential test against the frozen reference GTE (tests/ref).
add_library(psxgte_ref STATIC ref/ref_gte.c)
target_include_directories(psxgte_ref PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
set_target_properties(psxgte_ref PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(psxgte_ref PRIVATE ${PSXGTE_WARNINGS})
add_executable(test_diff test_diff.c)
set_target_properties(test_diff PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(test_diff PRIVATE ${PSXGTE_WARNINGS})
target_link_libraries(test_diff PRIVATE psxgte_ref psxgte_tools m)
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(PSXGTE_DIFF_STATES 4000)
else()
  set(PSXGTE_DIFF_STATES 80000)
endif()
add_test(NAME diff.reference COMMAND test_diff --states ${PSXGTE_DIFF_STATES} ${VEC_FILES})

# Decode-once and batch paths against single psxgte_execute calls.
add_executable(test_diff_decode test_diff_decode.c)
set_target_properties(test_diff_decode PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(test_diff_decode PRIVATE ${PSXGTE_WARNINGS})
target_include_directories(test_diff_decode PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_diff_decode PRIVATE psxgte m)
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  add_test(NAME diff.decode_batch COMMAND test_diff_decode 500)
else()
  add_test(NAME diff.decode_batch COMMAND test_diff_decode 4000)
endif()

# Lighting / triangle batches against single calls, every implementation.
add_executable(test_batch test_batch.c)
set_target_properties(test_batch PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(test_batch PRIVATE ${PSXGTE_WARNINGS})
target_include_directories(test_batch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_batch PRIVATE psxgte_tools m)
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  add_test(NAME batch.single_calls COMMAND test_batch --rounds 40 ${VEC_FILES})
else()
  add_test(NAME batch.single_calls COMMAND test_batch --rounds 300 ${VEC_FILES})
endif()
