# libFuzzer targets (issue 17): one per reader of outside input. Built with -DBOLT_FUZZ=ON and
# clang (tools/fuzz.sh makes that build, seeds the corpora from the test inputs and runs them),
# the whole build is instrumented (-fsanitize=fuzzer-no-link plus ASan and UBSan), so coverage
# guides the fuzzer through Bolt's code, and the targets link libFuzzer's main. In every other
# build they link replay_main.cpp instead. Either way each target with kept inputs in
# regressions/TARGET (findings once fixed, and hand-made hostile files) is a test that replays them.
function(bolt_fuzz_target name)
  cmake_parse_arguments(F "" "" "LIBS;INCLUDES" ${ARGN})
  if(BOLT_FUZZ)
    add_executable(${name} ${name}.cpp)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    set(replay -runs=0)
  else()
    add_executable(${name} ${name}.cpp replay_main.cpp)
    set(replay "")
  endif()
  target_link_libraries(${name} PRIVATE ${F_LIBS} bolt_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${F_INCLUDES})
  target_compile_definitions(${name} PRIVATE BOLT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  if(EXISTS ${regressions})
    add_test(NAME fuzz_regressions.${name} COMMAND ${name} ${replay} ${regressions})
    set_tests_properties(fuzz_regressions.${name} PROPERTIES ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tools/sanitizers/lsan.supp;UBSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tools/sanitizers/ubsan.supp")
  endif()
  set(BOLT_FUZZ_TARGETS ${BOLT_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

bolt_fuzz_target(fuzz_job LIBS bolt::run)
bolt_fuzz_target(fuzz_map LIBS bolt::space)
bolt_fuzz_target(fuzz_urdf LIBS bolt::robot)
bolt_fuzz_target(fuzz_srdf LIBS bolt::robot)
bolt_fuzz_target(fuzz_scene LIBS bolt::collision)
bolt_fuzz_target(fuzz_queries LIBS bolt::run INCLUDES ${PROJECT_SOURCE_DIR}/src/run)
bolt_fuzz_target(fuzz_obstacles LIBS bolt::run INCLUDES ${PROJECT_SOURCE_DIR}/src/run)
bolt_fuzz_target(fuzz_mesh LIBS bolt::collision INCLUDES ${PROJECT_SOURCE_DIR}/src/collision)
bolt_fuzz_target(fuzz_roadmap_h5 LIBS bolt::storage)
bolt_fuzz_target(fuzz_checkpoint_h5 LIBS bolt::storage)
bolt_fuzz_target(fuzz_tile_spool LIBS bolt::storage)
add_custom_target(bolt_fuzz_targets DEPENDS ${BOLT_FUZZ_TARGETS})
