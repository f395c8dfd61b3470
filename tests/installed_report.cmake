# The installed `psxgte report` works without the source or build tree:
# the prefix package.install filled is copied to another place (so nothing
# is found through a path this build knows), and the copy's report runs
# there with no --vectors: it must find the installed vectors and measure
# the installed library, and give the hardware-vector count docs/report.md
# gives.
#   cmake -DPREFIX=dir -DWORK=dir -DDOC=docs/report.md [-DEMU=emu|args] [-DEXE=.exe]
#         -P installed_report.cmake
cmake_minimum_required(VERSION 3.16)
string(REPLACE "|" ";" EMU "${EMU}")
set(copy ${WORK}/relocated-prefix)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${copy})
file(COPY ${PREFIX}/ DESTINATION ${copy})
execute_process(COMMAND ${EMU} ${copy}/bin/psxgte${EXE} report --out ${WORK}/out
                WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
string(REPLACE "\r" "" out "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed psxgte report exited ${rc}:\n${out}${err}")
endif()
if(NOT out MATCHES "vectors from [^\n]*relocated-prefix[^\n]*share.psxgte.vectors\\)\n$")
  message(FATAL_ERROR "the report did not use the installed vectors:\n${out}")
endif()
file(READ ${WORK}/out/report.md md)
file(READ ${DOC} doc)
string(REGEX MATCH "## Hardware vectors \\([0-9]+ cases" want "${doc}")
string(REGEX MATCH "## Hardware vectors \\([0-9]+ cases" got "${md}")
if(NOT want OR NOT got STREQUAL want)
  message(FATAL_ERROR "hardware vectors: '${got}', docs/report.md says '${want}'")
endif()
# The sizes: the variants' table when this build has them (their build tree
# is still here), else the installed library, measured or said why not.
if(NOT md MATCHES "\\| configuration \\| commands \\|")
  if(NOT md MATCHES "This psxgte's library \\([^)\n]*relocated-prefix[^)\n]*(\\; commands: [^)\n]*\\): [0-9]+ code bytes|\\) holds no ELF64 objects)")
    string(REGEX MATCH "<!-- report:sizes -->.*<!-- /report -->" sizes "${md}")
    message(FATAL_ERROR "the sizes do not measure the installed library:\n${sizes}")
  endif()
endif()
# Without the installed vectors it says where it looked, and exits 2.
file(REMOVE_RECURSE ${copy}/share)
execute_process(COMMAND ${EMU} ${copy}/bin/psxgte${EXE} report --out ${WORK}/never
                WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out2
                ERROR_VARIABLE err)
string(REPLACE "\r" "" err "${err}")
if(NOT rc EQUAL 2 OR NOT err MATCHES "^psxgte report: no vector directory: neither [^\n]*relocated-prefix[^\n]* nor [^\n]* exists \\(give --vectors DIR\\)\n$"
   OR EXISTS ${WORK}/never)
  message(FATAL_ERROR "without its vectors: exit ${rc}, stderr:\n${err}")
endif()
message(STATUS "installed report: ${out}")
