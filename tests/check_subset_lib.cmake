# cmake -DLIB=path -DBUILT=a,b -DLEFT_OUT=c,d -P check_subset_lib.cmake
# Checks a static library variant from its symbol names: every built
# command has its entry points, no left-out command has any (its code was
# not compiled), and the library is smaller than FULL when FULL is given.
# SPDX-License-Identifier: MIT
# The handlers src/commands_gen.c emits per command: x_NAME_* (psxgte_execute),
# d_NAME_* (decode-once), cold_NAME (the fallback to the exact function) and
# psxgte_i_float_NAME (the float tier).
file(STRINGS "${LIB}" names REGEX "^((x|d|cold)_[a-z0-9]+|psxgte_i_float_[a-z0-9]+)")
string(REPLACE ";" " " all " ${names} ")
string(REPLACE "," ";" built "${BUILT}")
string(REPLACE "," ";" left_out "${LEFT_OUT}")
foreach(c ${built})
  foreach(form "x_${c}_pr" "x_${c}_fl" "psxgte_i_float_${c}")
    if(NOT all MATCHES " ${form}[ .]")
      message(FATAL_ERROR "${LIB}: built command ${c} has no ${form}")
    endif()
  endforeach()
endforeach()
foreach(c ${left_out})
  if(all MATCHES " ((x|d)_${c}_[a-z0-9_]+|cold_${c}|psxgte_i_float_${c})[ .]")
    message(FATAL_ERROR "${LIB}: left-out command ${c} was compiled in (${CMAKE_MATCH_1})")
  endif()
endforeach()
if(FULL)
  file(SIZE "${LIB}" size)
  file(SIZE "${FULL}" full)
  if(NOT size LESS full)
    message(FATAL_ERROR "${LIB} (${size} bytes) is not smaller than ${FULL} (${full})")
  endif()
  message(STATUS "${LIB}: ${size} bytes, full library ${full} bytes")
endif()
