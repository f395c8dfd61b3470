set(VEC_DIR ${PROJECT_SOURCE_DIR}/vectors)
set(VEC_FILES
  ${VEC_DIR}/ps1-tests-gte.vec
  ${VEC_DIR}/psx-hardware-tests.vec
  ${VEC_DIR}/pcsx-redux-gte.vec)

foreach(vec ${VEC_FILES})
  get_filename_component(stem ${vec} NAME_WE)
  add_test(NAME vectors.${stem} COMMAND psxgte_cli check --quiet ${vec})
endforeach()
add_test(NAME vectors.all COMMAND psxgte_cli check --quiet ${VEC_FILES})
set_tests_properties(vectors.all PROPERTIES PASS_REGULAR_EXPRESSION "^1327 passed, 0 failed")

# ---------------------------------------------------------------- traces
set(TRACE_DATA ${PROJECT_SOURCE_DIR}/tests/data)
set(EXPECT ${CMAKE_COMMAND} -DPROG=$<TARGET_FILE:psxgte_cli>)
set(EXPECT_SCRIPT -P ${PROJECT_SOURCE_DIR}/tests/expect.cmake)

# Every .vec file replays as a trace with exactly the totals of 'check'.
foreach(vec ${VEC_FILES})
  get_filename_component(stem ${vec} NAME_WE)
  add_test(NAME trace.vec.${stem}
    COMMAND ${EXPECT} "-DARGS=replay|--quiet|${vec}" "-DSAME_ARGS=check|--quiet|${vec}"
            "-DOUT1=^[0-9]+ passed, 0 failed\n$" ${EXPECT_SCRIPT})
endforeach()
string(REPLACE ";" "|" vec_args "${VEC_FILES}")
add_test(NAME trace.vec.all
  COMMAND ${EXPECT} "-DARGS=replay|${vec_args}" "-DOUT1=^1327 passed, 0 failed\n$"
          ${EXPECT_SCRIPT})

# Multi-command traces whose FIFO state carries over (values by hand).
add_test(NAME trace.ncdt_mesh
  COMMAND ${EXPECT} "-DARGS=replay|${TRACE_DATA}/ncdt_mesh.trace"
          "-DOUT1=^3 passed, 0 failed\n$" ${EXPECT_SCRIPT})
add_test(NAME trace.fifo
  COMMAND ${EXPECT} "-DARGS=replay|${TRACE_DATA}/fifo.trace"
          "-DOUT1=^8 passed, 0 failed\n$" ${EXPECT_SCRIPT})
add_test(NAME trace.stdin
  COMMAND sh -c "$<TARGET_FILE:psxgte_cli> replay - < ${TRACE_DATA}/fifo.trace")
set_tests_properties(trace.stdin PROPERTIES PASS_REGULAR_EXPRESSION "^8 passed, 0 failed\n$")

# A failing trace: the diagnostic itself is checked.
add_test(NAME trace.fail_report
  COMMAND ${EXPECT} "-DARGS=replay|${TRACE_DATA}/fail.trace" -DRC=1
          "-DOUT1=fail\\.trace:24: wrong:  RGB0     expected 300248a1, actual 300248a0\n"
          "-DOUT2=fail\\.trace:26: wrong:  FLAG     expected 00400000, actual 81000000; missing: IR3; unexpected: ERROR IR1\n"
          "-DOUT3=\n1 passed, 1 failed\n$" "-DNOT1=RGB1" ${EXPECT_SCRIPT})

# run: final registers, decoded.
add_test(NAME trace.run
  COMMAND ${EXPECT} "-DARGS=run|${TRACE_DATA}/ncdt_mesh.trace|--reg|RGB0,FLAG|--reg|SXY2|--reg|L11L12"
          "-DOUT1=^SXY2     00000000  x=0 y=0\nRGB0     30108080  r=128 g=128 b=16 code=48\nL11L12   00001000  L11=4096 L12=0\nFLAG     81000000  ERROR IR1\n$"
          ${EXPECT_SCRIPT})

# needs: exactly NCDT's variant, FLAG read after it.
add_test(NAME trace.needs_ncdt
  COMMAND ${EXPECT} "-DARGS=needs|${TRACE_DATA}/ncdt_mesh.trace"
          "-DOUT1=command variants:\n  NCDT sf=1 lm=1 +2\nregisters"
          "-DOUT2=FLAG read after a command set it: yes, 2 time"
          "-DOUT3=\n  IR1 +2 command\\(s\\): NCDT\n"
          "-DOUT4=\ncommands: NCDT\nPSXGTE_COMMANDS=NCDT\n$"
          "-DOUT5=registers the commands write: +IR1 IR2 IR3 RGB0 RGB1 RGB2 MAC1 MAC2 MAC3 FLAG\n"
          ${EXPECT_SCRIPT})
