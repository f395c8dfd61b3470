# Run programs A and B with the list ARGS; both must succeed and print the
# same non-empty output, apart from the harness's "N passed, N failed" line
# (the two programs need not make the same number of checks).
execute_process(COMMAND ${A} ${ARGS} RESULT_VARIABLE ra OUTPUT_VARIABLE oa)
execute_process(COMMAND ${B} ${ARGS} RESULT_VARIABLE rb OUTPUT_VARIABLE ob)
message(STATUS "${A}: ${oa}")
message(STATUS "${B}: ${ob}")
string(REGEX REPLACE "[0-9]+ passed, [0-9]+ failed\n" "" oa "${oa}")
string(REGEX REPLACE "[0-9]+ passed, [0-9]+ failed\n" "" ob "${ob}")
if(NOT ra EQUAL 0 OR NOT rb EQUAL 0)
  message(FATAL_ERROR "exit codes ${ra} and ${rb}")
endif()
if(NOT oa STREQUAL ob OR oa STREQUAL "")
  message(FATAL_ERROR "outputs differ")
endif()
