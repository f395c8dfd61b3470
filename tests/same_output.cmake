# Run programs A and B (through EMU, a cross build's emulator) with the list
# ARGS; both must succeed and print the same non-empty output, apart from
# the harness's "N passed, N failed" line (the two programs need not make the
# same number of checks) and carriage returns.
execute_process(COMMAND ${EMU} ${A} ${ARGS} RESULT_VARIABLE ra OUTPUT_VARIABLE oa)
execute_process(COMMAND ${EMU} ${B} ${ARGS} RESULT_VARIABLE rb OUTPUT_VARIABLE ob)
message(STATUS "${A}: ${oa}")
message(STATUS "${B}: ${ob}")
string(REPLACE "\r" "" oa "${oa}")
string(REPLACE "\r" "" ob "${ob}")
string(REGEX REPLACE "[0-9]+ passed, [0-9]+ failed\n" "" oa "${oa}")
string(REGEX REPLACE "[0-9]+ passed, [0-9]+ failed\n" "" ob "${ob}")
if(NOT ra EQUAL 0 OR NOT rb EQUAL 0)
  message(FATAL_ERROR "exit codes ${ra} and ${rb}")
endif()
if(NOT oa STREQUAL ob OR oa STREQUAL "")
  message(FATAL_ERROR "outputs differ")
endif()
