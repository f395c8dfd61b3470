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

# ---------------------------------------------------------------- subset
# A second build with only RTPT, NCDT, AVSZ3 and NCLIP compiled in: it must
# pass every vector of those commands and report every other command's
# vectors as not built.
set(SUBSET_DIR ${CMAKE_CURRENT_BINARY_DIR}/subset)
set(SUBSET_CLI ${SUBSET_DIR}/psxgte${CMAKE_EXECUTABLE_SUFFIX})
add_test(NAME subset.build
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${PROJECT_SOURCE_DIR} ${SUBSET_DIR}
    --build-generator ${CMAKE_GENERATOR}
    --build-options
      -DPSXGTE_COMMANDS=RTPT,NCDT,AVSZ3,NCLIP
      -DPSXGTE_BUILD_TESTS=OFF -DPSXGTE_BUILD_TOOLS=ON -DPSXGTE_SIZE_VARIANTS=OFF
      -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
      -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
      "-DCMAKE_C_FLAGS=${CMAKE_C_FLAGS}"
      "-DCMAKE_EXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
      -DPSXGTE_WERROR=${PSXGTE_WERROR})
set_tests_properties(subset.build PROPERTIES FIXTURES_SETUP subset TIMEOUT 300)
add_test(NAME subset.passes_its_commands
  COMMAND ${SUBSET_CLI} check --quiet --opcode RTPT,NCDT,AVSZ3,NCLIP,none ${VEC_FILES} ${SPEC_VEC})
set_tests_properties(subset.passes_its_commands PROPERTIES FIXTURES_REQUIRED subset
  PASS_REGULAR_EXPRESSION "^[1-9][0-9]* passed, 0 failed\n$")
add_test(NAME subset.refuses_the_rest
  COMMAND ${SUBSET_CLI} check --quiet
    --opcode 0x00,RTPS,OP,DPCS,INTPL,MVMVA,NCDS,CDP,0x1A,NCCS,CC,NCS,NCT,SQR,DCPL,DPCT,AVSZ4,GPF,GPL,NCCT
    ${VEC_FILES} ${SPEC_VEC})
set_tests_properties(subset.refuses_the_rest PROPERTIES FIXTURES_REQUIRED subset
  PASS_REGULAR_EXPRESSION "^0 passed, 0 failed, [1-9][0-9]* not built\n$")
if(PSXGTE_SIZE_VARIANTS)
  add_test(NAME subset.code_left_out
    COMMAND ${CMAKE_COMMAND} -DLIB=$<TARGET_FILE:psxgte_size_scene>
      -DFULL=$<TARGET_FILE:psxgte_size_all>
      -DBUILT=rtpt,ncdt,avsz3,nclip
      -DLEFT_OUT=rtps,avsz4,mvmva,sqr,op,ncs,nct,nccs,ncct,ncds,cc,cdp,dcpl,dpcs,dpct,intpl,gpf,gpl
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_subset_lib.cmake)
endif()
