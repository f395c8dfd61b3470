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

# Malformed input: exit 2 with FILE:LINE: and no report.
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(BAD ${CMAKE_CURRENT_SOURCE_DIR}/bad)
foreach(bad truncated badhex reg64 opcode overlong empty binary garbage opcode26 nocases)
  add_test(NAME check.bad.${bad}
    COMMAND ${EXPECT} 2 "^${BAD}/${bad}\\.vec:[0-9]+: " $<TARGET_FILE:psxgte_cli> check ${BAD}/${bad}.vec)
endforeach()
add_test(NAME check.bad.missing_file
  COMMAND ${EXPECT} 2 "^${BAD}/no-such\\.vec:0: cannot open" $<TARGET_FILE:psxgte_cli> check ${BAD}/no-such.vec)
add_test(NAME check.bad.unknown_option
  COMMAND ${EXPECT} 2 "unknown option" $<TARGET_FILE:psxgte_cli> check --bogus ${VEC_DIR}/psx-hardware-tests.vec)
add_test(NAME check.bad.unknown_filter
  COMMAND ${EXPECT} 2 "unknown opcode 'FOO'" $<TARGET_FILE:psxgte_cli> check --opcode FOO ${VEC_DIR}/psx-hardware-tests.vec)
# A bad file among good ones: nothing is reported for the good ones either.
add_test(NAME check.bad.no_partial_report
  COMMAND ${EXPECT} 2 "^${BAD}/badhex\\.vec:2: value '0000000g' is not hex$" $<TARGET_FILE:psxgte_cli> check ${VEC_DIR}/psx-hardware-tests.vec ${BAD}/badhex.vec)

# Filters and failure reports.
add_test(NAME check.filter.ncds
  COMMAND ${EXPECT} 0 "^50 passed, 0 failed$" $<TARGET_FILE:psxgte_cli> check --opcode NCDS ${VEC_DIR}/ps1-tests-gte.vec)
add_test(NAME check.filter.none
  COMMAND ${EXPECT} 0 "^50 passed, 0 failed$" $<TARGET_FILE:psxgte_cli> check -q --opcode none ${VEC_DIR}/ps1-tests-gte.vec)
add_test(NAME check.failure_report
  COMMAND ${EXPECT} 1 "^  FLAG     expected 80400000, actual 00400000; missing: ERROR$" $<TARGET_FILE:psxgte_cli> check ${CMAKE_CURRENT_SOURCE_DIR}/data/wrong-flag.vec)
add_test(NAME check.failure_summary
  COMMAND ${EXPECT} 1 "^1 passed, 1 failed$" $<TARGET_FILE:psxgte_cli> check ${CMAKE_CURRENT_SOURCE_DIR}/data/wrong-flag.vec)

# Unit tests.
foreach(t test_regs test_decisions readme_example)
  add_executable(${t} ${t}.c)
  target_link_libraries(${t} PRIVATE psxgte)
  set_target_properties(${t} PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
  target_compile_options(${t} PRIVATE ${PSXGTE_WARNINGS})
  add_test(NAME unit.${t} COMMAND ${t})
endforeach()

# The public header alone, as strict C99 and (when a C++ compiler exists) C++.
add_library(header_c99 OBJECT header_c99.c)
target_link_libraries(header_c99 PRIVATE psxgte)
set_target_properties(header_c99 PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(header_c99 PRIVATE -Wall -Wextra -Wpedantic -pedantic-errors -Werror)
include(CheckLanguage)
check_language(CXX)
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

# ---------------------------------------------------------------- scenes
# Unit tests of the scene tools, plus a re-execution of the golden traces.
add_executable(test_scene test_scene.c)
set_target_properties(test_scene PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(test_scene PRIVATE ${PSXGTE_WARNINGS})
target_compile_definitions(test_scene PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(test_scene PRIVATE psxgte_tools)
file(GLOB SCENE_EXAMPLES ${PROJECT_SOURCE_DIR}/examples/scenes/*.scene)
set(SCENE_GOLDEN_DIR ${CMAKE_CURRENT_SOURCE_DIR}/golden/scenes)
set(SCENE_GOLDEN_TRACES)
foreach(scene ${SCENE_EXAMPLES})
  get_filename_component(stem ${scene} NAME_WE)
  list(APPEND SCENE_GOLDEN_TRACES ${SCENE_GOLDEN_DIR}/${stem}.trace)
  add_test(NAME scene.golden.${stem}
    COMMAND ${CMAKE_COMMAND} -DPSXGTE=$<TARGET_FILE:psxgte_cli> -DSCENE=${scene}
            -DGOLDEN=${SCENE_GOLDEN_DIR}/${stem} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/scene-${stem}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/scene_golden.cmake)
  # 'psxgte replay' checks every read of the golden trace, and 'psxgte
  # needs' must list exactly the commands the scene's "# needs:" line names
  # (when those commands are built in)
  if(EXISTS ${PROJECT_SOURCE_DIR}/tools/cmd_replay.c)
    add_test(NAME scene.replay.${stem}
      COMMAND psxgte_cli replay ${SCENE_GOLDEN_DIR}/${stem}.trace)
  endif()
  file(STRINGS ${scene} needs REGEX "^# needs: ")
  if(EXISTS ${PROJECT_SOURCE_DIR}/tools/cmd_needs.c AND needs)
    string(REGEX REPLACE "^# needs: " "" needs "${needs}")
    string(REPLACE " " "." needs "${needs}")
    add_test(NAME scene.needs.${stem}
      COMMAND psxgte_cli needs ${SCENE_GOLDEN_DIR}/${stem}.trace)
    set_tests_properties(scene.needs.${stem} PROPERTIES
      PASS_REGULAR_EXPRESSION "PSXGTE_COMMANDS=${needs}(\n|$)")
  endif()
endforeach()
add_test(NAME scene.unit COMMAND test_scene ${SCENE_GOLDEN_TRACES})
set_tests_properties(scene.unit PROPERTIES PASS_REGULAR_EXPRESSION "all passed")
file(GLOB SCENE_BAD ${CMAKE_CURRENT_SOURCE_DIR}/scenes/bad/*.scene)
foreach(scene ${SCENE_BAD})
  get_filename_component(stem ${scene} NAME_WE)
  add_test(NAME scene.bad.${stem}
    COMMAND ${CMAKE_COMMAND} -DPSXGTE=$<TARGET_FILE:psxgte_cli> -DSCENE=${scene}
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bad-${stem}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/scene_bad.cmake)
endforeach()
add_test(NAME scene.unwritable
  COMMAND ${CMAKE_COMMAND} -DPSXGTE=$<TARGET_FILE:psxgte_cli>
          -DSCENE=${PROJECT_SOURCE_DIR}/examples/scenes/cube-saturate.scene
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/unwritable
          -P ${CMAKE_CURRENT_SOURCE_DIR}/scene_unwritable.cmake)
add_test(NAME scene.usage COMMAND psxgte_cli scene)
set_tests_properties(scene.usage PROPERTIES WILL_FAIL ON)
