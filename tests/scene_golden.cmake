# Run 'psxgte scene' on one bundled scene and compare the trace and the PNG
# byte for byte with the golden files. The goldens are psxgte's own earlier
# output: this detects a change, not an error.
#   cmake -DPSXGTE=... [-DEMU=emulator] -DSCENE=x.scene -DGOLDEN=dir/x -DOUT=dir/x -P scene_golden.cmake
file(REMOVE ${OUT}.trace ${OUT}.png)
execute_process(COMMAND ${EMU} ${PSXGTE} scene ${SCENE} --trace ${OUT}.trace --image ${OUT}.png
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "psxgte scene ${SCENE} exited ${rc}: ${err}")
endif()
foreach(ext trace png)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}.${ext} ${GOLDEN}.${ext}
                  RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "${OUT}.${ext} differs from ${GOLDEN}.${ext} "
            "(regenerate with tests/golden/scenes/regenerate.sh if the change is intended)")
  endif()
endforeach()
