# An output that cannot be written: exit 2, and the other output (whose
# temporary file was already complete) is not left behind either.
#   cmake -DPSXGTE=... [-DEMU=emulator] -DSCENE=x.scene -DOUT=dir/stem -P scene_unwritable.cmake
file(REMOVE ${OUT}.trace)
execute_process(COMMAND ${EMU} ${PSXGTE} scene ${SCENE} --trace ${OUT}.trace
                        --image ${OUT}-no-such-dir/x.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "exit status ${rc}, expected 2")
endif()
file(GLOB left ${OUT}.trace ${OUT}.trace.tmp*)
if(left)
  message(FATAL_ERROR "output left behind: ${left}")
endif()
