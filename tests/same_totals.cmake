# cmake -DCLI=psxgte [-DEMU=...] -DFILES=a.vec;b.vec -P same_totals.cmake:
# 'psxgte check --quiet' and 'psxgte replay --quiet' of the same .vec files
# must print the same summary line and exit with the same status (in a build
# that leaves commands out, both count the same cases as not built).
execute_process(COMMAND ${EMU} ${CLI} check --quiet ${FILES}
  RESULT_VARIABLE rc OUTPUT_VARIABLE oc ERROR_VARIABLE ec)
execute_process(COMMAND ${EMU} ${CLI} replay --quiet ${FILES}
  RESULT_VARIABLE rr OUTPUT_VARIABLE orp ERROR_VARIABLE er)
string(REPLACE "\r" "" oc "${oc}")
string(REPLACE "\r" "" orp "${orp}")
message(STATUS "check (exit ${rc}): ${oc}${ec}")
message(STATUS "replay (exit ${rr}): ${orp}${er}")
if(NOT oc MATCHES "^[0-9]+ passed, [0-9]+ failed(, [0-9]+ not built)?\n$")
  message(FATAL_ERROR "check printed no summary line")
endif()
if(NOT oc STREQUAL orp OR NOT rc EQUAL rr)
  message(FATAL_ERROR "check and replay differ")
endif()
if(DEFINED EXPECT_EXIT AND NOT rc EQUAL EXPECT_EXIT)
  message(FATAL_ERROR "exit ${rc}, expected ${EXPECT_EXIT}")
endif()
