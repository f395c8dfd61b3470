# The independent oracle (gte_oracle.py, docs/gte-spec.md in Python): the
# vectors through it alone, and the differential run against the library.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "python3 not found: the oracle tests are not registered")
  return()
endif()
set(ORACLE ${CMAKE_CURRENT_SOURCE_DIR}/gte_oracle.py)

add_test(NAME oracle.vectors COMMAND ${Python3_EXECUTABLE} ${ORACLE} vectors ${VEC_FILES} ${SPEC_VEC})
set_tests_properties(oracle.vectors PROPERTIES PASS_REGULAR_EXPRESSION "^1378 passed, 0 failed\n$")

# The checker must notice a wrong library result (one register, one FLAG
# bit, one precise colour changed in lines the library once wrote).
add_test(NAME oracle.detects_mismatch COMMAND ${Python3_EXECUTABLE} ${ORACLE} verify
  ${CMAKE_CURRENT_SOURCE_DIR}/wrong-lines.txt)
set_tests_properties(oracle.detects_mismatch PROPERTIES PASS_REGULAR_EXPRESSION "\n1 passed, 3 failed\n$")

if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(PSXGTE_ORACLE_STATES 4000 CACHE STRING "Random states per family in the oracle.diff tests")
else()
  set(PSXGTE_ORACLE_STATES 200000 CACHE STRING "Random states per family in the oracle.diff tests")
endif()

add_executable(oracle_run oracle_run.c)
set_target_properties(oracle_run PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(oracle_run PRIVATE ${PSXGTE_WARNINGS})
target_link_libraries(oracle_run PRIVATE psxgte)

# The driver runs under the cross emulator when there is one; python runs natively.
foreach(fam moves rtp depth mvmva sqr_op gp nc ncc ncd dpc unknown chain)
  add_test(NAME oracle.diff.${fam}
    COMMAND ${Python3_EXECUTABLE} ${ORACLE} diff --family ${fam} --seed 1
      --count ${PSXGTE_ORACLE_STATES} -- ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:oracle_run>)
  set_tests_properties(oracle.diff.${fam} PROPERTIES
    PASS_REGULAR_EXPRESSION "(^|\n)${PSXGTE_ORACLE_STATES} passed, 0 failed\n$")
endforeach()
