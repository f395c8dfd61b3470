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

# Library integration: savestates, timing, liveness, hooks, packaging, docs.
include(${CMAKE_CURRENT_SOURCE_DIR}/integration.cmake)
