# From a scene to the library it needs, the way a user goes (issue 13):
#   1. the full build's `psxgte scene SCENE --trace T --image full.png`
#   2. the full build's `psxgte needs T --cmake needs.cmake`
#   3. a subset build configured with `cmake -C needs.cmake` (the CLI only)
#   4. the subset's `psxgte scene SCENE --image subset.png`: byte-identical
#   5. the subset's `psxgte replay T`: exit 0, `N passed, 0 failed`
#   6. the subset's `psxgte check --opcode UNUSED VEC`: exit 1, `not built`
# cmake -DCLI=psxgte -DEMU=a|b -DSRC=dir -DDIR=dir -DSCENE=x.scene -DUNUSED=NCCS
#       -DVEC=a.vec|b.vec -DGENERATOR=g [-DMAKE=prog] [-DTOOLCHAIN=file]
#       -DBUILD_TYPE=t -DCC=cc -DCFLAGS=f -DLDFLAGS=f -DWERROR=on|off
#       -DEXE_SUFFIX=s -P scene_to_library.cmake
# DIR is removed first: the subset is configured from nothing, as a user's
# first build would be; like any subset it is configured with
# -DPSXGTE_BUILD_TESTS=OFF (docs/tiers.md). The compiler, flags, toolchain
# and generator are the outer build's, so it works in cross builds too; EMU
# (|-separated) runs the programs there.
# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.16)
string(REPLACE "|" ";" EMU "${EMU}")
string(REPLACE "|" ";" VEC "${VEC}")
set(sub ${DIR}/subset)
set(sub_cli ${sub}/psxgte${EXE_SUFFIX})
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})

# Run a program, dropping carriage returns (Windows); rc, out and err of
# the caller's names RC_VAR, OUT_VAR, ERR_VAR.
function(run rc_var out_var err_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REPLACE "\r" "" out "${out}")
  string(REPLACE "\r" "" err "${err}")
  set(${rc_var} "${rc}" PARENT_SCOPE)
  set(${out_var} "${out}" PARENT_SCOPE)
  set(${err_var} "${err}" PARENT_SCOPE)
endfunction()
function(must_succeed what)
  run(rc out err ${ARGN})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} exited ${rc}:\n${out}${err}")
  endif()
endfunction()

# 1, 2: the full build
must_succeed("the full build's psxgte scene"
  ${EMU} ${CLI} scene ${SCENE} --trace ${DIR}/scene.trace --image ${DIR}/full.png)
must_succeed("psxgte needs" ${EMU} ${CLI} needs ${DIR}/scene.trace --cmake ${DIR}/needs.cmake)
file(READ ${DIR}/needs.cmake needs)
if(NOT needs MATCHES "set\\(PSXGTE_COMMANDS \"([A-Z0-9,]+)\" CACHE STRING")
  message(FATAL_ERROR "${DIR}/needs.cmake sets no PSXGTE_COMMANDS:\n${needs}")
endif()
set(commands "${CMAKE_MATCH_1}")
string(REPLACE "," ";" command_list "${commands}")
list(FIND command_list "${UNUSED}" at)
if(at GREATER -1)
  message(FATAL_ERROR "the scene uses ${UNUSED} (${commands}): pick another UNUSED")
endif()

# 3: configure from the cache file alone, build the CLI
set(toolchain)
if(TOOLCHAIN)
  set(toolchain -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN})
endif()
set(make)
if(MAKE)
  set(make -DCMAKE_MAKE_PROGRAM=${MAKE})
endif()
must_succeed("configuring the subset build"
  ${CMAKE_COMMAND} -C ${DIR}/needs.cmake -S ${SRC} -B ${sub} -G ${GENERATOR} ${make} ${toolchain}
  -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_C_COMPILER=${CC} "-DCMAKE_C_FLAGS=${CFLAGS}"
  "-DCMAKE_EXE_LINKER_FLAGS=${LDFLAGS}" -DPSXGTE_WERROR=${WERROR}
  -DPSXGTE_BUILD_TESTS=OFF)
must_succeed("building the subset's psxgte" ${CMAKE_COMMAND} --build ${sub} --target psxgte_cli)

# the subset holds what needs.cmake named, and nothing else
run(rc out err ${EMU} ${sub_cli} check --quiet --opcode ${commands} ${VEC})
if(NOT rc EQUAL 0 OR NOT out MATCHES "(^|\n)[1-9][0-9]* passed, 0 failed\n$")
  message(FATAL_ERROR "the subset's check of its own commands ${commands} exited ${rc}:\n${out}${err}")
endif()

# 4: the same picture
must_succeed("the subset's psxgte scene" ${EMU} ${sub_cli} scene ${SCENE} --image ${DIR}/subset.png)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${DIR}/full.png ${DIR}/subset.png
                RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  message(FATAL_ERROR "${DIR}/subset.png (the subset's) differs from ${DIR}/full.png")
endif()

# 5: the trace replays
run(rc out err ${EMU} ${sub_cli} replay --quiet ${DIR}/scene.trace)
if(NOT rc EQUAL 0 OR NOT out MATCHES "(^|\n)[1-9][0-9]* passed, 0 failed\n$")
  message(FATAL_ERROR "the subset's replay of the scene's trace exited ${rc}:\n${out}${err}")
endif()

# 6: a command the scene does not use is not built, and says so
run(rc out err ${EMU} ${sub_cli} check --quiet --opcode ${UNUSED} ${VEC})
if(NOT rc EQUAL 1 OR NOT out MATCHES "(^|\n)0 passed, 0 failed, [1-9][0-9]* not built\n$" OR
   NOT err MATCHES "(^|\n)psxgte: ${UNUSED} is not built \\(PSXGTE_COMMANDS\\)\n")
  message(FATAL_ERROR "the subset's check of ${UNUSED} exited ${rc} (expected 1, not built):\n"
          "${out}${err}")
endif()
message(STATUS "${SCENE}: ${commands}; the subset draws the same PNG, replays its trace and "
        "leaves ${UNUSED} out")