add_test(NAME trace.needs_fifo
  COMMAND ${EXPECT} "-DARGS=needs|${TRACE_DATA}/fifo.trace"
          "-DOUT1=\nPSXGTE_COMMANDS=AVSZ3;AVSZ4;NCDS;NCLIP;RTPS\n$"
          "-DOUT2=  NCLIP +2\n" "-DOUT3=  RTPS sf=1 lm=0 +3\n" ${EXPECT_SCRIPT})

# Malformed input: exit 2, FILE:LINE:COL, nothing on standard output.
foreach(bad
    "unknown_reg.trace:2:3: unknown register 'FOO'"
    "unknown_mnemonic.trace:2:1: unknown statement or mnemonic 'NCDX'"
    "bad_hex.trace:1:7: bad value"
    "overlong_hex.trace:1:7: more than 8 hex digits"
    "field_range.trace:1:9: field sf='2' out of range"
    "cmd_wide.trace:1:5: command word wider than 25 bits"
    "truncated.trace:2:11: truncated"
    "truncated.vec:3:1: file ends inside case 'a'"
    "garbage.bin:1:[0-9]+: binary data")
  string(REGEX MATCH "^[^:]+" file "${bad}")
  add_test(NAME trace.bad.${file}
    COMMAND ${EXPECT} "-DARGS=replay|${TRACE_DATA}/fifo.trace|${TRACE_DATA}/bad/${file}" -DRC=2
            "-DERR1=bad/${bad}" "-DNOT1=." ${EXPECT_SCRIPT})
endforeach()
add_test(NAME trace.bad.long_line
  COMMAND ${EXPECT} "-DARGS=replay|${CMAKE_CURRENT_BINARY_DIR}/long_line.trace" -DRC=2
          -DLONG_LINE=${CMAKE_CURRENT_BINARY_DIR}/long_line.trace
          "-DERR1=long_line\\.trace:1:65537: line longer than 65536 bytes" "-DNOT1=."
          ${EXPECT_SCRIPT})

# import, then replay: the round trip passes.
add_test(NAME trace.import.avocado
  COMMAND ${EXPECT} "-DARGS=import|avocado|${TRACE_DATA}/avocado-sample.log|-o|${CMAKE_CURRENT_BINARY_DIR}/avocado.trace"
          "-DTHEN_ARGS=replay|${CMAKE_CURRENT_BINARY_DIR}/avocado.trace"
          "-DOUT1=^4 passed, 0 failed\n$" ${EXPECT_SCRIPT})
add_test(NAME trace.import.pcsx
  COMMAND ${EXPECT} "-DARGS=import|${TRACE_DATA}/pcsx-sample.log|-o|${CMAKE_CURRENT_BINARY_DIR}/pcsx.trace"
          "-DTHEN_ARGS=replay|${CMAKE_CURRENT_BINARY_DIR}/pcsx.trace"
          "-DOUT1=^5 passed, 0 failed\n$" ${EXPECT_SCRIPT})
add_test(NAME trace.import.bad
  COMMAND ${EXPECT} "-DARGS=import|pcsx|${TRACE_DATA}/bad/pcsx-bad.log|-o|${CMAKE_CURRENT_BINARY_DIR}/pcsx-bad.trace"
          -DRC=2 -DNO_FILE=${CMAKE_CURRENT_BINARY_DIR}/pcsx-bad.trace
          "-DERR1=pcsx-bad\\.log:3:8: more than 8 hex digits" ${EXPECT_SCRIPT})
add_test(NAME trace.import.bad_avocado
  COMMAND ${EXPECT} "-DARGS=import|${TRACE_DATA}/bad/avocado-bad.log|-o|${CMAKE_CURRENT_BINARY_DIR}/avocado-bad.trace"
          -DRC=2 -DNO_FILE=${CMAKE_CURRENT_BINARY_DIR}/avocado-bad.trace
          "-DERR1=avocado-bad\\.log:3:32: expected a number 0..3" ${EXPECT_SCRIPT})

# The report is held back when a later file is malformed; --stream is not.
add_test(NAME trace.held_report
  COMMAND ${EXPECT} "-DARGS=replay|${TRACE_DATA}/fail.trace|${TRACE_DATA}/bad/unknown_reg.trace"
          -DRC=2 "-DERR1=unknown_reg\\.trace:2:3: unknown register" "-DNOT1=." ${EXPECT_SCRIPT})
add_test(NAME trace.stream_report
  COMMAND ${EXPECT} "-DARGS=replay|--stream|${TRACE_DATA}/fail.trace|${TRACE_DATA}/bad/unknown_reg.trace"
          -DRC=2 "-DOUT1=fail\\.trace:24: wrong:  RGB0 " "-DNOT1=passed" ${EXPECT_SCRIPT})
# The benchmark runs (its figures are not checked: it is not a timed test).
add_test(NAME trace.bench_runs
  COMMAND ${EXPECT} "-DARGS=replay|--bench|${TRACE_DATA}/fifo.trace"
          "-DOUT1=^bench: 1 file\\(s\\)" "-DOUT2=replay \\(parse \\+ execute\\)" ${EXPECT_SCRIPT})
