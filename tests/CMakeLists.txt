set(VEC_DIR ${PROJECT_SOURCE_DIR}/vectors)

# ctest runs a target through CMAKE_CROSSCOMPILING_EMULATOR by itself, but
# not a program started by sh or a cmake -P script: those get the emulator
# (empty in a native build) as PSXGTE_EMU, or the CLI as CLI.
set(PSXGTE_EMU ${CMAKE_CROSSCOMPILING_EMULATOR})
set(CLI ${PSXGTE_EMU} $<TARGET_FILE:psxgte_cli>)
string(REPLACE ";" " " PSXGTE_EMU_SH "${PSXGTE_EMU}")
# |-separated for a -D option kept in a list variable, which a ; would split
string(REPLACE ";" "|" PSXGTE_EMU_BAR "${PSXGTE_EMU}")
# The nested builds below and the consumer projects need the toolchain file
# by absolute path (a relative one is relative to this build tree).
set(PSXGTE_TOOLCHAIN)
if(CMAKE_TOOLCHAIN_FILE)
  get_filename_component(PSXGTE_TOOLCHAIN ${CMAKE_TOOLCHAIN_FILE} ABSOLUTE BASE_DIR ${CMAKE_BINARY_DIR})
  if(NOT EXISTS ${PSXGTE_TOOLCHAIN})
    get_filename_component(PSXGTE_TOOLCHAIN ${CMAKE_TOOLCHAIN_FILE} ABSOLUTE BASE_DIR ${PROJECT_SOURCE_DIR})
  endif()
endif()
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

