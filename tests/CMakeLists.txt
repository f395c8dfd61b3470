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

# ---------------------------------------------------------------- tiers
# Hand-derived specification cases, then the tier properties (docs/tiers.md)
# over every vector, those cases and the generated stiff/extreme suite.
set(SPEC_VEC ${CMAKE_CURRENT_SOURCE_DIR}/spec-boundaries.vec)
add_test(NAME spec.boundaries COMMAND psxgte_cli check ${SPEC_VEC})
add_executable(tier_props tier_props.c)
target_link_libraries(tier_props PRIVATE psxgte_tools)
set_target_properties(tier_props PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(tier_props PRIVATE ${PSXGTE_WARNINGS})
add_test(NAME tiers.properties COMMAND tier_props ${VEC_FILES} ${SPEC_VEC})
foreach(tier noflags precise)
  add_test(NAME tiers.${tier}.vectors
           COMMAND psxgte_cli check --quiet --tier ${tier} ${VEC_FILES} ${SPEC_VEC})
endforeach()
