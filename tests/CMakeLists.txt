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
