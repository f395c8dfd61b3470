# cmake -DLIB=path -DBUILT=a,b -DLEFT_OUT=c,d [-DSHAPES=S,T] [-DDEFS=D,E]
#       [-DFULL=path] -P check_subset_lib.cmake
# Checks a static library variant from its symbol names: every built
# command has its entry points, no left-out command has any (its code was
# not compiled), only the batch kernels of the shapes built are there
# (SHAPES: the batch column of src/commands.tbl for the built commands;
# none with PSXGTE_NO_SIMD or PSXGTE_NO_BATCH in DEFS), no float-tier code
# with PSXGTE_NO_FLOAT_TIER in DEFS, and the library is smaller than FULL
# when FULL is given. A kernel or lane driver must be present only where
# FULL has it (a target without SIMD kernels has none in either); one is
# never allowed where it is left out.
# SPDX-License-Identifier: MIT
# The handlers src/commands_gen.c emits per command: x_NAME_* (psxgte_execute),
# d_NAME_* (decode-once), cold_NAME (the fallback to the exact function) and
# psxgte_i_float_NAME (the float tier). The batch kernels are STEM_f_ISA_k
# and STEM_n_ISA_k (FLAG computed or not; ISA sse41, avx2, avx512, neon),
# STEM the lower-case lighting shape (nc1, ncd3, irc, ...) or, for the
# triangles of the projection shape TRI and a three-normal shape, tri_nc,
# tri_ncc, tri_ncd. batch.c's lane drivers (static functions the compiler
# keeps out of line) are lanes, prepare and write_inputs.
set(name_regex "^((x|d|cold)_[a-z0-9]+|psxgte_i_float_[a-z0-9]+|[a-z0-9_]+_[fn]_[a-z0-9]+_k|lanes|prepare|write_inputs)")
function(symbols out path)
  file(STRINGS "${path}" names REGEX "${name_regex}")
  string(REPLACE ";" " " all " ${names} ")
  set(${out} "${all}" PARENT_SCOPE)
endfunction()
symbols(all "${LIB}")
set(full_all "")
if(FULL)
  symbols(full_all "${FULL}")
endif()
foreach(v BUILT LEFT_OUT SHAPES DEFS)
  string(REPLACE "," ";" ${v} "${${v}}")
endforeach()
string(TOLOWER "${SHAPES}" SHAPES)
set(no_float OFF)
set(no_kernels OFF)
set(no_batch OFF)
foreach(d ${DEFS})
  if(d STREQUAL "PSXGTE_NO_FLOAT_TIER")
    set(no_float ON)
  elseif(d STREQUAL "PSXGTE_NO_SIMD")
    set(no_kernels ON)
  elseif(d STREQUAL "PSXGTE_NO_BATCH")
    set(no_kernels ON)
    set(no_batch ON)
  endif()
endforeach()

# ---- commands
set(forms x_@_pr x_@_fl)
if(NOT no_float)
  list(APPEND forms psxgte_i_float_@)
endif()
foreach(c ${BUILT})
  foreach(form ${forms})
    string(REPLACE "@" "${c}" form "${form}")
    if(NOT all MATCHES " ${form}[ .]")
      message(FATAL_ERROR "${LIB}: built command ${c} has no ${form}")
    endif()
  endforeach()
endforeach()
foreach(c ${LEFT_OUT})
  if(all MATCHES " ((x|d)_${c}_[a-z0-9_]+|cold_${c}|psxgte_i_float_${c})[ .]")
    message(FATAL_ERROR "${LIB}: left-out command ${c} was compiled in (${CMAKE_MATCH_1})")
  endif()
endforeach()
if(no_float AND all MATCHES " (psxgte_i_float_[a-z0-9]+)[ .]")
  message(FATAL_ERROR "${LIB}: the float tier is left out, but ${CMAKE_MATCH_1} was compiled in")
endif()

# ---- batch kernels: the stems this variant must have, and must not
set(light_stems nc1 nc3 ncc1 ncc3 ncd1 ncd3 irc ird)
set(light_built OFF)
foreach(s ${light_stems})
  list(FIND SHAPES ${s} at)
  if(at GREATER -1)
    set(light_built ON)
  endif()
endforeach()
set(kept)
if(NOT no_kernels)
  foreach(s ${light_stems})
    list(FIND SHAPES ${s} at)
    if(at GREATER -1)
      list(APPEND kept ${s})
    endif()
  endforeach()
  list(FIND SHAPES tri tri_at)
  foreach(s nc ncc ncd)
    list(FIND SHAPES ${s}3 at)
    if(at GREATER -1 AND tri_at GREATER -1)
      list(APPEND kept tri_${s})
    endif()
  endforeach()
endif()
foreach(s ${light_stems} tri_nc tri_ncc tri_ncd)
  list(FIND kept ${s} at)
  if(at LESS 0)
    if(all MATCHES " (${s}_[fn]_[a-z0-9]+_k)[ .]")
      message(FATAL_ERROR "${LIB}: the batch kernel ${CMAKE_MATCH_1} of a shape left out was compiled in")
    endif()
  else()
    string(REGEX MATCHALL " ${s}_[fn]_[a-z0-9]+_k" want "${full_all}")
    foreach(k ${want})
      string(STRIP "${k}" k)
      if(NOT all MATCHES " ${k}[ .]")
        message(FATAL_ERROR "${LIB}: the batch kernel ${k} of a shape built is missing")
      endif()
    endforeach()
  endif()
endforeach()
# batch.c's lane drivers go with the batches of the lighting commands
foreach(f lanes prepare write_inputs)
  if(no_batch OR NOT light_built)
    if(all MATCHES " ${f}[ .]")
      message(FATAL_ERROR "${LIB}: the lighting batches are not built, but batch.c's ${f} was "
                          "compiled in")
    endif()
  elseif(full_all MATCHES " ${f}[ .]" AND NOT all MATCHES " ${f}[ .]")
    message(FATAL_ERROR "${LIB}: the lighting batches are built, but batch.c's ${f} is missing")
  endif()
endforeach()

if(FULL)
  file(SIZE "${LIB}" size)
  file(SIZE "${FULL}" full)
  if(NOT size LESS full)
    message(FATAL_ERROR "${LIB} (${size} bytes) is not smaller than ${FULL} (${full})")
  endif()
  string(REPLACE ";" " " kept "${kept}")
  message(STATUS "${LIB}: ${size} bytes, full library ${full} bytes; batch kernels: ${kept}")
endif()
