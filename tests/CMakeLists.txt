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
