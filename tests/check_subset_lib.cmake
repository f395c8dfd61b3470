# cmake -DLIB=path -DBUILT=a,b -DLEFT_OUT=c,d -P check_subset_lib.cmake
# Checks a static library variant from its symbol names: every built
# command has its entry points, no left-out command has any (its code was
# not compiled), and the library is smaller than FULL when FULL is given.
# SPDX-License-Identifier: MIT
file(STRINGS "${LIB}" names REGEX "psxgte_i_[a-z0-9]+")
string(REPLACE ";" " " all "${names}")
string(REPLACE "," ";" built "${BUILT}")
string(REPLACE "," ";" left_out "${LEFT_OUT}")
foreach(c ${built})
  foreach(suffix "" _nf _pr _fl)
    if(NOT all MATCHES "psxgte_i_${c}${suffix}([^a-z0-9_]|$)")
      message(FATAL_ERROR "${LIB}: built command ${c} has no psxgte_i_${c}${suffix}")
    endif()
  endforeach()
endforeach()
foreach(c ${left_out})
  if(all MATCHES "psxgte_i_${c}(_nf|_pr|_fl)?([^a-z0-9_]|$)")
    message(FATAL_ERROR "${LIB}: left-out command ${c} was compiled in")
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
