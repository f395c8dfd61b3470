# Run programs A and B (through EMU, a cross build's emulator) with the list
# ARGS; both must succeed and print the same non-empty output.
execute_process(COMMAND ${EMU} ${A} ${ARGS} RESULT_VARIABLE ra OUTPUT_VARIABLE oa)
execute_process(COMMAND ${EMU} ${B} ${ARGS} RESULT_VARIABLE rb OUTPUT_VARIABLE ob)
message(STATUS "${A}: ${oa}")
message(STATUS "${B}: ${ob}")
if(NOT ra EQUAL 0 OR NOT rb EQUAL 0)
  message(FATAL_ERROR "exit codes ${ra} and ${rb}")
endif()
if(NOT oa STREQUAL ob OR oa STREQUAL "")
  message(FATAL_ERROR "outputs differ")
endif()