# Malformed input: exit 2 with FILE:LINE: and no report.
set(EXPECT_SH ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(BAD ${CMAKE_CURRENT_SOURCE_DIR}/bad)
foreach(bad truncated badhex reg64 opcode overlong empty binary garbage opcode26 nocases)
  add_test(NAME check.bad.${bad}
    COMMAND sh ${EXPECT_SH} 2 "^${BAD}/${bad}\\.vec:[0-9]+: " ${CLI} check ${BAD}/${bad}.vec)
endforeach()
add_test(NAME check.bad.missing_file
  COMMAND sh ${EXPECT_SH} 2 "^${BAD}/no-such\\.vec:0: cannot open" ${CLI} check ${BAD}/no-such.vec)
add_test(NAME check.bad.unknown_option
  COMMAND sh ${EXPECT_SH} 2 "unknown option" ${CLI} check --bogus ${VEC_DIR}/psx-hardware-tests.vec)
add_test(NAME check.bad.unknown_filter
  COMMAND sh ${EXPECT_SH} 2 "unknown opcode 'FOO'" ${CLI} check --opcode FOO ${VEC_DIR}/psx-hardware-tests.vec)
# A bad file among good ones: nothing is reported for the good ones either.
add_test(NAME check.bad.no_partial_report
  COMMAND sh ${EXPECT_SH} 2 "^${BAD}/badhex\\.vec:2: value '0000000g' is not hex$" ${CLI} check ${VEC_DIR}/psx-hardware-tests.vec ${BAD}/badhex.vec)

# Filters and failure reports.
add_test(NAME check.filter.ncds
  COMMAND sh ${EXPECT_SH} 0 "^50 passed, 0 failed$" ${CLI} check --opcode NCDS ${VEC_DIR}/ps1-tests-gte.vec)
add_test(NAME check.filter.none
  COMMAND sh ${EXPECT_SH} 0 "^50 passed, 0 failed$" ${CLI} check -q --opcode none ${VEC_DIR}/ps1-tests-gte.vec)
add_test(NAME check.failure_report
  COMMAND sh ${EXPECT_SH} 1 "^  FLAG     expected 80400000, actual 00400000; missing: ERROR$" ${CLI} check ${CMAKE_CURRENT_SOURCE_DIR}/data/wrong-flag.vec)
add_test(NAME check.failure_summary
  COMMAND sh ${EXPECT_SH} 1 "^1 passed, 1 failed$" ${CLI} check ${CMAKE_CURRENT_SOURCE_DIR}/data/wrong-flag.vec)

# A C test program on the one harness (test_util.h): strict C99, the
# project's warnings, the tests folder on the include path.
function(psxgte_c_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;DEFS;ARGS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  set_target_properties(${name} PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
  target_compile_options(${name} PRIVATE ${PSXGTE_WARNINGS})
  target_compile_definitions(${name} PRIVATE _POSIX_C_SOURCE=200809L ${T_DEFS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${T_LIBS})
  if(PSXGTE_LIBM)
    target_link_libraries(${name} PRIVATE ${PSXGTE_LIBM}) # the harness uses sqrt and lround
  endif()
endfunction()

# Unit tests.
foreach(t test_regs test_decisions)
  psxgte_c_test(${t} SOURCES ${t}.c LIBS psxgte_tools)
  add_test(NAME unit.${t} COMMAND ${t})
endforeach()
# The README's example as printed there (it does not use the harness).
add_executable(readme_example readme_example.c)
target_link_libraries(readme_example PRIVATE psxgte)
set_target_properties(readme_example PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(readme_example PRIVATE ${PSXGTE_WARNINGS})
add_test(NAME unit.readme_example COMMAND readme_example)

# The public header alone, as strict C99 and (when a C++ compiler exists) C++.
add_library(header_c99 OBJECT header_c99.c)
target_link_libraries(header_c99 PRIVATE psxgte)
set_target_properties(header_c99 PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(header_c99 PRIVATE -Wall -Wextra -Wpedantic -pedantic-errors -Werror)
include(CheckLanguage)
if(CMAKE_CROSSCOMPILING AND NOT CMAKE_CXX_COMPILER)
  # check_language would find the host's C++ compiler
  add_test(NAME unit.header_cxx COMMAND ${CMAKE_COMMAND} -E echo
    "skipped: the toolchain file names no C++ compiler")
  set_tests_properties(unit.header_cxx PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
else()
  check_language(CXX)
endif()
if(CMAKE_CXX_COMPILER)
  enable_language(CXX)
  add_executable(header_cxx header_cxx.cpp)
  target_link_libraries(header_cxx PRIVATE psxgte)
  set_target_properties(header_cxx PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF)
  target_compile_options(header_cxx PRIVATE -Wall -Wextra -Wpedantic -Werror)
  add_test(NAME unit.header_cxx COMMAND header_cxx)
endif()

# Library integration: savestates, timing, liveness, hooks, packaging, docs.
include(${CMAKE_CURRENT_SOURCE_DIR}/integration.cmake)

# The SSE2 lanes' FLAG table against the FLAG layout: it reads an internal
# symbol, so it links a static build of the library (psxgte_hooks when
# psxgte itself is shared).
get_target_property(PSXGTE_LIB_TYPE psxgte TYPE)
if(PSXGTE_LIB_TYPE STREQUAL "STATIC_LIBRARY")
  psxgte_c_test(test_lane_flag SOURCES test_lane_flag.c LIBS psxgte_tools)
else()
  psxgte_c_test(test_lane_flag SOURCES test_lane_flag.c LIBS psxgte_hooks_tools)
endif()
add_test(NAME unit.lane_flag COMMAND test_lane_flag)

# Batch implementations against the CPU's own feature report, on this CPU
# and (native x86-64 builds with qemu-x86_64) on emulated CPUs without
# SSE4.1 (qemu64), without AVX (Nehalem) and without AVX-512 (Haswell).
psxgte_c_test(test_batch_impl SOURCES test_batch_impl.c LIBS psxgte_tools
  DEFS ${PSXGTE_SOURCE_DEFS})
add_test(NAME api.batch_impl COMMAND test_batch_impl)
if(NOT CMAKE_CROSSCOMPILING AND CMAKE_SIZEOF_VOID_P EQUAL 8 AND
   CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  find_program(PSXGTE_QEMU_X86_64 qemu-x86_64)
  if(PSXGTE_QEMU_X86_64)
    foreach(cpu qemu64 Nehalem Haswell)
      string(TOLOWER ${cpu} cpu_name)
      add_test(NAME api.batch_impl.${cpu_name}
        COMMAND ${PSXGTE_QEMU_X86_64} -cpu ${cpu} $<TARGET_FILE:test_batch_impl>)
    endforeach()
  endif()
endif()

# ---------------------------------------------------------------- scenes
# Unit tests of the scene tools, plus a re-execution of the golden traces.
psxgte_c_test(test_scene SOURCES test_scene.c LIBS psxgte_tools)
file(GLOB SCENE_EXAMPLES ${PROJECT_SOURCE_DIR}/examples/scenes/*.scene)
set(SCENE_GOLDEN_DIR ${CMAKE_CURRENT_SOURCE_DIR}/golden/scenes)
set(SCENE_GOLDEN_TRACES)
foreach(scene ${SCENE_EXAMPLES})
  get_filename_component(stem ${scene} NAME_WE)
  list(APPEND SCENE_GOLDEN_TRACES ${SCENE_GOLDEN_DIR}/${stem}.trace)
  add_test(NAME scene.golden.${stem}
    COMMAND ${CMAKE_COMMAND} -DPSXGTE=$<TARGET_FILE:psxgte_cli> "-DEMU=${PSXGTE_EMU}" -DSCENE=${scene}
            -DGOLDEN=${SCENE_GOLDEN_DIR}/${stem} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/scene-${stem}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/scene_golden.cmake)
  # 'psxgte replay' checks every read of the golden trace, and 'psxgte
  # needs' must list exactly the commands the scene's "# needs:" line names
  # (when those commands are built in)
  if(EXISTS ${PROJECT_SOURCE_DIR}/tools/cli/cmd_replay.c)
    add_test(NAME scene.replay.${stem}
      COMMAND psxgte_cli replay ${SCENE_GOLDEN_DIR}/${stem}.trace)
  endif()
  file(STRINGS ${scene} needs REGEX "^# needs: ")
  if(EXISTS ${PROJECT_SOURCE_DIR}/tools/cli/cmd_needs.c AND needs)
    string(REGEX REPLACE "^# needs: " "" needs "${needs}")
    string(REPLACE " " "." needs "${needs}")
    add_test(NAME scene.needs.${stem}
      COMMAND psxgte_cli needs ${SCENE_GOLDEN_DIR}/${stem}.trace)
    set_tests_properties(scene.needs.${stem} PROPERTIES
      PASS_REGULAR_EXPRESSION "PSXGTE_COMMANDS=${needs}(\r?\n|$)")
  endif()
endforeach()
add_test(NAME scene.unit COMMAND test_scene ${SCENE_GOLDEN_TRACES})
file(GLOB SCENE_BAD ${CMAKE_CURRENT_SOURCE_DIR}/scenes/bad/*.scene)
foreach(scene ${SCENE_BAD})
  get_filename_component(stem ${scene} NAME_WE)
  add_test(NAME scene.bad.${stem}
    COMMAND ${CMAKE_COMMAND} -DPSXGTE=$<TARGET_FILE:psxgte_cli> "-DEMU=${PSXGTE_EMU}" -DSCENE=${scene}
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bad-${stem}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/scene_bad.cmake)
endforeach()
add_test(NAME scene.unwritable
  COMMAND ${CMAKE_COMMAND} -DPSXGTE=$<TARGET_FILE:psxgte_cli> "-DEMU=${PSXGTE_EMU}"
          -DSCENE=${PROJECT_SOURCE_DIR}/examples/scenes/cube-saturate.scene
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/unwritable
          -P ${CMAKE_CURRENT_SOURCE_DIR}/scene_unwritable.cmake)
# No scene file: exit 2 with the usage text, nothing written.
add_test(NAME scene.usage
  COMMAND sh ${EXPECT_SH} 2 "^usage: psxgte scene FILE \\[--trace OUT\\] \\[--image OUT\\.png\\] \\[--aspect N:D\\]$"
          ${CLI} scene)
# The widescreen correction: a 16:9 image of a bundled scene (the torus keeps
# its triangle count but loses some to the narrower projection), a bad ratio,
# and --aspect with --trace refused (a trace replays at 4:3).
add_test(NAME scene.aspect
  COMMAND sh ${EXPECT_SH} 0 "^.*torus-lights\\.scene: 1600 triangles: 730 drawn, 870 back faces"
          ${CLI} scene ${PROJECT_SOURCE_DIR}/examples/scenes/torus-lights.scene
          --image ${CMAKE_CURRENT_BINARY_DIR}/torus-16-9.png --aspect 16:9)
add_test(NAME scene.aspect_bad
  COMMAND sh ${EXPECT_SH} 2 "^psxgte scene: --aspect takes N:D with 1\\.\\.65535 each \\(e\\.g\\. 16:9\\), not '16x9'$"
          ${CLI} scene ${PROJECT_SOURCE_DIR}/examples/scenes/torus-lights.scene
          --image ${CMAKE_CURRENT_BINARY_DIR}/never.png --aspect 16x9)
add_test(NAME scene.aspect_trace
  COMMAND sh ${EXPECT_SH} 2 "^psxgte scene: --aspect cannot be combined with --trace"
          ${CLI} scene ${PROJECT_SOURCE_DIR}/examples/scenes/torus-lights.scene
          --trace ${CMAKE_CURRENT_BINARY_DIR}/never.trace --aspect 21:9)

# ---------------------------------------------------------------- traces
set(TRACE_DATA ${PROJECT_SOURCE_DIR}/tests/data)
set(EXPECT ${CMAKE_COMMAND} -DPROG=$<TARGET_FILE:psxgte_cli> "-DEMU=${PSXGTE_EMU_BAR}")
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
  COMMAND sh -c "${PSXGTE_EMU_SH} $<TARGET_FILE:psxgte_cli> replay - < ${TRACE_DATA}/fifo.trace")
set_tests_properties(trace.stdin PROPERTIES PASS_REGULAR_EXPRESSION "^8 passed, 0 failed\r?\n$")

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
          "-DOUT4=\ncommands: NCDT\n-DPSXGTE_COMMANDS=NCDT\n$"
          "-DOUT5=registers the commands write: +IR1 IR2 IR3 RGB0 RGB1 RGB2 MAC1 MAC2 MAC3 IRGB ORGB FLAG\n"
          ${EXPECT_SCRIPT})
add_test(NAME trace.needs_fifo
  COMMAND ${EXPECT} "-DARGS=needs|${TRACE_DATA}/fifo.trace"
          "-DOUT1=\n-DPSXGTE_COMMANDS=AVSZ3,AVSZ4,NCDS,NCLIP,RTPS\n$"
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
    "extra.trace:2:9: unexpected text '4'"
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
# The benchmark: its counts are those of the file (size from CMake, 79
# statements and 8 commands in fifo.trace), each phase reports a time, a
# rate and its ratio to tokenising. The times themselves are not checked:
# this is not a timed test.
file(SIZE ${TRACE_DATA}/fifo.trace fifo_bytes)
set(bench_row "[0-9]+\\.[0-9]+ ms +[0-9]+\\.[0-9]+ MB/s +[0-9]+ commands/s +[0-9]+\\.[0-9]+x tokenise\n")
add_test(NAME trace.bench_runs
  COMMAND ${EXPECT} "-DARGS=replay|--bench|${TRACE_DATA}/fifo.trace"
          "-DOUT1=^bench: 1 file\\(s\\), ${fifo_bytes} bytes, [1-9][0-9]* tokens, 79 statements, 8 commands\n"
          "-DOUT2=\n  read \\+ tokenise +${bench_row}"
          "-DOUT3=\n  parse only +${bench_row}"
          "-DOUT4=\n  replay \\(parse \\+ execute\\) +${bench_row}$" ${EXPECT_SCRIPT})

# ---------------------------------------------------------------- tiers
# Hand-derived specification cases, then the tier properties (docs/tiers.md)
# over every vector, those cases and the generated stiff/extreme suite.
set(SPEC_VEC ${CMAKE_CURRENT_SOURCE_DIR}/spec-boundaries.vec)
add_test(NAME spec.boundaries COMMAND psxgte_cli check ${SPEC_VEC})
psxgte_c_test(tier_props SOURCES tier_props.c LIBS psxgte_tools)
add_test(NAME tiers.properties COMMAND tier_props ${VEC_FILES} ${SPEC_VEC})
# FLOAT against the test's own double evaluation and its error bound on the
# scene traces; PRECISE colours rounding both ways (test_tier_values.c).
psxgte_c_test(test_tier_values SOURCES test_tier_values.c LIBS psxgte_tools)
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(PSXGTE_TIER_STATES 300)
else()
  set(PSXGTE_TIER_STATES 3000)
endif()
add_test(NAME tiers.values
  COMMAND test_tier_values --states ${PSXGTE_TIER_STATES} ${SCENE_GOLDEN_TRACES} ${VEC_FILES} ${SPEC_VEC})
foreach(tier noflags precise)
  add_test(NAME tiers.${tier}.vectors
           COMMAND psxgte_cli check --quiet --tier ${tier} ${VEC_FILES} ${SPEC_VEC})
  add_test(NAME tiers.${tier}.replay
           COMMAND psxgte_cli replay --quiet --tier ${tier} ${VEC_FILES} ${SPEC_VEC})
  set_tests_properties(tiers.${tier}.replay PROPERTIES PASS_REGULAR_EXPRESSION "^1376 passed, 0 failed")
endforeach()

# A second configuration of this source tree, built as the test NAME.build
# (fixture NAME) into tests/NAME with the CLI and the extra cache options;
# its psxgte CLI is NAME_CLI.
function(psxgte_variant_build name)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set(toolchain)
  if(PSXGTE_TOOLCHAIN)
    set(toolchain -DCMAKE_TOOLCHAIN_FILE=${PSXGTE_TOOLCHAIN})
  endif()
  set(${name}_CLI ${dir}/psxgte${CMAKE_EXECUTABLE_SUFFIX} PARENT_SCOPE)
  add_test(NAME ${name}.build
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${PROJECT_SOURCE_DIR} ${dir}
      --build-generator ${CMAKE_GENERATOR}
      --build-options
        ${ARGN}
        -DPSXGTE_BUILD_TESTS=OFF -DPSXGTE_BUILD_TOOLS=ON -DPSXGTE_SIZE_VARIANTS=OFF
        -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
        -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER} ${toolchain}
        "-DCMAKE_C_FLAGS=${CMAKE_C_FLAGS}"
        "-DCMAKE_EXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
        -DPSXGTE_WERROR=${PSXGTE_WERROR})
  # a whole build of the CLI: slow with a cross compiler on a busy machine
  set_tests_properties(${name}.build PROPERTIES FIXTURES_SETUP ${name} TIMEOUT 900)
endfunction()

# ---------------------------------------------------------------- subset
# A second build with only RTPT, NCDT, AVSZ3 and NCLIP compiled in: it must
# pass every vector of those commands and report every other command's
# vectors as not built.
psxgte_variant_build(subset -DPSXGTE_COMMANDS=RTPT,NCDT,AVSZ3,NCLIP)
add_test(NAME subset.passes_its_commands
  COMMAND ${PSXGTE_EMU} ${subset_CLI} check --quiet --opcode RTPT,NCDT,AVSZ3,NCLIP,none ${VEC_FILES} ${SPEC_VEC})
set_tests_properties(subset.passes_its_commands PROPERTIES FIXTURES_REQUIRED subset
  PASS_REGULAR_EXPRESSION "^[1-9][0-9]* passed, 0 failed\r?\n$")
add_test(NAME subset.refuses_the_rest
  COMMAND ${PSXGTE_EMU} ${subset_CLI} check --quiet
    --opcode 0x00,RTPS,OP,DPCS,INTPL,MVMVA,NCDS,CDP,0x1A,NCCS,CC,NCS,NCT,SQR,DCPL,DPCT,AVSZ4,GPF,GPL,NCCT
    ${VEC_FILES} ${SPEC_VEC})
set_tests_properties(subset.refuses_the_rest PROPERTIES FIXTURES_REQUIRED subset
  PASS_REGULAR_EXPRESSION "(^|\n)0 passed, 0 failed, [1-9][0-9]* not built\r?\n$")
# Not built is never a pass and never silent, in every subcommand that
# executes commands (torus-lights uses NCCT, which this build leaves out).
add_test(NAME subset.replay_totals_equal_check
  COMMAND ${CMAKE_COMMAND} -DCLI=${subset_CLI} "-DEMU=${PSXGTE_EMU}" "-DFILES=${VEC_FILES}"
    -DEXPECT_EXIT=1 -P ${CMAKE_CURRENT_SOURCE_DIR}/same_totals.cmake)
add_test(NAME full.replay_totals_equal_check
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:psxgte_cli> "-DEMU=${PSXGTE_EMU}"
    "-DFILES=${VEC_FILES}" -DEXPECT_EXIT=0 -P ${CMAKE_CURRENT_SOURCE_DIR}/same_totals.cmake)
set(torus_trace ${CMAKE_CURRENT_SOURCE_DIR}/golden/scenes/torus-lights.trace)
set(torus_scene ${PROJECT_SOURCE_DIR}/examples/scenes/torus-lights.scene)
add_test(NAME subset.replay_names_not_built
  COMMAND sh ${EXPECT_SH} 1 "^psxgte: NCCT is not built \\(PSXGTE_COMMANDS\\)$"
    ${PSXGTE_EMU} ${subset_CLI} replay --quiet ${torus_trace})
add_test(NAME subset.replay_counts_not_built
  COMMAND sh ${EXPECT_SH} 1 "^0 passed, 0 failed, 2 not built$"
    ${PSXGTE_EMU} ${subset_CLI} replay --quiet ${torus_trace})
add_test(NAME subset.check_names_not_built
  COMMAND sh ${EXPECT_SH} 1 "^psxgte: NCCS is not built \\(PSXGTE_COMMANDS\\)$"
    ${PSXGTE_EMU} ${subset_CLI} check --quiet --opcode NCCS ${VEC_FILES})
add_test(NAME subset.run_refuses
  COMMAND sh ${EXPECT_SH} 2 "^psxgte: NCCT is not built \\(PSXGTE_COMMANDS\\)$"
    ${PSXGTE_EMU} ${subset_CLI} run ${torus_trace})
add_test(NAME subset.scene_refuses
  COMMAND sh ${EXPECT_SH} 2 "commands are not in this build; nothing written$"
    ${PSXGTE_EMU} ${subset_CLI} scene ${torus_scene}
    --image ${CMAKE_CURRENT_BINARY_DIR}/subset-torus-never.png)
add_test(NAME subset.bench_refuses
  COMMAND sh ${EXPECT_SH} 2 "^psxgte: NCCT is not built \\(PSXGTE_COMMANDS\\)$"
    ${PSXGTE_EMU} ${subset_CLI} bench --command NCCT --iterations 10)
add_test(NAME subset.needs_limiters_not_known
  COMMAND sh ${EXPECT_SH} 0 "^limiters that fired \\(FLAG bits after each command\\): not known"
    ${PSXGTE_EMU} ${subset_CLI} needs ${torus_trace})
set_tests_properties(subset.replay_totals_equal_check subset.replay_names_not_built
  subset.replay_counts_not_built subset.check_names_not_built subset.run_refuses
  subset.scene_refuses subset.bench_refuses subset.needs_limiters_not_known
  PROPERTIES FIXTURES_REQUIRED subset)
# 'psxgte needs': a shell-pasteable option and a cmake -C file.
add_test(NAME needs.option_pasteable
  COMMAND sh ${EXPECT_SH} 0 "^-DPSXGTE_COMMANDS=AVSZ3,MVMVA,NCCT,NCLIP,RTPT$"
    ${PSXGTE_EMU} $<TARGET_FILE:psxgte_cli> needs ${torus_trace})
add_test(NAME needs.cmake_needs_a_name
  COMMAND sh ${EXPECT_SH} 2 "^psxgte needs: --cmake needs a file name$"
    ${PSXGTE_EMU} $<TARGET_FILE:psxgte_cli> needs ${torus_trace} --cmake)
add_test(NAME needs.cmake_given_twice
  COMMAND sh ${EXPECT_SH} 2 "^psxgte needs: --cmake given twice$"
    ${PSXGTE_EMU} $<TARGET_FILE:psxgte_cli> needs --cmake a.cmake --cmake b.cmake ${torus_trace})
if(PSXGTE_SIZE_VARIANTS)
  add_test(NAME subset.code_left_out
    COMMAND ${CMAKE_COMMAND} -DLIB=$<TARGET_FILE:psxgte_size_rtps>
      -DFULL=$<TARGET_FILE:psxgte_size_full>
      -DBUILT=rtps
      -DLEFT_OUT=rtpt,nclip,avsz3,avsz4,mvmva,sqr,op,ncs,nct,nccs,ncct,ncds,ncdt,cc,cdp,dcpl,dpcs,dpct,intpl,gpf,gpl
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_subset_lib.cmake)
endif()

# ---------------------------------------------------------------- portable
# A build with -DPSXGTE_NO_SIMD=ON: the portable command bodies that CPUs
# without SSE2 get (and no batch kernels) must pass every vector too.
psxgte_variant_build(portable -DPSXGTE_NO_SIMD=ON)
foreach(tier exact noflags)
  add_test(NAME portable.vectors.${tier}
    COMMAND ${PSXGTE_EMU} ${portable_CLI} check --quiet --tier ${tier} ${VEC_FILES} ${SPEC_VEC})
  set_tests_properties(portable.vectors.${tier} PROPERTIES FIXTURES_REQUIRED portable
    PASS_REGULAR_EXPRESSION "^[1-9][0-9]* passed, 0 failed\r?\n$")
endforeach()

# The independent oracle: vectors through it alone, and the differential
# run of random and boundary states against the library.
add_subdirectory(oracle)

# Decode-once and batch paths against single psxgte_execute calls.
psxgte_c_test(test_diff_decode SOURCES test_diff_decode.c LIBS psxgte_tools
  DEFS PSXGTE_TEST_SPECIALISED=$<BOOL:${PSXGTE_DECODE_SPECIALISED}>)
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  add_test(NAME diff.decode_batch COMMAND test_diff_decode 500)
else()
  add_test(NAME diff.decode_batch COMMAND test_diff_decode 4000)
endif()

# Lighting / triangle batches against single calls, every implementation.
psxgte_c_test(test_batch SOURCES test_batch.c LIBS psxgte_tools)
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  add_test(NAME batch.single_calls COMMAND test_batch --rounds 40 ${VEC_FILES})
else()
  add_test(NAME batch.single_calls COMMAND test_batch --rounds 300 ${VEC_FILES})
endif()

# Figures of README and docs/ against what this build measures
# (tools/figures.py; the callgrind figures are checked by .ci/run).
find_program(PSXGTE_PYTHON3 python3)
# The committed figures are those of a native build: a cross build (whose
# programs run under an emulator) leaves these two out.
if(PSXGTE_PYTHON3 AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME figures.cheap
    COMMAND ${PSXGTE_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/figures.py --check
      --psxgte $<TARGET_FILE:psxgte_cli> --only vectors,savestate,scenes,errors,peers,report)
  # Sizes are exact for the compiler and flags they name; other builds skip.
  add_test(NAME figures.sizes
    COMMAND ${PSXGTE_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/figures.py --check
      --psxgte $<TARGET_FILE:psxgte_cli> --only sizes)
  set_tests_properties(figures.sizes PROPERTIES SKIP_RETURN_CODE 77)
endif()
if(PSXGTE_PYTHON3)
  # The report's plot, checked as SVG and rendered to PNG (report.png here).
  add_test(NAME report.plot
    COMMAND ${PSXGTE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/report_plot.py
      $<TARGET_FILE:psxgte_cli> ${CMAKE_CURRENT_BINARY_DIR}/report-plot ${PSXGTE_EMU})
  set_tests_properties(report.plot PROPERTIES SKIP_RETURN_CODE 77)

  # Structure rules of src/ and cmake/ (tests/check_structure.py): no command
  # mnemonic in more than 5 files, the #define and ## budgets, intrinsics
  # headers only in their architecture's folder.
  set(structure ${CMAKE_CURRENT_SOURCE_DIR}/check_structure.py)
  add_test(NAME structure.mnemonics
    COMMAND ${PSXGTE_PYTHON3} ${structure} --root ${PROJECT_SOURCE_DIR})
  # The same tree against a limit of 4 must fail, naming the commands that
  # are at their five files.
  add_test(NAME structure.mnemonics.limit_4_fails
    COMMAND ${CMAKE_COMMAND} -DPROG=${PSXGTE_PYTHON3}
      "-DARGS=${structure}|--root|${PROJECT_SOURCE_DIR}|--mnemonic-limit|4" -DRC=1
      "-DOUT1=\nRTPT is named in 5 files \\(limit 4\\): src/commands.tbl, "
      "-DOUT2=\nNCDS is named in 5 files \\(limit 4\\): "
      "-DOUT3=\nstructure: [0-9]+ broken\n$" ${EXPECT_SCRIPT})
  # Every rule broken once on made-up trees, each noticed.
  add_test(NAME structure.self_test COMMAND ${PSXGTE_PYTHON3} ${structure} --self-test)
endif()

# ---------------------------------------------------------------- fuzz targets as plain tests
# The batch fuzz target (tests/fuzz/fuzz_batch.c: every batch kernel this
# build has against single calls) driven by tests/fuzz/standalone_main.c:
# its seed corpus, then seeded random edits of it. No libFuzzer needed, so
# it also runs in cross builds under CMAKE_CROSSCOMPILING_EMULATOR (the NEON
# kernels under qemu-aarch64).
add_executable(fuzz_batch_standalone fuzz/fuzz_batch.c fuzz/standalone_main.c)
set_target_properties(fuzz_batch_standalone PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(fuzz_batch_standalone PRIVATE ${PSXGTE_WARNINGS})
target_link_libraries(fuzz_batch_standalone PRIVATE psxgte)
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(PSXGTE_FUZZ_BATCH_INPUTS 2000)
else()
  set(PSXGTE_FUZZ_BATCH_INPUTS 20000)
endif()
add_test(NAME fuzz.batch_standalone
  COMMAND fuzz_batch_standalone --random ${PSXGTE_FUZZ_BATCH_INPUTS} --seed 1
    ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/batch)
set_tests_properties(fuzz.batch_standalone PROPERTIES
  PASS_REGULAR_EXPRESSION "^[0-9]+ inputs, 0 failures")

# Workload of tools/qemu_count.py (guest instructions per command under
# qemu-user; docs/performance.md): built, not run as a test.
add_executable(qemu_count_driver qemu_count_driver.c)
set_target_properties(qemu_count_driver PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(qemu_count_driver PRIVATE ${PSXGTE_WARNINGS})
target_link_libraries(qemu_count_driver PRIVATE psxgte)
